// Shoulder and hip rotations follow the anatomical planes on every rig (docs/ENGINE.md,
// "Anatomical planes"): flexion moves the hand / knee forward and up, extension backward, abduction
// out to the side. Measured on real clips of the four rigs, in the character's facing frame
// (MotionAnalysis::forward / left at the edited frame); a hip's knee relative to the pelvis.
#include <gtest/gtest.h>

#include <cstdio>

#include "clips.hpp"
#include "meo/core/engine/engine.hpp"
#include "meo/core/fk.hpp"
#include "meo/core/program/parser.hpp"
#include "meo/core/query/motion_query.hpp"
#include "meo/core/rig/canonical_body.hpp"

namespace meo {
namespace {
using namespace canonical;

struct Rig {
  const char* rig;
  const char* file;
  double start, end;
};

const Rig kRigs[] = {
    {"cc", "cmu-cc/007_01.bvh", 0, 0},
    {"cmu31", "cmu-mb/131_01.bvh", 0, 4},
    {"daz", "cmu-daz/martial/03.bvh", 0, 4},
    {"bandai", "bandai-eval/dataset-1_walk_normal_001.bvh", 0, 0},
};

// The frame in the middle half of the clip where `end` hangs lowest below `joint` (relative to the bone lengths).
int hanging_frame(const MotionAnalysis& a, int joint, int mid, int end) {
  const int n = a.frame_count();
  int best = n / 2;
  double best_score = -1;
  for (int f = n / 4; f < 3 * n / 4; ++f) {
    const double len =
        (a.position(f, mid) - a.position(f, joint)).norm() + (a.position(f, end) - a.position(f, mid)).norm();
    const double score = (a.position(f, joint).y() - a.position(f, end).y()) / len;
    if (score > best_score) {
      best_score = score;
      best = f;
    }
  }
  return best;
}

struct Moved {
  double forward = 0, up = 0, outward = 0;
  double mid_forward = 0;  // the elbow / knee when `measured` is the hand / foot
  bool passed = false;
};

// Displacement of `measured` at `frame` after rotating `joint`, in the facing frame of the source (for
// a hip, relative to the pelvis).
Moved rotate(const test::Clip& clip, const MotionAnalysis& a, const std::string& joint, const std::string& dir,
             const std::string& amount, int frame, int measured) {
  const std::string src = "def edit():\n    load_motion(\"motion_0\")\n    do_rotate(\"" + joint + "\", \"" + dir +
                          "\", at_frame(" + std::to_string(frame) + "), amount=\"" + amount +
                          "\")\n    save_motion(\"motion_1\")\n";
  auto p = program::parse_program(src);
  EXPECT_TRUE(p.ok()) << p.status().message();
  EditInput in;
  in.loaded = &clip.canonical;
  in.body_height = clip.body_height;
  auto r = run_program(*p, in);
  EXPECT_TRUE(r.ok()) << r.status().message();
  if (!r.ok()) return {};
  WorldPose after, before;
  compute_world_pose(r->motion, frame, &after);
  compute_world_pose(clip.canonical, frame, &before);
  const size_t k = static_cast<size_t>(measured);
  Vec3 d = after.positions[k] - a.position(frame, measured);
  if (joint.find("_hip") != std::string::npos) {
    // Against the pelvis: a hip on the leg that carries the body keeps its foot and tilts the pelvis
    // about it instead (docs/ENGINE.md, "Planted legs"), so the knee is measured from the hip, the
    // pelvis's own turn taken back out.
    const size_t hip = static_cast<size_t>(kParents[k]), pelvis = static_cast<size_t>(kPelvis);
    const Quat undo = before.rotations[pelvis] * after.rotations[pelvis].conjugate();
    d = undo * (after.positions[k] - after.positions[hip]) - (before.positions[k] - before.positions[hip]);
  }
  const bool left = joint.rfind("left_", 0) == 0;
  Moved m;
  m.forward = d.dot(a.forward(frame));
  m.up = d.y();
  m.outward = d.dot(left ? a.left(frame) : Vec3(-a.left(frame)));
  m.passed = r->report.fidelity_passed == r->report.fidelity_total;
  const int mid = kParents[static_cast<size_t>(measured)];
  m.mid_forward = (after.positions[static_cast<size_t>(mid)] - a.position(frame, mid)).dot(a.forward(frame));
  std::printf(
      "  %-6s %-14s %-6s %-8s frame %4d: forward %+.3f  up %+.3f  outward %+.3f m (elbow/knee forward %+.3f)  fidelity "
      "%s\n",
      clip.name.c_str(), joint.c_str(), dir.c_str(), amount.c_str(), frame, m.forward, m.up, m.outward, m.mid_forward,
      m.passed ? "ok" : "FAILED");
  return m;
}

TEST(AnatomyPlanes, ShoulderFlexionExtensionAbductionOnEveryRig) {
  for (const Rig& rig : kRigs) {
    const test::Clip clip = test::load_clip(rig.rig, rig.file, rig.start, rig.end);
    const MotionAnalysis a(clip.canonical, clip.body_height);
    const int f = hanging_frame(a, kRightShoulder, kRightElbow, kRightWrist);
    const double s = a.body().scale;
    SCOPED_TRACE(std::string(rig.rig) + " " + rig.file + " frame " + std::to_string(f));

    Moved m = rotate(clip, a, "right_shoulder", "flex", "normal", f, kRightWrist);
    EXPECT_GT(m.forward, 0.2 * s);
    EXPECT_GT(m.up, 0.2 * s);
    EXPECT_LT(std::fabs(m.outward), 0.5 * m.forward);
    EXPECT_TRUE(m.passed);

    // Far up: the hand is above the head, the elbow in front of where it hung (a bent elbow may
    // carry the hand itself behind its start), and the arm came up through the front, not the side.
    m = rotate(clip, a, "right_shoulder", "flex", "a_lot", f, kRightWrist);
    EXPECT_GT(m.mid_forward, 0.1 * s);
    EXPECT_GT(m.up, 0.5 * s);
    EXPECT_LT(std::fabs(m.outward), 0.25 * m.up);
    EXPECT_TRUE(m.passed);

    m = rotate(clip, a, "right_shoulder", "extend", "normal", f, kRightWrist);
    EXPECT_LT(m.forward, -0.1 * s);
    EXPECT_LT(std::fabs(m.outward), 0.5 * std::fabs(m.forward));

    m = rotate(clip, a, "right_shoulder", "abduct", "normal", f, kRightWrist);
    EXPECT_GT(m.outward, 0.2 * s);
    EXPECT_GT(m.up, 0.2 * s);
    EXPECT_LT(std::fabs(m.forward), 0.5 * m.outward);
    EXPECT_TRUE(m.passed);
  }
}

TEST(AnatomyPlanes, HipFlexionExtensionAbductionOnEveryRig) {
  for (const Rig& rig : kRigs) {
    const test::Clip clip = test::load_clip(rig.rig, rig.file, rig.start, rig.end);
    const MotionAnalysis a(clip.canonical, clip.body_height);
    const int f = hanging_frame(a, kLeftHip, kLeftKnee, kLeftAnkle);
    const double s = a.body().scale;
    SCOPED_TRACE(std::string(rig.rig) + " " + rig.file + " frame " + std::to_string(f));

    Moved m = rotate(clip, a, "left_hip", "flex", "normal", f, kLeftKnee);
    EXPECT_GT(m.forward, 0.15 * s);
    EXPECT_GT(m.up, 0.05 * s);
    EXPECT_LT(std::fabs(m.outward), 0.5 * m.forward);

    m = rotate(clip, a, "left_hip", "extend", "normal", f, kLeftKnee);
    EXPECT_LT(m.forward, -0.05 * s);
    EXPECT_LT(std::fabs(m.outward), std::fabs(m.forward));

    m = rotate(clip, a, "left_hip", "abduct", "normal", f, kLeftKnee);
    EXPECT_GT(m.outward, 0.08 * s);
    EXPECT_LT(std::fabs(m.forward), 0.5 * m.outward);
  }
}

}  // namespace
}  // namespace meo
