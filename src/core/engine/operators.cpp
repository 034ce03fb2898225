#include "meo/core/engine/operators.hpp"

#include <algorithm>
#include <array>
#include <cmath>

#include "meo/core/engine/anatomy.hpp"
#include "meo/core/engine/jump.hpp"
#include "meo/core/engine/pose_editor.hpp"
#include "meo/core/engine/reach.hpp"
#include "meo/core/engine/stance.hpp"
#include "meo/core/program/printer.hpp"
#include "meo/core/rig/canonical_body.hpp"

namespace meo {
using namespace canonical;
using program::Amount;
using program::Direction;
using program::OpKind;
using program::TargetKind;
using program::TypedOp;

namespace {

bool is_left_joint(int j) {
  return j == kLeftWrist || j == kLeftAnkle || j == kLeftElbow || j == kLeftKnee || j == kLeftShoulder ||
         j == kLeftHip || j == kLeftCollar || j == kLeftFoot;
}

// The lowest a pinned limb drags the waist: this many metres (x scale) above the floor.
constexpr double kDeepSquatPelvis = 0.1;

// Height a joint may not go below: its lowest point in the clip for feet, a hand's width above the floor.
double floor_for(const MotionAnalysis& a, int joint) {
  if (joint == kLeftAnkle || joint == kRightAnkle) return a.lowest(joint);
  return a.body().floor + 0.05 * a.body().scale;
}

// Moves a hand or foot to `target` with two-bone IK; a target out of reach brings the collar and
// trunk along, and with `body_follows` the toes or hips too (docs/ENGINE.md, "Reaching past
// the limb"). With `drag`, a target still out of reach pulls the whole body toward it (a pinned
// limb holds the body).
ReachOutcome move_limb(PoseEditor* pose, int end, Vec3 target, const MotionAnalysis& a, int frame, bool drag,
                       bool body_follows = false) {
  target.y() = std::max(target.y(), floor_for(a, end));
  const LimbChain c = limb_chain(end);
  const ReachOutcome reach = reach_toward(pose, c, target, a, frame, body_follows && !drag);
  if (drag) {
    const Vec3 to = target - pose->position(c.upper);
    const double reach = 0.97 * limb_length(*pose, c);
    if (to.norm() > reach) {
      Vec3 pull = to * (1.0 - reach / to.norm());
      // Never lower than a deep squat: below it the legs cannot keep the feet above the floor.
      const double lowest = a.body().floor + kDeepSquatPelvis * a.body().scale;
      pull.y() = std::max(pull.y(), std::min(0.0, lowest - pose->position(kPelvis).y()));
      move_body(pose, pull, frame, a, false, end);
    }
  }
  pose->solve_two_bone(c.upper, c.mid, c.end, target, default_hinge_axis(*pose, c.mid));
  return reach;
}

void move_joint_to(PoseEditor* pose, int joint, const Vec3& target, int frame, const MotionAnalysis& a, bool drag) {
  if (joint == kPelvis) {
    // A pinned waist carries the feet along when they cannot stay; a relative move keeps them planted.
    move_body(pose, target - pose->position(kPelvis), frame, a, !drag);
  } else {
    move_limb(pose, joint, target, a, frame, drag);
  }
}

double amount_factor_relative(Amount amount) {
  if (amount == Amount::kSlightly) return 0.5;
  if (amount == Amount::kALot) return 1.5;
  return 1.0;
}

// Where `joint` (at pa) should go for "direction" relative to a point pb (or the ground).
Vec3 relative_target(Direction dir, int joint, const Vec3& pa, const Vec3& pb, bool ground, int frame, Amount amount,
                     const MotionAnalysis& a) {
  const double s = a.body().scale * amount_factor_relative(amount);
  const Vec3 fwd = a.forward(frame);
  const Vec3 side = is_left_joint(joint) ? a.left(frame) : Vec3(-a.left(frame));
  if (ground) {
    const double floor = floor_for(a, joint);
    if (dir == Direction::kAbove) return Vec3(pa.x(), std::max(pa.y(), floor + 0.3 * s), pa.z());
    if (dir == Direction::kContact) return Vec3(pa.x(), floor, pa.z());
    if (dir == Direction::kTowards) return Vec3(pa.x(), pa.y() - 0.5 * (pa.y() - floor), pa.z());
    return Vec3(pa.x(), pa.y() + 0.2 * s, pa.z());  // away
  }
  // Above / below: over (under) the other joint, at least 0.2 m higher (lower) than it.
  if (dir == Direction::kAbove) return Vec3(pb.x(), std::max(pa.y(), pb.y() + 0.2 * s), pb.z());
  if (dir == Direction::kBelow) return Vec3(pb.x(), std::min(pa.y(), pb.y() - 0.2 * s), pb.z());
  if (joint == kPelvis) {
    // The body shifts its weight: the waist's relations to other joints are horizontal.
    Vec3 ab = pb - pa;
    ab.y() = 0;
    const double d = ab.norm();
    const Vec3 dirn = d > 1e-6 ? Vec3(ab / d) : fwd;
    if (dir == Direction::kInFront) return Vec3(pb.x(), pa.y(), pb.z()) + 0.15 * s * fwd;
    if (dir == Direction::kBehind) return Vec3(pb.x(), pa.y(), pb.z()) - 0.15 * s * fwd;
    if (dir == Direction::kTowards) return pa + dirn * std::min(0.15 * s, 0.8 * d);
    return pa - dirn * 0.15 * s;  // away
  }
  if (dir == Direction::kInFront) return pb + 0.25 * s * fwd;
  if (dir == Direction::kBehind) return pb - 0.25 * s * fwd;
  if (dir == Direction::kNextTo) return pb + 0.2 * s * side;
  const Vec3 ab = pb - pa;
  const double d = ab.norm();
  if (dir == Direction::kTowards) {
    const double keep = 0.08 * a.body().scale;
    const double step = std::min(0.5 * amount_factor_relative(amount), 0.9) * d;
    return d > keep ? Vec3(pa + ab.normalized() * std::min(step, d - keep)) : pa;
  }
  if (dir == Direction::kAway) return d > 1e-6 ? Vec3(pa - ab.normalized() * 0.2 * s) : Vec3(pa - 0.2 * s * fwd);
  // contact: touch the surface of the other body part, on the side A comes from.
  const Vec3 from = d > 1e-6 ? Vec3(-ab.normalized()) : Vec3(fwd);
  return pb + from * 0.08 * a.body().scale;
}

// "waist up" at one frame (docs/ENGINE.md, "Jumps from the ground"): the legs straighten as far
// as the planted feet allow; a lift they cannot reach rises onto the toes when small, else jumps;
// in the source's own flight it is a higher jump.
Status lift_waist(const TypedOp& op, const MotionAnalysis& a, Motion* work, OpOutcome* out) {
  const int frame = out->first;
  const Vec3 offset = translate_offset(op.joint, op.direction, op.amount, a, frame);
  out->magnitude = offset.norm();
  const bool planted = a.in_contact(frame, kLeftAnkle) || a.in_contact(frame, kRightAnkle);
  std::vector<Quat> rotations(static_cast<size_t>(work->joint_count()));
  for (int j = 0; j < work->joint_count(); ++j) rotations[static_cast<size_t>(j)] = work->rotation(frame, j);
  const Vec3 root = work->root_translation(frame);
  // Feet an earlier MEO lifted off the floor here ("feet up, waist up": a jump) leave the ground.
  bool feet_lifted = true;
  {
    PoseEditor pose(work, frame);
    for (int ankle : {kLeftAnkle, kRightAnkle}) {
      feet_lifted = feet_lifted && pose.position(ankle).y() - a.position(frame, ankle).y() >= 0.05 * a.body().scale;
    }
    // In the air: a lift of that frame, unless the source jumps there (a higher jump).
    if (!planted && !in_source_flight(a, frame)) {
      move_body(&pose, offset, frame, a);
      return Status::Ok();
    }
    if (planted && !feet_lifted && move_body(&pose, offset, frame, a).y() >= 0.9 * offset.y()) return Status::Ok();
  }
  for (int j = 0; j < work->joint_count(); ++j) work->rotation(frame, j) = rotations[static_cast<size_t>(j)];
  work->set_root_translation(frame, root);
  out->left_leg = out->right_leg = true;  // the feet are placed here, not by the foot clean-up
  if (planted && !feet_lifted && offset.y() <= kToeRiseLimit * a.body().scale + 1e-9) {
    PoseEditor pose(work, frame);
    rise_onto_toes(&pose, a, frame, offset.y());
    out->on_toes = true;
    return Status::Ok();
  }
  auto plan = plan_jump(a, frame, kJumpHeightFactor * offset.y());
  if (!plan.ok()) return plan.status();
  apply_jump(*plan, a, work);
  // A few untouched frames on each side are keyframes too, so the infill adds no drift at the ends.
  out->frames.clear();
  const int pad = 3;
  for (int f = std::max(0, plan->crouch_start - pad); f <= std::min(a.frame_count() - 1, plan->recover_end + pad); ++f)
    out->frames.push_back(f);
  out->first = out->last = plan->apex;
  out->takeoff = plan->takeoff;
  out->landing = plan->landing;
  out->air_seconds = plan->air_seconds;
  out->magnitude = plan->apex_lift;
  return Status::Ok();
}

// The fraction of the way to the limit a rotation takes at `frame`: the amount's, or for a posture
// over the whole clip the source's measure plus a capped change, counting what earlier ops (the other
// knee's stance) already did, so "both knees bent" is not bent twice (anatomy.hpp).
double fraction_at(const TypedOp& op, const MotionAnalysis& a, int frame, const RotationMeasure& before, bool stretch,
                   const MeasureReference& ref) {
  if (!stretch) return rotation_fraction(op.amount);
  const RotationMeasure source = measure_rotation(PoseEditor(a.motion(), frame), op.joint, op.direction, ref);
  const double goal =
      source.value + stretch_rotation_fraction(op.amount, source.distance()) * (source.limit - source.value);
  const double left = before.limit - before.value;
  return std::fabs(left) > 1e-9 ? std::clamp((goal - before.value) / left, 0.0, 1.0) : 0.0;
}

// A hip or knee whose foot is in the air: a leg that straightens against the floor, or (`toe_too`)
// a knee bent that swings its toe into it under a lowered pelvis, lifts the body instead of pushing
// the foot into the floor, as far as the other planted foot still reaches its place (what is left
// the foot clean-up takes up by bending the knee).
void lift_off_floor(int joint, bool toe_too, int frame, const MotionAnalysis& a, Motion* work, OpOutcome* out) {
  PoseEditor moved(work, frame);
  const int ankle = (joint == kLeftHip || joint == kLeftKnee) ? kLeftAnkle : kRightAnkle;
  const int toe = ankle == kLeftAnkle ? kLeftFoot : kRightFoot;
  const double below = std::max(floor_for(a, ankle) - moved.position(ankle).y(),
                                toe_too ? a.lowest(toe) - moved.position(toe).y() : 0.0);
  if (below > 0) {
    move_body(&moved, Vec3(0, below, 0), frame, a, true, ankle);
    out->moves_root = true;
  }
}

// Per frame of out->frames: whether another op of the program makes a hip rotation part of a bow, a
// squat or a crouch there (stance.hpp, hip_keeps_foot): the other hip or the waist turned the same
// way, or a knee flexed under a hip flex, at a time within 0.25 s (or over the whole clip).
std::vector<bool> hip_partners(const TypedOp& op, const SpatialContext& ctx, const OpOutcome& out) {
  std::vector<bool> partner(out.frames.size(), false);
  if (!ctx.ops) return partner;
  const int other = op.joint == kLeftHip ? kRightHip : kLeftHip;
  const int near = static_cast<int>(std::lround(0.25 * ctx.loaded->fps()));
  for (const TypedOp& p : *ctx.ops) {
    if (&p == &op || p.kind != OpKind::kRotate) continue;
    const bool knee = (p.joint == kLeftKnee || p.joint == kRightKnee) && p.direction == Direction::kFlex &&
                      op.direction == Direction::kFlex;
    const bool same_way = (p.joint == other || p.joint == kPelvis) && p.direction == op.direction;
    if (!knee && !same_way) continue;
    auto f = ctx.times->resolve(p.time, moving_joint(p.joint));
    if (!f.ok()) continue;  // its own error is reported when it runs
    for (size_t k = 0; k < out.frames.size(); ++k)
      partner[k] = partner[k] || *f == kEntireMotion || std::abs(*f - out.frames[k]) <= near;
  }
  return partner;
}

// do_rotate on out->frames. A knee or ankle whose foot is planted keeps it, and a hip where the hip
// rule says so: the pelvis moves (down, or for a hip tilts) until the legs give the asked measure
// (stance.hpp); over the whole clip those moves are made continuous. Where no pelvis move keeps the
// planted feet in reach the frame counts as limited (the report warns) and the plausibility report
// shows the foot it lost.
void rotate_frames(const TypedOp& op, const SpatialContext& ctx, Motion* work, OpOutcome* out) {
  const MotionAnalysis& a = *ctx.loaded;
  const int joint = op.joint;
  const bool ankle = joint == kLeftAnkle || joint == kRightAnkle;
  const bool hip = joint == kLeftHip || joint == kRightHip;
  const bool leg = ankle || hip || joint == kLeftKnee || joint == kRightKnee;
  const bool stretch = out->frames.size() > 1;
  std::vector<std::array<FootPin, 2>> pins;  // per frame: the planted feet's places
  std::vector<double> drops;                 // per frame: the pelvis drop a kept stance made (NaN: none)
  if (leg) {
    drops.assign(out->frames.size(), std::nan(""));
    for (const int frame : out->frames) pins.push_back(pin_feet(*work, frame, a));
  }
  std::vector<bool> hip_keeps;  // per frame, for a hip: whether its planted foot stays
  // Abduct and adduct still move the leg: a tilt about the pelvis's left-right axis cannot give them.
  const bool hip_rule = hip && (op.direction == Direction::kFlex || op.direction == Direction::kExtend);
  if (hip) hip_keeps.assign(out->frames.size(), false);
  if (hip_rule) hip_keeps = hip_keeps_foot(joint == kLeftHip ? 0 : 1, pins, hip_partners(op, ctx, *out), stretch);
  bool lifted = false;  // a hip lifted its planted foot on purpose
  const MeasureReference ref = ankle ? measure_reference(a) : MeasureReference{};
  for (size_t k = 0; k < out->frames.size(); ++k) {
    const int frame = out->frames[k];
    PoseEditor pose(work, frame);
    const RotationMeasure before = measure_rotation(pose, joint, op.direction, ref);
    const double fraction = fraction_at(op, a, frame, before, stretch, ref);
    if (ankle && op.direction == Direction::kExtend && pins[k][joint == kLeftAnkle ? 0 : 1].planted) {
      // A planted foot pointed rises onto its toe (stance.hpp): that foot moves on purpose. The knee
      // bending under the raised ankle takes some of the turn back: a few more turns make it up.
      const double wanted = before.value - fraction * before.distance();
      for (int i = 0; i < 4; ++i) {
        const double left = measure_rotation(pose, joint, op.direction, ref).value - wanted;
        if (left < 0.5) break;
        raise_heel(&pose, joint, left);
      }
      out->magnitude =
          std::max(out->magnitude, before.distance() - measure_rotation(pose, joint, op.direction, ref).distance());
      continue;
    }
    const RotationMeasure after = apply_rotation(&pose, joint, op.direction, fraction, ref);
    out->magnitude = std::max(out->magnitude, before.distance() - after.distance());
    if (!leg) continue;
    if (hip && !hip_keeps[k]) {
      // The leg lifts (the hip rule): a foot pushed into the floor lifts the body instead.
      lifted = lifted || pins[k][joint == kLeftHip ? 0 : 1].planted;
      lift_off_floor(joint, false, frame, a, work, out);
      continue;
    }
    const StanceOutcome st = keep_stance(work, frame, joint, op.direction, after.value, pins[k], a, ref);
    if (!st.kept && st.limited) {
      // No pelvis height reaches: the rotation stays as asked, and the report says so.
      ++out->stance_frames;
      ++out->stance_limited;
      continue;
    }
    if (!st.kept) {
      // A foot in the air turns freely; a toe it points into the floor is lifted by the foot clean-up.
      if (!ankle) lift_off_floor(joint, !hip && op.direction == Direction::kFlex, frame, a, work, out);
      continue;
    }
    drops[k] = st.drop;
    ++out->stance_frames;
    out->stance_drop = std::max(out->stance_drop, st.vertical);
    out->moves_root = true;
    if (st.limited) ++out->stance_limited;
  }
  if (!leg) return;
  // The leg is moved on purpose (no foot clean-up) only where its foot was never planted, or a hip
  // lifted it.
  const bool left = joint == kLeftHip || joint == kLeftKnee || joint == kLeftAnkle;
  (left ? out->left_leg : out->right_leg) = out->stance_frames == 0 || lifted;
  if (!stretch || out->stance_frames == 0) return;
  std::vector<double> all(static_cast<size_t>(work->frame_count()), std::nan(""));
  std::vector<std::array<FootPin, 2>> all_pins(static_cast<size_t>(work->frame_count()));
  for (size_t k = 0; k < out->frames.size(); ++k) {
    all[static_cast<size_t>(out->frames[k])] = drops[k];
    all_pins[static_cast<size_t>(out->frames[k])] = pins[k];
  }
  smooth_stance(work, all, all_pins, a, joint);
}

// do_translate on out->frames (the waist moves the body; a limb reaches, helped by toes and hips at
// one moment).
void translate_frames(const TypedOp& op, const MotionAnalysis& a, Motion* work, OpOutcome* out) {
  for (const int frame : out->frames) {
    PoseEditor pose(work, frame);
    const Vec3 offset = translate_offset(op.joint, op.direction, op.amount, a, frame);
    out->magnitude = offset.norm();
    if (op.joint == kPelvis) {
      move_body(&pose, offset, frame, a);
      continue;
    }
    // The toes and hips follow a limb edited at one moment; over a stretch of frames they would
    // switch on and off with the reach and the foot contacts, frame by frame.
    const ReachOutcome r =
        move_limb(&pose, op.joint, pose.position(op.joint) + offset, a, frame, false, out->frames.size() == 1);
    if (r.toes || r.hips) {
      // The feet were placed with the body here; the foot clean-up would pull them back flat.
      out->left_leg = out->right_leg = out->moves_root = true;
      out->on_toes = out->on_toes || r.toes;
    }
  }
}

void mark_legs(int joint, OpOutcome* out) {
  if (joint == kLeftHip || joint == kLeftKnee || joint == kLeftAnkle) out->left_leg = true;
  if (joint == kRightHip || joint == kRightKnee || joint == kRightAnkle) out->right_leg = true;
}

}  // namespace

double translate_factor(Amount amount) {
  if (amount == Amount::kSlightly) return 0.5;
  if (amount == Amount::kALot) return 1.8;
  return 1.0;
}

Vec3 translate_offset(int joint, Direction dir, Amount amount, const MotionAnalysis& a, int frame) {
  const bool waist = joint == kPelvis;
  const double k = translate_factor(amount) * a.body().scale;
  const Vec3 fwd = a.forward(frame);
  const Vec3 side = is_left_joint(joint) ? a.left(frame) : Vec3(-a.left(frame));
  if (dir == Direction::kUp) return Vec3(0, (waist ? 0.08 : 0.25) * k, 0);
  if (dir == Direction::kDown) return Vec3(0, -0.25 * k, 0);
  if (dir == Direction::kForward) return (waist ? 0.15 : 0.25) * k * fwd;
  if (dir == Direction::kBackward) return -(waist ? 0.15 : 0.25) * k * fwd;
  if (dir == Direction::kOutward) return 0.20 * k * side;
  if (dir == Direction::kInward) return -0.15 * k * side;
  return Vec3::Zero();
}

namespace {

// A pin or a relation to another joint or the ground, over its interval of frames.
Status apply_relation_op(const TypedOp& op, const SpatialContext& ctx, Motion* work, OpOutcome* out) {
  const MotionAnalysis& a = *ctx.loaded;
  const int joint = op.joint;
  Status s = ctx.times->resolve_interval(op.time, op.end, &out->first, &out->last);
  if (!s.ok()) return s;
  for (int i = out->first; i <= out->last; ++i) out->frames.push_back(i);
  const bool ground = op.target_kind == TargetKind::kGround;
  const bool in_place = op.target_kind == TargetKind::kInPlace;
  const int other = (ground || in_place) ? -1 : op.target;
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
        target =
            relative_target(Direction::kContact, joint, pa, pose.position(other), false, frame, Amount::kNormal, a);
      }
      out->magnitude = 0;
    } else {
      target =
          relative_target(op.direction, joint, pa, ground ? pa : pose.position(other), ground, frame, op.amount, a);
      out->magnitude = std::max(out->magnitude, (target - pa).norm());
    }
    const bool hands_meet = (joint == kLeftWrist || joint == kRightWrist) &&
                            (other == kLeftWrist || other == kRightWrist) &&
                            (op.kind == OpKind::kFixJoint || op.direction == Direction::kContact);
    if (hands_meet) {
      // Two hands meet halfway: both move, each stopping a few centimetres short of the middle.
      const Vec3 pb = pose.position(other);
      const Vec3 mid = 0.5 * (pa + pb);
      const Vec3 gap = (pa - pb).norm() > 1e-6 ? Vec3((pa - pb).normalized() * 0.04 * a.body().scale) : Vec3::Zero();
      move_limb(&pose, other, mid - gap, a, frame, false);
      target = mid + gap;
    }
    // Pins and contacts hold the body when out of reach; other relations only move the limb.
    const bool drag = op.kind == OpKind::kFixJoint || op.direction == Direction::kContact;
    move_joint_to(&pose, joint, target, frame, a, drag);
  }
  return Status::Ok();
}

}  // namespace

