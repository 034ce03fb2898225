#include "meo/core/metrics/fidelity.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "meo/core/engine/anatomy.hpp"
#include "meo/core/engine/reach.hpp"
#include "meo/core/program/typed_program.hpp"
#include "meo/core/rig/canonical_body.hpp"

namespace meo {
using program::Direction;
using program::OpKind;
using program::TargetKind;

namespace {

std::string fmt(const char* f, double a, double b = 0, double c = 0) {
  char buf[256];
  std::snprintf(buf, sizeof buf, f, a, b, c);
  return buf;
}

// Up to 60 evenly spread frames of the op.
std::vector<int> sample_frames(const OpOutcome& op) {
  std::vector<int> out;
  const size_t n = op.frames.size();
  const size_t step = std::max<size_t>(1, n / 60);
  for (size_t i = 0; i < n; i += step) out.push_back(op.frames[i]);
  return out;
}

double joint_floor(const MotionAnalysis& a, int joint) {
  if (joint == canonical::kLeftAnkle || joint == canonical::kRightAnkle) return a.lowest(joint);
  return a.body().floor;
}

// Every foot in contact at `f` (in the source) has its leg at 99% of its length or more after the
// edit, and at least one is: the waist cannot go higher with the feet where they are.
bool planted_legs_straight(const MotionAnalysis& before, const MotionAnalysis& after, int f) {
  const PoseEditor pose(after.motion(), f);
  bool any = false;
  for (int ankle : {canonical::kLeftAnkle, canonical::kRightAnkle}) {
    if (!before.in_contact(f, ankle)) continue;
    const LimbChain leg = limb_chain(ankle);
    if ((pose.position(leg.end) - pose.position(leg.upper)).norm() < 0.99 * limb_length(pose, leg)) return false;
    any = true;
  }
  return any;
}

// One frame of a relative_translate or fix_joint: whether the relation holds, and the distance or
// height it was judged on. `pin` is where a fix_joint to the ground or in place holds the joint.
bool relation_holds(const program::TypedOp& p, const MotionAnalysis& before, const MotionAnalysis& after, int f,
                    const Vec3& pin, double* measure_out) {
  const double s = before.body().scale;
  const int j = p.joint;
  const bool ground = p.target_kind == TargetKind::kGround;
  const bool in_place = p.target_kind == TargetKind::kInPlace;
  const int other = ground || in_place ? -1 : p.target;
  const double floor = joint_floor(before, j);
  const Vec3 a = after.position(f, j);
  const Vec3 a0 = before.position(f, j);
  bool ok = false;
  double& measure = *measure_out;
  if (p.kind == OpKind::kFixJoint) {
    if (ground || in_place) {
      measure = (a - pin).norm();
      ok = measure <= 0.03 * s && (!ground || a.y() - floor <= 0.08 * s);
    } else {
      measure = (a - after.position(f, other)).norm();
      ok = measure <= 0.15 * s;
    }
  } else if (ground) {
    const double h = a.y() - floor, h0 = a0.y() - floor;
    if (p.direction == Direction::kAbove) ok = h >= 0.15 * s || h - h0 >= 0.1 * s;
    if (p.direction == Direction::kContact) ok = h <= 0.05 * s;
    if (p.direction == Direction::kTowards) ok = h <= h0 - 0.05 * s || h <= 0.05 * s;
    if (p.direction == Direction::kAway) ok = h >= h0 + 0.05 * s;
    measure = h;
  } else {
    const Vec3 b = after.position(f, other);
    const Vec3 b0 = before.position(f, other);
    const Vec3 fwd = after.forward(f);
    const Vec3 side = p.side == program::Side::kLeft ? after.left(f) : Vec3(-after.left(f));
    // The waist's relations are horizontal (a weight shift), like the operator's.
    const Vec3 flat(1, j == canonical::kPelvis ? 0 : 1, 1);
    const double dist = (a - b).cwiseProduct(flat).norm(), dist0 = (a0 - b0).cwiseProduct(flat).norm();
    measure = dist;
    if (p.direction == Direction::kAbove) ok = a.y() >= b.y() + 0.05 * s;
    if (p.direction == Direction::kBelow) ok = a.y() <= b.y() - 0.05 * s;
    if (p.direction == Direction::kInFront) ok = (a - b).dot(fwd) >= 0.05 * s;
    if (p.direction == Direction::kBehind) ok = (a - b).dot(fwd) <= -0.05 * s;
    if (p.direction == Direction::kContact) ok = dist <= 0.15 * s;
    if (p.direction == Direction::kNextTo) ok = dist <= 0.35 * s && (a - b).dot(side) >= 0;
    if (p.direction == Direction::kTowards) ok = dist <= dist0 - 0.05 * s || dist <= 0.15 * s;
    if (p.direction == Direction::kAway) ok = dist >= dist0 + 0.05 * s;
  }
  return ok;
}

// A rotation: on each frame, the joint moved toward the direction's limit by its share (or the
// joint was already within 4 degrees of it: at its limit).
void check_rotate(const MotionAnalysis& before, const MotionAnalysis& after, const std::vector<int>& frames,
                  OpOutcome* op, int* good, int* at_limit) {
  const int j = op->joint;
  const program::TypedOp& p = op->typed;
  const bool stretch = op->last > op->first;  // a posture over the clip: a capped change (anatomy.hpp)
  double moved_sum = 0;
  const bool ankle = j == canonical::kLeftAnkle || j == canonical::kRightAnkle;
  const MeasureReference ref = ankle ? measure_reference(before) : MeasureReference{};  // the loaded clip's
  for (int f : frames) {
    const double d0 = measure_rotation(PoseEditor(before.motion(), f), j, p.direction, ref).distance();
    const double d1 = measure_rotation(PoseEditor(after.motion(), f), j, p.direction, ref).distance();
    const double fraction = stretch ? stretch_rotation_fraction(p.amount, d0) : rotation_fraction(p.amount);
    moved_sum += d0 - d1;
    if (d0 < 4.0) ++*at_limit;
    if (d0 < 4.0 || d0 - d1 >= std::max(2.0, 0.5 * fraction * d0)) ++*good;
  }
  op->check = fmt("moved %.1f deg toward the ", moved_sum / static_cast<double>(std::max<size_t>(1, frames.size()))) +
              program::word(p.direction) + " limit on average";
}

// A translation that cannot go further on frame f: a joint at the floor (or a leg already
// straight) asked down, a hand or foot at full reach, or a waist asked up with the planted legs
// straight.
bool translate_at_limit(const MotionAnalysis& before, const MotionAnalysis& after, const OpOutcome& op, int f,
                        const Vec3& want, double along) {
  const int j = op.joint;
  const program::TypedOp& p = op.typed;
  const double s = before.body().scale;
  // A foot already on the floor cannot go lower: it is at its limit, like a joint at its stop.
  // A leg already straight cannot push the foot further away either.
  const bool foot = j == canonical::kLeftAnkle || j == canonical::kRightAnkle;
  const bool at_floor =
      p.direction == Direction::kDown && j != canonical::kPelvis &&
      (after.position(f, j).y() <= joint_floor(before, j) + 0.02 * s ||
       (foot &&
        measure_rotation(PoseEditor(after.motion(), f),
                         j == canonical::kLeftAnkle ? canonical::kLeftKnee : canonical::kRightKnee, Direction::kExtend)
                .distance() < 5.0));
  // A hand or foot at the end of its straight limb, pointing the asked way, cannot go further
  // without moving the shoulder or hip (docs/ENGINE.md, "Reaching past the limb").
  const bool full_reach = along >= 0 && (j == canonical::kLeftWrist || j == canonical::kRightWrist || foot) &&
                          at_full_reach(PoseEditor(after.motion(), f), limb_chain(j), want, kFullReachDeg);
  // A waist asked up while every planted leg is already straight cannot rise without leaving
  // the floor (over a stretch of frames the engine does not jump or rise onto the toes).
  const bool legs_straight = j == canonical::kPelvis && p.direction == Direction::kUp && op.takeoff < 0 && along >= 0 &&
                             planted_legs_straight(before, after, f);
  return at_floor || full_reach || legs_straight;
}

// A translation: on each frame, the joint moved at least half the asked offset the asked way (at a
// jump's apex with both feet off the floor), or it is at its limit.
void check_translate(const MotionAnalysis& before, const MotionAnalysis& after, const std::vector<int>& frames,
                     OpOutcome* op, int* good, int* at_limit) {
  const double s = before.body().scale;
  const int j = op->joint;
  const program::TypedOp& p = op->typed;
  double along_sum = 0, asked_sum = 0;
  bool feet_off = true;  // at a jump's apex both feet are off the floor
  if (op->takeoff >= 0) {
    for (int ankle : {canonical::kLeftAnkle, canonical::kRightAnkle}) {
      feet_off = feet_off && after.position(op->first, ankle).y() >= before.lowest(ankle) + 0.05 * s;
    }
  }
  for (int f : frames) {
    const Vec3 want = translate_offset(p.joint, p.direction, p.amount, before, f);
    const Vec3 moved = after.position(f, j) - before.position(f, j);
    const double along = want.norm() > 0 ? moved.dot(want.normalized()) : 0;
    along_sum += along;
    asked_sum += want.norm();
    const bool limit = translate_at_limit(before, after, *op, f, want, along);
    if (limit) ++*at_limit;
    if ((along >= 0.5 * want.norm() && feet_off) || limit) ++*good;
  }
  const double count = static_cast<double>(std::max<size_t>(1, frames.size()));
  op->check = fmt("moved %.3f m ", along_sum / count) + program::word(p.direction) +
              fmt(" on average (%.3f m asked)", asked_sum / count);
  if (op->takeoff >= 0) {
    op->check = jump_frames_text(*op) + fmt("%.2f s in the air, ", op->air_seconds) +
                (feet_off ? "both feet off the floor at the apex; " : "a foot stayed on the floor at the apex; ") +
                op->check;
  }
  if (op->on_toes) op->check = "rose onto the toes; " + op->check;
}

// relative_translate and fix_joint: the relation holds on each frame (fix_joint: to the position
// of its first frame).
void check_relation(const MotionAnalysis& before, const MotionAnalysis& after, const std::vector<int>& frames,
                    OpOutcome* op, int* good) {
  const program::TypedOp& p = op->typed;
  double worst = 0;
  const Vec3 pin = after.position(op->first, op->joint);
  for (int f : frames) {
    double measure = 0;
    if (relation_holds(p, before, after, f, pin, &measure)) ++*good;
    worst = std::max(worst, measure);
  }
  if (p.kind == OpKind::kFixJoint) op->check = fmt("largest distance from the target %.3f m", worst);
}

}  // namespace

std::string jump_frames_text(const OpOutcome& op) {
  return fmt("jump: take-off frame %.0f, apex frame %.0f, landing frame %.0f, ", op.takeoff, op.first, op.landing);
}

void check_fidelity(const MotionAnalysis& before, const MotionAnalysis& after, OpOutcome* op) {
  // A jump is checked at its apex (docs/ENGINE.md, "Jumps from the ground").
  const auto frames = op->takeoff >= 0 ? std::vector<int>{op->first} : sample_frames(*op);
  int good = 0, at_limit = 0;
  const program::TypedOp& p = op->typed;
  switch (p.kind) {
    case OpKind::kRotate:
      check_rotate(before, after, frames, op, &good, &at_limit);
      break;
    case OpKind::kTranslate:
      check_translate(before, after, frames, op, &good, &at_limit);
      break;
    case OpKind::kRelativeTranslate:
    case OpKind::kFixJoint:
      check_relation(before, after, frames, op, &good);
      break;
    case OpKind::kChangeSpeed:
      return;  // checked by the engine on the retimed motion
  }
  const double share = frames.empty() ? 0.0 : static_cast<double>(good) / static_cast<double>(frames.size());
  const double need = p.kind == OpKind::kFixJoint ? 0.9 : 0.8;
  op->passed = share >= need;
  if (p.kind == OpKind::kRelativeTranslate) op->check = fmt("relation held on %.0f%% of the interval", 100 * share);
  if (p.kind == OpKind::kRotate || p.kind == OpKind::kTranslate) {
    op->check += fmt("; passed on %.0f%% of its frames", 100 * share);
  }
  op->at_limit = at_limit * 2 > static_cast<int>(frames.size());
  if (at_limit > 0) {
    op->check += fmt("; at its limit on %.0f%% of its frames", 100.0 * at_limit / static_cast<double>(frames.size()));
  }
}

}  // namespace meo
