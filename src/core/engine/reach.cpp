#include "meo/core/engine/reach.hpp"

#include <algorithm>
#include <array>
#include <cmath>

#include "meo/core/engine/jump.hpp"
#include "meo/core/rig/canonical_body.hpp"

namespace meo {
using namespace canonical;

namespace {

bool is_hand(int end) { return end == kLeftWrist || end == kRightWrist; }

// How far `target` is beyond 98% of the chain's length from its upper joint (0 when within).
double shortfall(const PoseEditor& pose, const LimbChain& c, const Vec3& target) {
  return std::max(0.0, (target - pose.position(c.upper)).norm() - 0.98 * limb_length(pose, c));
}

// Rotates `pivot` (and everything below it) toward the target about the axis that swings `lever`
// (a joint below the pivot) toward it, by the smallest angle that brings the target within reach,
// at most cap(axis) radians.
template <typename Cap>
void swing_toward(PoseEditor* pose, int pivot, int lever, const LimbChain& c, const Vec3& target, Cap cap) {
  if (shortfall(*pose, c, target) <= 0) return;
  const Vec3 p = pose->position(pivot);
  const Vec3 u = pose->position(lever) - p;
  const Vec3 v = target - p;
  Vec3 axis = u.cross(v);
  if (axis.norm() < 1e-9) return;
  axis.normalize();
  const double reach = 0.98 * limb_length(*pose, c);
  const double full = std::min(std::atan2(u.cross(v).norm(), u.dot(v)), cap(axis));
  auto dist = [&](double th) { return (p + Eigen::AngleAxisd(th, axis) * u - target).norm(); };
  double lo = 0, hi = full;
  if (dist(hi) <= reach) {
    for (int i = 0; i < 30; ++i) {
      const double mid = 0.5 * (lo + hi);
      (dist(mid) > reach ? lo : hi) = mid;
    }
  }
  pose->rotate_world(pivot, Quat(Eigen::AngleAxisd(hi, axis)));
}

}  // namespace

LimbChain limb_chain(int end) {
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

double limb_length(const PoseEditor& pose, const LimbChain& c) {
  return (pose.position(c.mid) - pose.position(c.upper)).norm() + (pose.position(c.end) - pose.position(c.mid)).norm();
}

Vec3 move_body(PoseEditor* pose, Vec3 delta, int frame, const MotionAnalysis& a, bool shorten, int skip) {
  std::array<int, 2> ankles = {kLeftAnkle, kRightAnkle};
  std::array<bool, 2> planted = {a.in_contact(frame, kLeftAnkle) && skip != kLeftAnkle,
                                 a.in_contact(frame, kRightAnkle) && skip != kRightAnkle};
  std::array<Vec3, 2> keep = {pose->position(kLeftAnkle), pose->position(kRightAnkle)};
  auto reaches = [&](int side, const Vec3& d) {
    const LimbChain c = limb_chain(ankles[static_cast<size_t>(side)]);
    return (keep[static_cast<size_t>(side)] - (pose->position(c.upper) + d)).norm() <= 0.995 * limb_length(*pose, c);
  };
  auto reachable = [&](const Vec3& d) {
    for (int s = 0; s < 2; ++s) {
      if (planted[static_cast<size_t>(s)] && !reaches(s, d)) return false;
    }
    return true;
  };
  if (shorten && !reachable(delta) && Vec3(delta.x(), 0, delta.z()).norm() > 0.01) {
    // A weight shift bends the knees: lower the hips (up to 15 cm) until the planted feet reach.
    const double scale = a.body().scale;
    for (double drop = 0.01 * scale; drop <= 0.15 * scale + 1e-9; drop += 0.01 * scale) {
      const Vec3 lowered = delta - Vec3(0, drop, 0);
      if (reachable(lowered)) {
        delta = lowered;
        break;
      }
    }
  }
  if (shorten && !reachable(delta)) {
    double lo = 0, hi = 1;
    for (int i = 0; i < 30; ++i) {
      const double mid = 0.5 * (lo + hi);
      (reachable(mid * delta) ? lo : hi) = mid;
    }
    delta *= lo;
  }
  // Planted feet stay where they are; a foot in the air also keeps its place when it can (a squat
  // lowers the body, not the swinging foot through the floor).
  std::array<bool, 2> resolve = planted;
  for (int s = 0; s < 2; ++s) {
    const bool own = ankles[static_cast<size_t>(s)] == skip;
    resolve[static_cast<size_t>(s)] =
        !own && (planted[static_cast<size_t>(s)] ? (shorten || reaches(s, delta)) : reaches(s, delta));
  }
  pose->translate_root(delta);
  for (int s = 0; s < 2; ++s) {
    if (!resolve[static_cast<size_t>(s)]) continue;
    const LimbChain c = limb_chain(ankles[static_cast<size_t>(s)]);
    const Quat foot = pose->world_rotation(c.end);
    pose->solve_two_bone(c.upper, c.mid, c.end, keep[static_cast<size_t>(s)], default_hinge_axis(*pose, c.mid));
    pose->set_world_rotation(c.end, foot);
  }
  return delta;
}

ReachOutcome reach_toward(PoseEditor* pose, const LimbChain& c, const Vec3& target, const MotionAnalysis& a, int frame,
                          bool body_follows) {
  ReachOutcome done;
  if (shortfall(*pose, c, target) <= 0) return done;
  // The way the end is asked to go: mostly up, mostly horizontal, or neither.
  const Vec3 ask = target - pose->position(c.end);
  const Vec3 flat(ask.x(), 0, ask.z());
  const double ask_norm = std::max(ask.norm(), 1e-9);
  if (is_hand(c.end)) {
    const int collar = kParents[static_cast<size_t>(c.upper)];
    // The collar bone elevates further than it depresses or protracts.
    const bool above = target.y() > pose->position(c.upper).y();
    const double collar_cap = deg_to_rad(above ? kCollarLimitDeg : kCollarOtherDeg);
    swing_toward(pose, collar, c.upper, c, target, [&](const Vec3&) { return collar_cap; });
    swing_toward(pose, kSpine1, c.upper, c, target,
                 [&](const Vec3& axis) { return deg_to_rad(trunk_limit_deg(axis, a, frame)); });
    // Still short of a target above: rise onto the toes of the planted feet. With no foot on the
    // floor (a run's flight) the body rises as much, so an edit over many frames does not drop
    // 5 cm where the contacts end.
    const bool planted = a.in_contact(frame, kLeftAnkle) || a.in_contact(frame, kRightAnkle);
    const double need = std::min(shortfall(*pose, c, target), kToeRiseLimit * a.body().scale);
    if (body_follows && ask.y() >= 0.7 * ask_norm && need > 0) {
      if (planted) {
        rise_onto_toes(pose, a, frame, need);
      } else {
        pose->translate_root(Vec3(0, need, 0));
      }
      done.toes = true;
    }
  } else if (body_follows && flat.norm() >= 0.7 * ask_norm) {
    // A foot reaching out carries the hips after it; the other foot, when planted, keeps its place.
    const double need = std::min(shortfall(*pose, c, target), kHipFollow * a.body().scale);
    if (need > 0) {
      move_body(pose, flat.normalized() * need, frame, a, true, c.end);
      done.hips = true;
    }
  }
  done.shortfall = shortfall(*pose, c, target);
  return done;
}

double trunk_limit_deg(const Vec3& axis, const MotionAnalysis& a, int frame) {
  // A positive turn about the character's left axis tips the chest forward (+Y toward the facing).
  const Vec3 n = axis.normalized();
  const double pitch = n.dot(a.left(frame)), roll = n.dot(a.forward(frame)), yaw = n.y();
  const double pitch_cap = pitch >= 0 ? 70.0 : 25.0;
  const double inv =
      std::sqrt(pitch * pitch / (pitch_cap * pitch_cap) + roll * roll / (35.0 * 35.0) + yaw * yaw / (35.0 * 35.0));
  return inv > 1e-12 ? 1.0 / inv : 70.0;
}

bool at_full_reach(const PoseEditor& pose, const LimbChain& c, const Vec3& dir, double max_deg) {
  const Vec3 limb = pose.position(c.end) - pose.position(c.upper);
  if (limb.norm() < 0.98 * limb_length(pose, c) || dir.norm() < 1e-9) return false;
  const double cosine = limb.normalized().dot(dir.normalized());
  return cosine >= std::cos(deg_to_rad(max_deg));
}

}  // namespace meo
