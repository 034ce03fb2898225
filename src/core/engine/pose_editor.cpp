#include "meo/core/engine/pose_editor.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "meo/core/rig/canonical_body.hpp"

namespace meo {
using namespace canonical;

PoseEditor::PoseEditor(Motion* motion, int frame) : motion_(motion), frame_(frame) { refresh(); }

PoseEditor::PoseEditor(const Motion& motion, int frame) : motion_(&motion), read_only_(true), frame_(frame) {
  refresh();
}

Motion* PoseEditor::mutable_motion() {
  if (read_only_) throw std::logic_error("PoseEditor: edit through a read-only view");
  return const_cast<Motion*>(motion_);
}

Quat PoseEditor::parent_rotation(int joint) const {
  const int p = motion_->skeleton().parent(joint);
  return p < 0 ? Quat::Identity() : pose_.rotations[static_cast<size_t>(p)];
}

void PoseEditor::rotate_world(int joint, const Quat& world_delta) {
  const Quat parent = parent_rotation(joint);
  Quat& local = mutable_motion()->rotation(frame_, joint);
  local = (parent.conjugate() * world_delta * parent * local).normalized();
  refresh_below(joint);
}

void PoseEditor::set_world_rotation(int joint, const Quat& world) {
  mutable_motion()->rotation(frame_, joint) = (parent_rotation(joint).conjugate() * world).normalized();
  refresh_below(joint);
}

void PoseEditor::translate_root(const Vec3& delta) {
  mutable_motion()->set_root_translation(frame_, motion_->root_translation(frame_) + delta);
  refresh();
}

double PoseEditor::solve_two_bone(int upper, int mid, int end, const Vec3& target, const Vec3& default_axis) {
  const Quat end_world = world_rotation(end);
  const Vec3 a = position(upper), b = position(mid), c = position(end);
  const double l1 = (b - a).norm(), l2 = (c - b).norm();
  if (l1 < 1e-6 || l2 < 1e-6) return (c - target).norm();
  const double reach = std::clamp((target - a).norm(), std::fabs(l1 - l2) + 1e-4, l1 + l2 - 1e-4);
  // Bend at the middle joint so that |end - upper| = reach.
  Vec3 axis = (b - a).cross(c - b);
  const double bend = std::atan2(axis.norm(), (b - a).dot(c - b));  // 0 = straight
  if (axis.norm() < 1e-6 * l1 * l2 || bend < deg_to_rad(2.0)) {
    axis = default_axis;
  } else {
    axis.normalize();
    if (axis.dot(default_axis) < 0 && bend < deg_to_rad(15.0)) axis = default_axis;
  }
  const double cos_inner = std::clamp((l1 * l1 + l2 * l2 - reach * reach) / (2 * l1 * l2), -1.0, 1.0);
  const double desired_bend = kPi - std::acos(cos_inner);
  const double signed_bend = axis.dot((b - a).cross(c - b)) >= 0 ? bend : -bend;
  rotate_world(mid, Quat(Eigen::AngleAxisd(desired_bend - signed_bend, axis)));
  // Swing the whole chain at the upper joint onto the target.
  const Vec3 to_end = position(end) - position(upper);
  const Vec3 to_target = target - position(upper);
  if (to_end.norm() > 1e-9 && to_target.norm() > 1e-9) rotate_world(upper, rotation_between(to_end, to_target));
  set_world_rotation(end, end_world);
  return (position(end) - target).norm();
}

Vec3 default_hinge_axis(const PoseEditor& pose, int mid) {
  const int upper = kParents[static_cast<size_t>(mid)];
  const Quat& r = pose.world_rotation(upper);
  switch (mid) {
    case kLeftKnee:
    case kRightKnee:
      return r * Vec3::UnitX();
    case kLeftElbow:
      return r * Vec3(0, -1, 0);
    case kRightElbow:
      return r * Vec3(0, 1, 0);
    default:
      return r * Vec3::UnitX();
  }
}

}  // namespace meo
