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

// The loaded root's height at time t (seconds), linear between frames.
double root_height_at(const Motion& m, double t) {
  const double x = std::clamp(t * m.fps(), 0.0, static_cast<double>(m.frame_count() - 1));
  const int f = std::min(static_cast<int>(x), m.frame_count() - 1), g = std::min(f + 1, m.frame_count() - 1);
  return m.root_translation(f).y() + (x - f) * (m.root_translation(g).y() - m.root_translation(f).y());
}

// The ballistic root at time t of a flight from (t0, y0) to (t1, y1): the chord plus g/2 (t-t0)(t1-t).
double ballistic(double t0, double y0, double t1, double y1, double t) {
  return y0 + (y1 - y0) * (t - t0) / (t1 - t0) + 0.5 * kGravity * (t - t0) * (t1 - t);
}

// The highest point of that flight, T = t1 - t0 seconds long.
double ballistic_peak(double y0, double y1, double T) {
  const double u = std::clamp((y1 - y0) / (kGravity * T) + 0.5 * T, 0.0, T);
  return ballistic(0, y0, T, y1, u);
}

// The waist's crouch below its source path at time t (seconds) outside the flight [t0, t1]: a sine
// dip of kCrouchSeconds before take-off and after landing.
double crouch_at(const JumpPlan& p, double t0, double t1, double t) {
  if (t < t0 && t >= t0 - kCrouchSeconds)
    return -p.crouch * std::sin(kPi * (t - (t0 - kCrouchSeconds)) / kCrouchSeconds);
  if (t > t1 && t <= t1 + kCrouchSeconds) return -p.crouch * std::sin(kPi * (t - t1) / kCrouchSeconds);
  return 0.0;
}

// The source's own flight near `frame`: the run of frames with neither foot in contact, 0.15 to 1 s
// long (longer runs are a contact measure that lost the feet, not a jump), holding `frame` or ending
// within 0.5 s of it. Its first and last airborne frames, or false.
bool find_source_flight(const MotionAnalysis& a, int frame, int* first, int* last) {
  const double fps = a.fps();
  const int n = a.frame_count(), reach = static_cast<int>(std::lround(0.5 * fps));
  int best_gap = reach + 1;
  for (int f = 0, run = 0; f <= n; ++f) {
    if (f < n && !a.in_contact(f, kLeftAnkle) && !a.in_contact(f, kRightAnkle)) {
      ++run;
      continue;
    }
    const int s0 = f - run, s1 = f - 1;
    // A run touching the clip's ends is cut off: its take-off or landing is not in the clip.
    if (run >= 0.15 * fps && run <= fps && s0 > 0 && f < n) {
      const int gap = frame < s0 ? s0 - frame : (frame > s1 ? frame - s1 : 0);
      if (gap < best_gap) {
        best_gap = gap;
        *first = s0;
        *last = s1;
      }
    }
    run = 0;
  }
  return best_gap <= reach;
}

// The flight time whose ballistic root, centred on `mid` (seconds) from the source root's height at
// take-off to its height at landing, peaks at `peak`: bisection (the peak grows with the time).
double solve_air_seconds(const Motion& m, double mid, double peak) {
  const auto peak_for = [&](double T) {
    return ballistic_peak(root_height_at(m, mid - 0.5 * T), root_height_at(m, mid + 0.5 * T), T);
  };
  double lo = 0.05, hi = 3.0;
  if (peak_for(lo) >= peak) return lo;
  for (int i = 0; i < 40; ++i) {
    const double T = 0.5 * (lo + hi);
    (peak_for(T) < peak ? lo : hi) = T;
  }
  return 0.5 * (lo + hi);
}

std::string metres(double v) { return std::to_string(v).substr(0, 4); }

}  // namespace

bool in_source_flight(const MotionAnalysis& a, int frame) {
  int s0 = 0, s1 = 0;
  return find_source_flight(a, frame, &s0, &s1) && frame >= s0 && frame <= s1;
}

