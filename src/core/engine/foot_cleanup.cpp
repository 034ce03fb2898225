#include "meo/core/engine/foot_cleanup.hpp"

#include <algorithm>
#include <cmath>

#include "meo/core/engine/pose_editor.hpp"
#include "meo/core/fk.hpp"
#include "meo/core/rig/canonical_body.hpp"

namespace meo {
using namespace canonical;

namespace {

bool frame_equal(const Motion& a, const Motion& b, int f) {
  for (int j = 0; j < a.joint_count(); ++j) {
    if (!(a.rotation(f, j).coeffs() == b.rotation(f, j).coeffs())) return false;
  }
  return a.root_translation(f) == b.root_translation(f);
}

// No foot goes below the lowest point it reaches in the source: IK lifts it back onto that floor.
void clamp_to_floor(const ConstraintSet& c, const MotionAnalysis& src, int ankle, Motion* out, int* touched) {
  const double floor = src.lowest(ankle);
  const int knee = ankle == kLeftAnkle ? kLeftKnee : kRightKnee;
  const int hip = ankle == kLeftAnkle ? kLeftHip : kRightHip;
  for (const Window& w : c.windows) {
    for (int f = w.first; f <= w.last; ++f) {
      PoseEditor pose(out, f);
      const Vec3 p = pose.position(ankle);
      if (p.y() >= floor - 1e-3) continue;
      const Quat foot = pose.world_rotation(ankle);
      pose.solve_two_bone(hip, knee, ankle, Vec3(p.x(), floor, p.z()), default_hinge_axis(pose, knee));
      pose.set_world_rotation(ankle, foot);
      ++*touched;
    }
  }
}

}  // namespace

int clean_up_feet(const ConstraintSet& c, const MotionAnalysis& src, Motion* out, const FootCleanupOptions& o) {
  const int n = src.frame_count();
  const int blend = std::max(1, static_cast<int>(std::lround(o.blend_seconds * src.fps())));
  int touched = 0;
  WorldPose source_pose;
  for (int side = 0; side < 2; ++side) {
    clamp_to_floor(c, src, side == 0 ? kLeftAnkle : kRightAnkle, out, &touched);
    if ((side == 0 && !o.left) || (side == 1 && !o.right)) continue;
    const int hip = side == 0 ? kLeftHip : kRightHip;
    const int knee = side == 0 ? kLeftKnee : kRightKnee;
    const int ankle = side == 0 ? kLeftAnkle : kRightAnkle;
    const auto& contact = src.contacts(ankle);
    // Distance in frames to the nearest contact frame.
    std::vector<int> dist(static_cast<size_t>(n), 1 << 20);
    for (int f = 0, last = -(1 << 20); f < n; ++f) {
      if (contact[static_cast<size_t>(f)]) last = f;
      dist[static_cast<size_t>(f)] = f - last;
    }
    for (int f = n - 1, next = 1 << 21; f >= 0; --f) {
      if (contact[static_cast<size_t>(f)]) next = f;
      dist[static_cast<size_t>(f)] = std::min(dist[static_cast<size_t>(f)], next - f);
    }
    for (const Window& w : c.windows) {
      for (int f = w.first; f <= w.last; ++f) {
        const int d = dist[static_cast<size_t>(f)];
        if (d >= blend) continue;
        if (frame_equal(*out, *c.source, f)) continue;
        const double weight = 1.0 - static_cast<double>(d) / blend;
        compute_world_pose(*c.source, f, &source_pose);
        PoseEditor pose(out, f);
        const Vec3 target =
            pose.position(ankle) + weight * (source_pose.positions[static_cast<size_t>(ankle)] - pose.position(ankle));
        const Quat foot = pose.world_rotation(ankle).slerp(weight, source_pose.rotations[static_cast<size_t>(ankle)]);
        pose.solve_two_bone(hip, knee, ankle, target, default_hinge_axis(pose, knee));
        pose.set_world_rotation(ankle, foot);
        ++touched;
      }
    }
  }
  return touched;
}

}  // namespace meo
