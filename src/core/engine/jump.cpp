#include "meo/core/engine/jump.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <string>

#include "meo/core/rig/canonical_body.hpp"

namespace meo {
using namespace canonical;

namespace {

constexpr double kGravity = 9.81;        // m/s^2
constexpr double kCrouchSeconds = 0.25;  // the push-off before take-off, the absorption after landing
constexpr double kCrouchDepth = 0.08;    // metres x scale
constexpr double kTuck = 0.5;            // the feet rise this much more than the waist in the air

struct Leg {
  int hip, knee, ankle, toe;
};
constexpr std::array<Leg, 2> kLegs = {
    {{kLeftHip, kLeftKnee, kLeftAnkle, kLeftFoot}, {kRightHip, kRightKnee, kRightAnkle, kRightFoot}}};

// The waist's height over its source path at time t (seconds), and whether the feet are in the air.
double jump_lift(const JumpPlan& p, double t0, double t1, double apex_t, double t, bool* air) {
  *air = false;
  if (t >= t0 && t <= t1) {
    *air = true;
    return std::max(0.0, p.apex_lift - 0.5 * kGravity * (t - apex_t) * (t - apex_t));
  }
  if (t < t0 && t >= t0 - kCrouchSeconds)
    return -p.crouch * std::sin(kPi * (t - (t0 - kCrouchSeconds)) / kCrouchSeconds);
  if (t > t1 && t <= t1 + kCrouchSeconds) return -p.crouch * std::sin(kPi * (t - t1) / kCrouchSeconds);
  return 0.0;
}

}  // namespace

Expected<JumpPlan> plan_jump(const MotionAnalysis& a, int frame, double apex_lift) {
  JumpPlan p;
  const double fps = a.motion().fps();
  const int n = a.frame_count();
  p.apex_lift = apex_lift;
  p.air_seconds = 2.0 * std::sqrt(2.0 * apex_lift / kGravity);
  p.crouch = kCrouchDepth * a.body().scale;
  const double half = 0.5 * p.air_seconds + kCrouchSeconds;  // apex to the end of the crouch
  const double length = (n - 1) / fps;
  if (length < 2 * half) {
    return InvalidArgument("do_translate(\"waist\", \"up\"): a jump " + std::to_string(apex_lift).substr(0, 4) +
                           " m high needs " + std::to_string(2 * half).substr(0, 4) + " s of motion; the clip lasts " +
                           std::to_string(length).substr(0, 4) + " s");
  }
  double apex_t = std::clamp(frame / fps, half, length - half);
  p.moved_apex = std::fabs(apex_t - frame / fps) > 0.5 / fps;
  p.apex = std::clamp(static_cast<int>(std::lround(apex_t * fps)), 0, n - 1);
  apex_t = p.apex / fps;
  auto at = [&](double t) { return std::clamp(static_cast<int>(std::lround(t * fps)), 0, n - 1); };
  p.takeoff = at(apex_t - 0.5 * p.air_seconds);
  p.landing = at(apex_t + 0.5 * p.air_seconds);
  p.crouch_start = std::max(0, static_cast<int>(std::floor((apex_t - half) * fps)));
  p.recover_end = std::min(n - 1, static_cast<int>(std::ceil((apex_t + half) * fps)));
  return p;
}

namespace {

// The loaded root's height at time t (seconds), linear between frames.
double root_height_at(const Motion& m, double t) {
  const double x = std::clamp(t * m.fps(), 0.0, static_cast<double>(m.frame_count() - 1));
  const int f = std::min(static_cast<int>(x), m.frame_count() - 1), g = std::min(f + 1, m.frame_count() - 1);
  return m.root_translation(f).y() + (x - f) * (m.root_translation(g).y() - m.root_translation(f).y());
}

}  // namespace

void apply_jump(const JumpPlan& p, const MotionAnalysis& a, Motion* work) {
  const Motion& loaded = a.motion();
  const double fps = loaded.fps();
  const double apex_t = p.apex / fps;
  const double t0 = apex_t - 0.5 * p.air_seconds, t1 = apex_t + 0.5 * p.air_seconds;
  // In the air the root is ballistic: a parabola under gravity alone from its take-off height to its
  // landing height, t1 - t0 = air_seconds apart (so it peaks g T^2 / 8 = apex_lift above their chord),
  // whatever the source's own root did in between (a walk's bob).
  const double y0 = root_height_at(loaded, t0), y1 = root_height_at(loaded, t1);
  for (int f = p.crouch_start; f <= p.recover_end; ++f) {
    bool air = false;
    double lift = jump_lift(p, t0, t1, apex_t, f / fps, &air);
    if (air) {
      const double t = f / fps;
      lift = y0 + (y1 - y0) * (t - t0) / p.air_seconds + 0.5 * kGravity * (t - t0) * (t1 - t) -
             loaded.root_translation(f).y();
    }
    // The jump places the legs and the waist itself: earlier edits of them here (the foot lifts
    // that asked for the jump) give way to it.
    work->set_root_translation(f, loaded.root_translation(f));
    for (const Leg& l : kLegs) {
      for (int j : {l.hip, l.knee, l.ankle, l.toe}) work->rotation(f, j) = loaded.rotation(f, j);
    }
    if (!air && lift == 0.0) continue;
    PoseEditor pose(work, f);
    std::array<Vec3, 2> feet;
    for (size_t s = 0; s < 2; ++s) {
      // In the air both feet rise with the body and tuck; on the ground they keep their place.
      feet[s] = pose.position(kLegs[s].ankle) + Vec3(0, air ? (1.0 + kTuck) * lift : 0.0, 0);
    }
    pose.translate_root(Vec3(0, lift, 0));
    for (size_t s = 0; s < 2; ++s) {
      const Leg& l = kLegs[s];
      pose.solve_two_bone(l.hip, l.knee, l.ankle, feet[s], default_hinge_axis(pose, l.knee));
    }
  }
}

double rise_onto_toes(PoseEditor* pose, const MotionAnalysis& a, int frame, double lift) {
  double reached = lift;
  std::array<Vec3, 2> ankles;
  std::array<Quat, 2> feet;
  for (size_t s = 0; s < 2; ++s) {
    const Leg& l = kLegs[s];
    ankles[s] = pose->position(l.ankle);
    feet[s] = pose->world_rotation(l.ankle);
    if (!a.in_contact(frame, l.ankle)) continue;
    const double old_y = ankles[s].y();
    // Pivot the foot about the toe joint, about the horizontal axis across the foot.
    const Vec3 toe = pose->position(l.toe);
    const Vec3 heel_to_toe = toe - ankles[s];
    Vec3 across = Vec3(heel_to_toe.x(), 0, heel_to_toe.z()).cross(Vec3::UnitY());
    if (across.norm() < 1e-6) continue;
    across.normalize();
    auto raised = [&](double angle) { return Quat(Eigen::AngleAxisd(angle, across)) * (ankles[s] - toe); };
    // The sign that lifts the ankle, then the smallest angle (at most 50 degrees) that lifts it by `lift`.
    const double sign = raised(0.1).y() > raised(-0.1).y() ? 1.0 : -1.0;
    const double base = (ankles[s] - toe).y();
    double lo = 0, hi = deg_to_rad(50.0);
    if (raised(sign * hi).y() - base < lift) {
      lo = hi;
    } else {
      for (int i = 0; i < 30; ++i) {
        const double mid = 0.5 * (lo + hi);
        (raised(sign * mid).y() - base < lift ? lo : hi) = mid;
      }
      lo = hi;
    }
    const Quat turn(Eigen::AngleAxisd(sign * lo, across));
    ankles[s] = toe + turn * (ankles[s] - toe);
    feet[s] = turn * feet[s];
    reached = std::min(reached, ankles[s].y() - old_y);
  }
  reached = std::max(0.0, reached);
  pose->translate_root(Vec3(0, reached, 0));
  for (size_t s = 0; s < 2; ++s) {
    const Leg& l = kLegs[s];
    pose->solve_two_bone(l.hip, l.knee, l.ankle, ankles[s], default_hinge_axis(*pose, l.knee));
    pose->set_world_rotation(l.ankle, feet[s]);
  }
  return reached;
}

}  // namespace meo
