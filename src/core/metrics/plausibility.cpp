#include "meo/core/metrics/plausibility.hpp"

#include <algorithm>
#include <cmath>

#include "meo/core/math/rotation.hpp"
#include "meo/core/rig/canonical_body.hpp"

namespace meo {
using namespace canonical;

namespace {

constexpr double kRadToDeg = 57.29577951308232;

// The rotation step of `joint` from frame f to f + 1 as a rotation vector (radians; the
// small-angle form 2 sin(a/2) axis, exact to 0.1% below 9 degrees a frame, and cheap).
Vec3 angular_step(const Motion& m, int f, int joint) {
  const Quat d = m.rotation(f + 1, joint) * m.rotation(f, joint).conjugate();
  return (d.w() < 0 ? -2.0 : 2.0) * d.vec();
}

// Largest angular velocity and acceleration of any joint over frames [from, to] (steps inside it).
void angular(const Motion& m, int from, int to, double* velocity, double* acceleration) {
  const double fps = m.fps();
  for (int j = 0; j < m.joint_count(); ++j) {
    Vec3 prev = Vec3::Zero();
    for (int f = from; f < to; ++f) {
      const Vec3 step = angular_step(m, f, j);
      *velocity = std::max(*velocity, step.norm() * fps * kRadToDeg);
      if (f > from) *acceleration = std::max(*acceleration, (step - prev).norm() * fps * fps * kRadToDeg);
      prev = step;
    }
  }
}

double jerk_at(const MotionAnalysis& a, int f) {
  const double fps3 = a.fps() * a.fps() * a.fps();
  double worst = 0;
  for (int j = 0; j < kJointCount; ++j) {
    const Vec3 d = a.position(f + 2, j) - 3 * a.position(f + 1, j) + 3 * a.position(f, j) - a.position(f - 1, j);
    worst = std::max(worst, d.norm() * fps3);
  }
  return worst;
}

}  // namespace

Plausibility measure_plausibility(const MotionAnalysis& before, const MotionAnalysis& after,
                                  const std::vector<bool>& left_moved, const std::vector<bool>& right_moved,
                                  const std::vector<Window>& windows) {
  Plausibility p;
  const int n = std::min(before.frame_count(), after.frame_count());
  if (n < 2) return p;
  const double fps = before.fps();
  int skate_frames = 0;
  for (int side = 0; side < 2; ++side) {
    const int ankle = side == 0 ? kLeftAnkle : kRightAnkle;
    const int toe = side == 0 ? kLeftFoot : kRightFoot;
    for (int joint : {ankle, toe}) {
      const double floor = before.lowest(joint);
      for (const Window& w : windows) {  // outside the windows the motion is the source's
        for (int f = std::max(0, w.first); f <= std::min(n - 1, w.last); ++f) {
          p.worst_penetration = std::max(p.worst_penetration, floor - after.position(f, joint).y());
        }
      }
    }
    const std::vector<bool>& moved = side == 0 ? left_moved : right_moved;
    for (int f = 0; f < n; ++f) {
      if (!before.in_contact(f, ankle) || (f < static_cast<int>(moved.size()) && moved[static_cast<size_t>(f)]))
        continue;
      ++p.planted_frames;
      const Vec3 d = after.position(f, ankle) - before.position(f, ankle);
      p.worst_rise = std::max(p.worst_rise, d.y());
      if (d.norm() > kPlantedTolerance * before.body().scale) ++p.planted_lost;
      if (f + 1 < n && before.in_contact(f + 1, ankle)) {
        auto flat = [](const Vec3& v) { return std::hypot(v.x(), v.z()); };
        p.skating += flat(after.position(f + 1, ankle) - after.position(f, ankle)) * fps;
        p.skating_source += flat(before.position(f + 1, ankle) - before.position(f, ankle)) * fps;
        ++skate_frames;
      }
    }
  }
  if (skate_frames) {
    p.skating /= skate_frames;
    p.skating_source /= skate_frames;
  }
  // Inside the windows (and 2 frames around them), where the edit differs from the source.
  for (const Window& w : windows) {
    const int from = std::max(0, w.first - 2), to = std::min(n - 1, w.last + 2);
    angular(after.motion(), from, to, &p.max_angular_velocity, &p.max_angular_acceleration);
    angular(before.motion(), from, to, &p.max_angular_velocity_source, &p.max_angular_acceleration_source);
  }
  for (const Window& w : windows) {
    for (int edge : {w.first, w.last}) {
      for (int f = std::max(1, edge - 2); f <= std::min(n - 3, edge + 2); ++f) {
        p.edge_jerk = std::max(p.edge_jerk, jerk_at(after, f));
        p.edge_jerk_source = std::max(p.edge_jerk_source, jerk_at(before, f));
      }
    }
  }
  return p;
}

}  // namespace meo