Status apply_spatial_op(const TypedOp& op, const SpatialContext& ctx, Motion* work, OpOutcome* out) {
  const MotionAnalysis& a = *ctx.loaded;
  const int n = a.frame_count();
  const int joint = op.joint;
  if (joint < 0)
    return InvalidArgument(std::string(program::op_name(op.kind)) + ": unknown joint \"" + op.source.joint + "\"");
  out->op = op.source;
  out->typed = op;
  out->joint = joint;
  out->text = program::print_op(op.source);
  out->moves_root = joint == kPelvis && op.kind != OpKind::kRotate;
  mark_legs(joint, out);

  if (op.kind == OpKind::kRotate || op.kind == OpKind::kTranslate) {
    auto f = ctx.times->resolve(op.time, moving_joint(op.joint));
    if (!f.ok()) return f.status();
    if (*f == kEntireMotion) {
      for (int i = 0; i < n; ++i) out->frames.push_back(i);
      out->first = 0;
      out->last = n - 1;
    } else {
      out->frames.push_back(*f);
      out->first = out->last = *f;
    }
    if (op.kind == OpKind::kTranslate && joint == kPelvis && op.direction == Direction::kUp &&
        out->frames.size() == 1) {
      return lift_waist(op, a, work, out);
    }
    if (op.kind == OpKind::kRotate) {
      rotate_frames(op, ctx, work, out);
    } else {
      translate_frames(op, a, work, out);
    }
    return Status::Ok();
  }

  return apply_relation_op(op, ctx, work, out);
}

}  // namespace meo
