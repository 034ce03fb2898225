// Retargeting between a source rig and the canonical 22-joint body, both ways.
//
// To canonical: each canonical joint's world rotation is its source joint's world rotation times
// a constant correction (measured once on a reference pose), then re-aimed so its child bones
// point exactly where the source's joints are. This works from FK positions and rotations, so a
// source whose rest pose is not a T-pose (the Bandai rig) still gives a T-pose-rest canonical
// body. Canonical joints the rig lacks (a third spine joint, a toe) are placed between mapped
// neighbours.
//
// Back to the source: world-rotation deltas of the edited canonical motion against the original
// one are applied to the mapped source joints; unmapped source joints (fingers, twist bones) keep
// their local animation; the root moves with the pelvis.
#pragma once

#include <array>

#include "meo/core/motion.hpp"
#include "meo/core/rig/rig_map.hpp"
#include "meo/core/status.hpp"

namespace meo {

struct RetargetOptions {
  // Map to use; nullptr = detect from the joint names.
  const RigMap* rig_map = nullptr;
  // Shift the motion vertically so the floor is at y = 0 (see RigBinding::floor_height).
  bool ground = true;
};

// Everything needed to go from a source skeleton to the canonical body and back.
struct RigBinding {
  ResolvedRigMap map;
  Skeleton canonical_skeleton;
  // Source joint whose world rotation drives each canonical joint.
  std::array<int, canonical::kJointCount> driver{};
  // Constant rotation: canonical world = source world (driver) * correction.
  std::array<Quat, canonical::kJointCount> correction;
  // Unmapped canonical joints placed on the segment between two source joints (a, b, t);
  // a = -1 when the joint has no target at all (it just follows its parent).
  std::array<int, canonical::kJointCount> interp_a{};
  std::array<int, canonical::kJointCount> interp_b{};
  std::array<double, canonical::kJointCount> interp_t{};
  // True when the source rest pose was a T-pose and served as the reference pose; otherwise
  // the first frame did.
  bool reference_is_rest = false;
  // Leading frames that are the converter's rest T-pose blending into the capture (see
  // count_lead_in_frames); ignored when finding the floor.
  int lead_in_frames = 0;
  // Height of the floor in source world coordinates (metres); the canonical motion is the
  // source moved down by this much.
  double floor_height = 0.0;
  // Body measures of the canonical rest pose, metres. Height: the head joint over the lowest
  // foot joint, plus 0.12 m from the head joint (skull base) to the crown. Leg: hip to ankle.
  double body_height = 0.0;
  double leg_length = 0.0;

  bool is_mapped(int canonical_joint) const { return map.source_joint[static_cast<size_t>(canonical_joint)] >= 0; }
};

struct Retargeted {
  Motion motion;  // canonical body, same frame rate and frame count as the source
  RigBinding binding;
};

// Errors: kRigError (unknown rig, with the joints that could not be mapped), kInvalidArgument
// (a motion without frames).
Expected<Retargeted> retarget_to_canonical(const Motion& source, const RetargetOptions& options = {});

// Number of leading frames that show a converter's rest pose blending into the performance:
// 0 unless some joint jumps faster than 20 m/s from frame 0 to 1; then the frames up to the
// first one where no joint moves faster than 8 m/s (at most 0.25 s).
int count_lead_in_frames(const Motion& source);

// World positions of the mapped canonical joints' source joints, moved into canonical world
// coordinates (floor at y = 0): what a mapped canonical joint should coincide with.
Vec3 source_position_in_canonical_world(const RigBinding& binding, const Vec3& source_world);

// Applies the change from `original` to `edited` (both canonical, as produced by
// retarget_to_canonical on `source`) to `source`. Errors: kInvalidArgument when frame counts
// or skeletons do not match.
Expected<Motion> transfer_to_source(const Motion& source, const RigBinding& binding, const Motion& original,
                                    const Motion& edited);

}  // namespace meo
