#include "meo/core/engine/operators.hpp"

#include <algorithm>
#include <array>
#include <cmath>

#include "meo/core/engine/anatomy.hpp"
#include "meo/core/engine/pose_editor.hpp"
#include "meo/core/program/printer.hpp"
#include "meo/core/program/vocabulary.hpp"
#include "meo/core/rig/canonical_body.hpp"

namespace meo {
using namespace canonical;
using program::Op;
using program::OpKind;

namespace {

bool is_left_joint(int j) {
  return j == kLeftWrist || j == kLeftAnkle || j == kLeftElbow || j == kLeftKnee || j == kLeftShoulder ||
         j == kLeftHip || j == kLeftCollar || j == kLeftFoot;
}

struct Chain {
  int upper, mid, end;
};

Chain chain_of(int end) {
  switch (end) {
    case kLeftWrist:
      return {kLeftShoulder, kLeftElbow, kLeftWrist};
    case kRightWrist:
      return {kRightShoulder, kRightElbow, kRightWrist};
    case kLeftAnkle:
      return {kLeftHip, kLeftKnee, kLeftAnkle};
    default:
      return {kRightHip, kRightKnee, kRightAnkle};
  }
}

double lowest(const MotionAnalysis& a, int joint) {
  double y = 1e9;
  for (int f = 0; f < a.frame_count(); ++f) y = std::min(y, a.position(f, joint).y());
  return y;
}

// Height a joint may not go below: its lowest point in the clip for feet, a hand's width above the floor.
double floor_for(const MotionAnalysis& a, int joint) {
  if (joint == kLeftAnkle || joint == kRightAnkle) return lowest(a, joint);
  return a.body().floor + 0.05 * a.body().scale;
}

double move_limb(PoseEditor* pose, int end, Vec3 target, const MotionAnalysis& a) {
  target.y() = std::max(target.y(), floor_for(a, end));
  const Chain c = chain_of(end);
  return pose->solve_two_bone(c.upper, c.mid, c.end, target, default_hinge_axis(*pose, c.mid));
}

// Moves the root by `delta`, re-solving each planted foot back onto its pre-move position. The move
// is shortened if a planted leg could not reach.
Vec3 move_root(PoseEditor* pose, Vec3 delta, int frame, const MotionAnalysis& a) {
  std::array<int, 2> ankles = {kLeftAnkle, kRightAnkle};
  std::array<bool, 2> planted = {a.in_contact(frame, kLeftAnkle), a.in_contact(frame, kRightAnkle)};
  std::array<Vec3, 2> keep = {pose->position(kLeftAnkle), pose->position(kRightAnkle)};
  auto reachable = [&](const Vec3& d) {
    for (int s = 0; s < 2; ++s) {
      if (!planted[static_cast<size_t>(s)]) continue;
      const Chain c = chain_of(ankles[static_cast<size_t>(s)]);
      const double l1 = (pose->position(c.mid) - pose->position(c.upper)).norm();
      const double l2 = (pose->position(c.end) - pose->position(c.mid)).norm();
      if ((keep[static_cast<size_t>(s)] - (pose->position(c.upper) + d)).norm() > 0.995 * (l1 + l2)) return false;
    }
    return true;
  };
  if (!reachable(delta)) {
    double lo = 0, hi = 1;
    for (int i = 0; i < 30; ++i) {
      const double mid = 0.5 * (lo + hi);
      (reachable(mid * delta) ? lo : hi) = mid;
    }
    delta *= lo;
  }
  pose->translate_root(delta);
  for (int s = 0; s < 2; ++s) {
    if (!planted[static_cast<size_t>(s)]) continue;
    const Chain c = chain_of(ankles[static_cast<size_t>(s)]);
    const Quat foot = pose->world_rotation(c.end);
    pose->solve_two_bone(c.upper, c.mid, c.end, keep[static_cast<size_t>(s)], default_hinge_axis(*pose, c.mid));
    pose->set_world_rotation(c.end, foot);
  }
  return delta;
}

void move_joint_to(PoseEditor* pose, int joint, const Vec3& target, int frame, const MotionAnalysis& a) {
  if (joint == kPelvis) {
    move_root(pose, target - pose->position(kPelvis), frame, a);
  } else {
    move_limb(pose, joint, target, a);
  }
}

double amount_factor_relative(const std::string& amount) {
  if (amount == "slightly") return 0.5;
  if (amount == "a_lot") return 1.5;
  return 1.0;
}

// Where `joint` (at pa) should go for "direction" relative to a point pb (or the ground).
Vec3 relative_target(const std::string& dir, int joint, const Vec3& pa, const Vec3& pb, bool ground, int frame,
                     const std::string& amount, const MotionAnalysis& a) {
  const double s = a.body().scale * amount_factor_relative(amount);
  const Vec3 up = Vec3::UnitY();
  const Vec3 fwd = a.forward(frame);
  const Vec3 side = is_left_joint(joint) ? a.left(frame) : Vec3(-a.left(frame));
  if (ground) {
    const double floor = floor_for(a, joint);
    if (dir == "above") return Vec3(pa.x(), std::max(pa.y(), floor + 0.3 * s), pa.z());
    if (dir == "contact") return Vec3(pa.x(), floor, pa.z());
    if (dir == "towards") return Vec3(pa.x(), pa.y() - 0.5 * (pa.y() - floor), pa.z());
    return Vec3(pa.x(), pa.y() + 0.2 * s, pa.z());  // away
  }
  if (dir == "above") return pb + 0.2 * s * up;
  if (dir == "below") return pb - 0.2 * s * up;
  if (dir == "in_front") return pb + 0.25 * s * fwd;
  if (dir == "behind") return pb - 0.25 * s * fwd;
  if (dir == "next_to") return pb + 0.2 * s * side;
  const Vec3 ab = pb - pa;
  const double d = ab.norm();
  if (dir == "towards") {
    const double keep = 0.08 * a.body().scale;
    const double step = std::min(0.5 * amount_factor_relative(amount), 0.9) * d;
    return d > keep ? Vec3(pa + ab.normalized() * std::min(step, d - keep)) : pa;
  }
  if (dir == "away") return d > 1e-6 ? Vec3(pa - ab.normalized() * 0.2 * s) : Vec3(pa - 0.2 * s * fwd);
  // contact: touch the surface of the other body part, on the side A comes from.
  const Vec3 from = d > 1e-6 ? Vec3(-ab.normalized()) : Vec3(fwd);
  return pb + from * 0.08 * a.body().scale;
}

Status resolve_interval(const Op& op, const SpatialContext& ctx, OpOutcome* out) {
  const int n = ctx.loaded->frame_count();
  auto s = resolve_time(op.time, ctx.time, -1);
  if (!s.ok()) return s.status();
  if (*s == kEntireMotion) {
    out->first = 0;
    out->last = n - 1;
    return Status::Ok();
  }
  int e = *s;
  if (op.end) {
    auto r = resolve_time(*op.end, ctx.time, -1);
    if (!r.ok()) return r.status();
    e = *r == kEntireMotion ? n - 1 : *r;
  }
  out->first = std::min(*s, e);
  out->last = std::max(*s, e);
  return Status::Ok();
}

void mark_legs(int joint, OpOutcome* out) {
  if (joint == kLeftHip || joint == kLeftKnee || joint == kLeftAnkle) out->left_leg = true;
  if (joint == kRightHip || joint == kRightKnee || joint == kRightAnkle) out->right_leg = true;
}

}  // namespace

double translate_factor(const std::string& amount) {
  if (amount == "slightly") return 0.5;
  if (amount == "a_lot") return 1.8;
  return 1.0;
}

Vec3 translate_offset(const std::string& joint, const std::string& dir, const std::string& amount,
                      const MotionAnalysis& a, int frame) {
  const bool waist = joint == "waist";
  const double k = translate_factor(amount) * a.body().scale;
  const Vec3 fwd = a.forward(frame);
  const Vec3 side = joint.rfind("left_", 0) == 0 ? a.left(frame) : Vec3(-a.left(frame));
  if (dir == "up") return Vec3(0, (waist ? 0.08 : 0.25) * k, 0);
  if (dir == "down") return Vec3(0, -0.25 * k, 0);
  if (dir == "forward") return (waist ? 0.15 : 0.25) * k * fwd;
  if (dir == "backward") return -(waist ? 0.15 : 0.25) * k * fwd;
  if (dir == "outward") return 0.20 * k * side;
  if (dir == "inward") return -0.15 * k * side;
  return Vec3::Zero();
}

Status apply_spatial_op(const Op& op, const SpatialContext& ctx, Motion* work, OpOutcome* out) {
  const MotionAnalysis& a = *ctx.loaded;
  const int n = a.frame_count();
  const int joint = program::canonical_joint(op.joint);
  if (joint < 0)
    return InvalidArgument(std::string(program::op_name(op.kind)) + ": unknown joint \"" + op.joint + "\"");
  out->op = op;
  out->joint = joint;
  out->text = program::print_op(op);
  out->moves_root = joint == kPelvis && op.kind != OpKind::kRotate;
  mark_legs(joint, out);

  if (op.kind == OpKind::kRotate || op.kind == OpKind::kTranslate) {
    auto f = resolve_time(op.time, ctx.time, moving_joint(op.joint));
    if (!f.ok()) return f.status();
    if (*f == kEntireMotion) {
      for (int i = 0; i < n; ++i) out->frames.push_back(i);
      out->first = 0;
      out->last = n - 1;
    } else {
      out->frames.push_back(*f);
      out->first = out->last = *f;
    }
    for (int frame : out->frames) {
      PoseEditor pose(work, frame);
      if (op.kind == OpKind::kRotate) {
        const RotationMeasure before = measure_rotation(pose, joint, op.direction);
        const RotationMeasure after = apply_rotation(&pose, joint, op.direction, rotation_fraction(op.amount));
        out->magnitude = std::max(out->magnitude, before.distance() - after.distance());
      } else {
        const Vec3 offset = translate_offset(op.joint, op.direction, op.amount, a, frame);
        out->magnitude = offset.norm();
        if (joint == kPelvis) {
          move_root(&pose, offset, frame, a);
        } else {
          move_limb(&pose, joint, pose.position(joint) + offset, a);
        }
      }
    }
    return Status::Ok();
  }

  Status s = resolve_interval(op, ctx, out);
  if (!s.ok()) return s;
  for (int i = out->first; i <= out->last; ++i) out->frames.push_back(i);
  const bool ground = op.target == "ground";
  const bool in_place = op.target == "in_place";
  const int other = (ground || in_place) ? -1 : program::canonical_joint(op.target);
  Vec3 pin = Vec3::Zero();
  {
    PoseEditor first(work, out->first);
    pin = first.position(joint);
    if (ground) pin.y() = floor_for(a, joint);
  }
  for (int frame : out->frames) {
    PoseEditor pose(work, frame);
    const Vec3 pa = pose.position(joint);
    Vec3 target = pa;
    if (op.kind == OpKind::kFixJoint) {
      if (ground || in_place) {
        target = pin;
      } else {
        target = relative_target("contact", joint, pa, pose.position(other), false, frame, "normal", a);
      }
      out->magnitude = 0;
    } else {
      target =
          relative_target(op.direction, joint, pa, ground ? pa : pose.position(other), ground, frame, op.amount, a);
      out->magnitude = std::max(out->magnitude, (target - pa).norm());
    }
    move_joint_to(&pose, joint, target, frame, a);
  }
  return Status::Ok();
}

}  // namespace meo