Expected<JumpPlan> plan_jump(const MotionAnalysis& a, int frame, double apex_lift) {
  JumpPlan p;
  const Motion& m = a.motion();
  const double fps = m.fps();
  const int n = a.frame_count();
  const double length = (n - 1) / fps;
  p.apex_lift = apex_lift;
  p.crouch = kCrouchDepth * a.body().scale;
  // Centred on the source's own flight (its take-off and landing frames, one either side of the
  // airborne run) with the apex over its highest root, or at the asked frame.
  int s0 = 0, s1 = 0;
  p.source_flight = find_source_flight(a, frame, &s0, &s1);
  double mid = frame / fps, source_apex = m.root_translation(frame).y();
  if (p.source_flight) {
    mid = 0.5 * ((s0 - 1) + (s1 + 1)) / fps;
    source_apex = -1e9;
    for (int f = s0; f <= s1; ++f) source_apex = std::max(source_apex, m.root_translation(f).y());
  }
  p.peak = source_apex + apex_lift;
  p.air_seconds = solve_air_seconds(m, mid, p.peak);
  double half = 0.5 * p.air_seconds + kCrouchSeconds;  // the flight's middle to the end of the crouch
  if (length < 2 * half) {
    return InvalidArgument("do_translate(\"waist\", \"up\"): a jump " + metres(apex_lift) + " m high needs " +
                           metres(2 * half) + " s of motion; the clip lasts " + metres(length) + " s");
  }
  const double fitted = std::clamp(mid, half, length - half);
  if (std::fabs(fitted - mid) > 0.5 / fps) {
    // Moved to fit the clip: off the source's flight, over the source's path at the new middle.
    p.moved_apex = true;
    p.source_flight = false;
    mid = fitted;
    p.peak = root_height_at(m, mid) + apex_lift;
    p.air_seconds = solve_air_seconds(m, mid, p.peak);
    half = 0.5 * p.air_seconds + kCrouchSeconds;
    mid = std::clamp(mid, half, length - half);
  }
  p.takeoff_s = mid - 0.5 * p.air_seconds;
  p.landing_s = mid + 0.5 * p.air_seconds;
  auto at = [&](double t) { return std::clamp(static_cast<int>(std::lround(t * fps)), 0, n - 1); };
  const double y0 = root_height_at(m, p.takeoff_s), y1 = root_height_at(m, p.landing_s);
  const double apex_t =
      p.takeoff_s + std::clamp((y1 - y0) / (kGravity * p.air_seconds) + 0.5 * p.air_seconds, 0.0, p.air_seconds);
  p.apex = at(apex_t);
  // The last frame on the ground before the flight and the first one after it.
  p.takeoff = at(std::floor(p.takeoff_s * fps + 1e-9) / fps);
  p.landing = at(std::ceil(p.landing_s * fps - 1e-9) / fps);
  p.crouch_start = std::max(0, static_cast<int>(std::floor((p.takeoff_s - kCrouchSeconds) * fps)));
  p.recover_end = std::min(n - 1, static_cast<int>(std::ceil((p.landing_s + kCrouchSeconds) * fps)));
  return p;
}

void apply_jump(const JumpPlan& p, const MotionAnalysis& a, Motion* work) {
  const Motion& loaded = a.motion();
  const double fps = loaded.fps();
  const double t0 = p.takeoff_s, t1 = p.landing_s;
  // In the air the root is ballistic: a parabola under gravity alone from its take-off height to its
  // landing height (the source root's there), whatever the source's own root did in between (a
  // walk's bob, or its own lower jump).
  const double y0 = root_height_at(loaded, t0), y1 = root_height_at(loaded, t1);
  for (int f = p.crouch_start; f <= p.recover_end; ++f) {
    const double t = f / fps;
    const bool air = t >= t0 && t <= t1;
    const double lift = air ? ballistic(t0, y0, t1, y1, t) - loaded.root_translation(f).y() : crouch_at(p, t0, t1, t);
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
      // In the air both feet rise with the body and tuck (never below their source places); on the
      // ground they keep their place.
      feet[s] = pose.position(kLegs[s].ankle) + Vec3(0, air ? (1.0 + kTuck) * std::max(0.0, lift) : 0.0, 0);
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
