// Edits one frame of a canonical motion in world terms: rotate a joint's bone about its own
// position, set a world orientation, move the root, solve a two-bone chain (hip-knee-ankle,
// shoulder-elbow-wrist) analytically. The world pose is kept up to date after every change.
#pragma once

#include "meo/core/fk.hpp"
#include "meo/core/motion.hpp"

namespace meo {

class PoseEditor {
 public:
  PoseEditor(Motion* motion, int frame);
  // Read-only view of a frame (measures, checks): any edit through it throws std::logic_error.
  PoseEditor(const Motion& motion, int frame);

  const Vec3& position(int joint) const { return pose_.positions[static_cast<size_t>(joint)]; }
  const Quat& world_rotation(int joint) const { return pose_.rotations[static_cast<size_t>(joint)]; }
  Quat parent_rotation(int joint) const;

  // Rotates `joint` (and everything below it) by a world-space rotation about the joint.
  void rotate_world(int joint, const Quat& world_delta);
  void set_world_rotation(int joint, const Quat& world);
  void translate_root(const Vec3& delta);

  // Two-bone IK: moves `end` (a child of `mid`, itself a child of `upper`) to `target`, keeping the
  // chain's bend plane (the hinge axis of the current pose, or `default_axis` when the chain is
  // straight). `end` keeps its world orientation. Returns the remaining distance to the target.
  double solve_two_bone(int upper, int mid, int end, const Vec3& target, const Vec3& default_axis);

 private:
  void refresh() { compute_world_pose(*motion_, frame_, &pose_); }
  // After a change to `joint` alone: only its subtree's world pose is computed again.
  void refresh_below(int joint) { update_world_pose_below(*motion_, frame_, joint, &pose_); }

  Motion* mutable_motion();

  const Motion* motion_;
  bool read_only_ = false;
  int frame_;
  WorldPose pose_;
};

// The hinge axis each limb bends about when straight, in world space for the current pose: knees
// bend about the thigh's left axis, elbows about the upper arm's vertical axis (sign per side).
Vec3 default_hinge_axis(const PoseEditor& pose, int mid_joint);

}  // namespace meo
