#include "meo/core/metrics/plausibility.hpp"

#include <algorithm>
#include <cmath>

#include "meo/core/math/rotation.hpp"
#include "meo/core/rig/canonical_body.hpp"

namespace meo {
using namespace canonical;

namespace {

constexpr double kRadToDeg = 57.29577951308232;

// The angular velocity of `joint` between frames f and f + 1 (rad per frame, as a rotation vector).
Vec3 angular_step(const Motion& m, int f, int joint) {
  const Quat d = m.rotation(f + 1, joint) * m.rotation(f, joint).conjugate();
  const Eigen::AngleAxisd aa(d.w() < 0 ? Quat(-d.w(), -d.x(), -d.y(), -d.z()) : d);
  return aa.axis() * aa.angle();
}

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
      for (int f = 0; f < n; ++f) {
        p.worst_penetration = std::max(p.worst_penetration, floor - after.position(f, joint).y());
      }
    }
    const std::vector<bool>& moved = side == 0 ? left_moved : right_moved;
    for (int f = 0; f < n; ++f) {
      if (!before.in_contact(f, ankle) || (f < static_cast<int>(moved.size()) && moved[static_cast<size_t>(f)])) continue;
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
  angular(after.motion(), 0, n - 1, &p.max_angular_velocity, &p.max_angular_acceleration);
  angular(before.motion(), 0, n - 1, &p.max_angular_velocity_source, &p.max_angular_acceleration_source);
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
