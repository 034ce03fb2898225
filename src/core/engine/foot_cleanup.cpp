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

// True when `ankle` is where the source pose has it and turned as it is there (1 um, 1e-6 rad).
bool already_there(const PoseEditor& pose, int ankle, const WorldPose& source) {
  const size_t a = static_cast<size_t>(ankle);
  return (pose.position(ankle) - source.positions[a]).norm() < 1e-6 &&
         pose.world_rotation(ankle).angularDistance(source.rotations[a]) < 1e-6;
}

// Pitches the foot up about its ankle, in the vertical plane of the foot, until the toe is at or
// above `toe_floor` (a foot placed on the floor flattens onto it instead of pointing into it). The
// ankle stays where its op put it. Returns true when it turned the foot.
bool pitch_toe_up(PoseEditor* pose, int ankle, int toe, double toe_floor, const Vec3& forward) {
  const Vec3 a = pose->position(ankle);
  const Vec3 v = pose->position(toe) - a;
  const double length = v.norm();
  if (length < 1e-6 || a.y() + v.y() >= toe_floor - 1e-4) return false;
  Vec3 flat(v.x(), 0, v.z());
  if (flat.norm() < 1e-6) flat = Vec3(forward.x(), 0, forward.z());
  if (flat.norm() < 1e-6) return false;
  flat.normalize();
  const double rise = std::clamp((toe_floor - a.y()) / length, -1.0, 1.0);
  const Vec3 goal = std::sqrt(1.0 - rise * rise) * flat + rise * Vec3::UnitY();
  const Quat turn = Quat::FromTwoVectors(v / length, goal);
  pose->set_world_rotation(ankle, turn * pose->world_rotation(ankle));
  return true;
}

// No foot goes below the lowest point it reaches in the source, ankle or toe: IK lifts the ankle back
// until both are on that floor.
// Frames in `toe_exempt` (a foot moved on purpose there) clamp the ankle only, as placed by its op,
// and a toe below the floor there pitches the foot up about the ankle (pitch_toe_up).
void clamp_to_floor(const ConstraintSet& c, const MotionAnalysis& src, int ankle, const std::vector<bool>& toe_exempt,
                    Motion* out, int* touched) {
  const int toe = ankle == kLeftAnkle ? kLeftFoot : kRightFoot;
  const double floor = src.lowest(ankle), toe_floor = src.lowest(toe);
  const int knee = ankle == kLeftAnkle ? kLeftKnee : kRightKnee;
  const int hip = ankle == kLeftAnkle ? kLeftHip : kRightHip;
  for (const Window& w : c.windows) {
    for (int f = w.first; f <= w.last; ++f) {
      PoseEditor pose(out, f);
      const Vec3 p = pose.position(ankle);
      const bool toe_too = f >= static_cast<int>(toe_exempt.size()) || !toe_exempt[static_cast<size_t>(f)];
      const double below = std::max(floor - p.y(), toe_too ? toe_floor - pose.position(toe).y() : 0.0);
      if (below > 1e-3) {
        const Quat foot = pose.world_rotation(ankle);
        pose.solve_two_bone(hip, knee, ankle, p + Vec3(0, below, 0), default_hinge_axis(pose, knee));
        pose.set_world_rotation(ankle, foot);
        ++*touched;
      }
      if (!toe_too && pitch_toe_up(&pose, ankle, toe, toe_floor, src.forward(f))) ++*touched;
    }
  }
}

}  // namespace

std::vector<bool> moved_on_purpose(int n, const std::vector<int>& moved, const std::vector<Window>& windows,
                                   int blend) {
  std::vector<bool> exempt(static_cast<size_t>(std::max(0, n)), false);
  for (int m : moved) {
    if (m < 0 || m >= n || exempt[static_cast<size_t>(m)]) continue;
    bool in_window = false;
    for (const Window& w : windows) {
      if (m < w.first || m > w.last) continue;
      in_window = true;
      for (int f = std::max(0, w.first); f <= std::min(n - 1, w.last); ++f) exempt[static_cast<size_t>(f)] = true;
    }
    if (!in_window) {
      for (int f = std::max(0, m - blend); f <= std::min(n - 1, m + blend); ++f) exempt[static_cast<size_t>(f)] = true;
    }
  }
  return exempt;
}

int clean_up_feet(const ConstraintSet& c, const MotionAnalysis& src, Motion* out, const FootCleanupOptions& o) {
  const int n = src.frame_count();
  const int blend = std::max(1, static_cast<int>(std::lround(o.blend_seconds * src.fps())));
  int touched = 0;
  WorldPose source_pose;
  for (int side = 0; side < 2; ++side) {
    clamp_to_floor(c, src, side == 0 ? kLeftAnkle : kRightAnkle,
                   moved_on_purpose(n, side == 0 ? o.left_placed : o.right_placed, c.windows, blend), out, &touched);
    const std::vector<bool> exempt = moved_on_purpose(n, side == 0 ? o.left_moved : o.right_moved, c.windows, blend);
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
        if (d >= blend || exempt[static_cast<size_t>(f)]) continue;
        if (frame_equal(*out, *c.source, f)) continue;
        const double weight = 1.0 - static_cast<double>(d) / blend;
        compute_world_pose(*c.source, f, &source_pose);
        PoseEditor pose(out, f);
        // A foot the edit left where the source had it (an arm raised over a planted leg) is not
        // solved again: the solve would re-bend a straight leg by its reach margin.
        if (already_there(pose, ankle, source_pose)) continue;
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
