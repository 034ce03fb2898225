// Forward kinematics: world positions and rotations of every joint.
#pragma once

#include <vector>

#include "meo/core/motion.hpp"

namespace meo {

// World-space pose of one frame: one entry per joint.
struct WorldPose {
  std::vector<Vec3> positions;
  std::vector<Quat> rotations;
};

// World pose of `frame` (one forward loop over the depth-first joints).
void compute_world_pose(const Motion& motion, int frame, WorldPose* out);

// Brings `pose` (the world pose of `frame`, up to date but for `joint`) up to date after a change
// to `joint`'s local rotation or translation: `joint` and the joints below it are computed again,
// with the same arithmetic as compute_world_pose, and every other joint is left as it was.
void update_world_pose_below(const Motion& motion, int frame, int joint, WorldPose* pose);

// World positions for frames [first, first + count), frame-major: out[(f - first) * J + j].
std::vector<Vec3> compute_world_positions(const Motion& motion, int first, int count);

// World pose of the skeleton at rest (identity rotations, rest offsets, zero root translation
// beyond the root's own offset).
WorldPose rest_pose(const Skeleton& skeleton);

}  // namespace meo
