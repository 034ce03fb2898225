// Reaching past the limb (docs/ENGINE.md, "Reaching past the limb"): a hand or foot asked to go
// beyond its straight limb brings the collar, the trunk, the toes or the hips along; a target within
// reach leaves the pose alone. On real clips: the bandai wave (the arm overhead) and the bandai kick.
#include "meo/core/engine/reach.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>

#include "clips.hpp"
#include "meo/core/engine/engine.hpp"
#include "meo/core/engine/jump.hpp"
#include "meo/core/program/parser.hpp"
#include "meo/core/query/motion_query.hpp"
#include "meo/core/rig/canonical_body.hpp"

namespace meo {
namespace {
using namespace canonical;

EditResult run(const test::Clip& clip, const std::string& op) {
  auto p = program::parse_program("def edit():\n    load_motion(\"motion_0\")\n    " + op +
                                  "\n    save_motion(\"motion_1\")\n");
  EXPECT_TRUE(p.ok()) << p.status().message();
  EditInput in;
  in.loaded = &clip.canonical;
  in.body_height = clip.body_height;
  auto r = run_program(*p, in);
  EXPECT_TRUE(r.ok()) << r.status().message();
  return std::move(r).value();
}

test::Clip wave() {
  return test::load_clip("bandai wave", "bandai-eval/dataset-2_wave-right-hand_normal_001.bvh", 0, 0);
}

int highest(const MotionAnalysis& a, int joint) {
  int best = 0;
  for (int f = 1; f < a.frame_count(); ++f) {
    if (a.position(f, joint).y() > a.position(best, joint).y()) best = f;
  }
  return best;
}

TEST(Reach, ATargetWithinReachLeavesThePoseAsItWas) {
  const test::Clip walk = test::walk_clip();
  const MotionAnalysis a(walk.canonical, walk.body_height);
  Motion work = walk.canonical;
  PoseEditor pose(&work, 80);
  const LimbChain arm = limb_chain(kRightWrist);
  // Five centimetres up brings the hand closer to the shoulder: within comfortable reach (98% of the arm).
  const Vec3 target = pose.position(kRightWrist) + Vec3(0, 0.05, 0);
  const ReachOutcome none = reach_toward(&pose, arm, target, a, 80, true);
  EXPECT_EQ(none.shortfall, 0.0);
  EXPECT_FALSE(none.toes || none.hips);
  for (int j = 0; j < kJointCount; ++j) {
    EXPECT_EQ(work.rotation(80, j).coeffs(), walk.canonical.rotation(80, j).coeffs()) << kNames[static_cast<size_t>(j)];
  }
  EXPECT_EQ(work.root_translation(80), walk.canonical.root_translation(80));
}

TEST(Reach, AHandOverheadLiftsTheShoulderAndRisesOntoTheToes) {
  const test::Clip clip = wave();
  const MotionAnalysis a(clip.canonical, clip.body_height);
  const int f = highest(a, kRightWrist);
  const LimbChain arm = limb_chain(kRightWrist);
  Motion work = clip.canonical;
  PoseEditor pose(&work, f);
  ASSERT_FALSE(at_full_reach(pose, arm, Vec3(0, -1, 0), kFullReachDeg)) << "the arm is not hanging";
  const Vec3 target = pose.position(kRightWrist) + Vec3(0, 0.25 * a.body().scale, 0);
  const double before = (target - pose.position(kRightShoulder)).norm() - 0.98 * limb_length(pose, arm);
  ASSERT_GT(before, 0.05) << "the arm overhead should be short of a hand raised 25 cm";
  const ReachOutcome reached = reach_toward(&pose, arm, target, a, f, true);
  const double left = reached.shortfall;
  EXPECT_TRUE(reached.toes);
  const double shoulder_up = pose.position(kRightShoulder).y() - a.position(f, kRightShoulder).y();
  const double heels_up = std::min(pose.position(kLeftAnkle).y() - a.position(f, kLeftAnkle).y(),
                                   pose.position(kRightAnkle).y() - a.position(f, kRightAnkle).y());
  std::printf("  frame %d: short by %.3f m before, %.3f m after; shoulder +%.3f m, heels +%.3f m\n", f, before, left,
              shoulder_up, heels_up);
  EXPECT_LT(left, before - 0.05);
  EXPECT_GT(shoulder_up, 0.03);
  EXPECT_GT(heels_up, 0.01);
  EXPECT_LE(heels_up, kToeRiseLimit * a.body().scale + 1e-6);
  // The toes stay on the floor where they were.
  for (int toe : {kLeftFoot, kRightFoot}) EXPECT_LT((pose.position(toe) - a.position(f, toe)).norm(), 0.02);
}

TEST(Reach, RaisingAnArmThatIsOverheadMovesTheHandAndChecksAtItsLimit) {
  const test::Clip clip = wave();
  const MotionAnalysis a(clip.canonical, clip.body_height);
  const int f = highest(a, kRightWrist);
  const EditResult r = run(clip, "do_translate(\"right_hand\", \"up\", at_frame(" + std::to_string(f) + "))");
  const MotionAnalysis out(r.motion, a.body().height, a.body().floor);
  ASSERT_EQ(r.report.ops.size(), 1u);
  const OpOutcome& o = r.report.ops[0];
  const double rise = out.position(f, kRightWrist).y() - a.position(f, kRightWrist).y();
  std::printf("  hand +%.3f m at frame %d; %s\n", rise, f, o.check.c_str());
  EXPECT_GT(rise, 0.08);  // 0.041 m with the arm alone
  EXPECT_TRUE(o.passed) << o.check;
  EXPECT_TRUE(o.at_limit) << o.check;
  EXPECT_NE(o.check.find("at its limit"), std::string::npos) << o.check;
  EXPECT_TRUE(at_full_reach(PoseEditor(r.motion, f), limb_chain(kRightWrist), Vec3::UnitY(), kFullReachDeg));
  // Through the whole engine (foot clean-up, infill) the heels rise and the toes stay on the floor.
  EXPECT_TRUE(o.on_toes) << o.check;
  for (int side = 0; side < 2; ++side) {
    const int ankle = side ? kRightAnkle : kLeftAnkle, toe = side ? kRightFoot : kLeftFoot;
    const double heel_up = out.position(f, ankle).y() - a.position(f, ankle).y();
    const double toe_moved = (out.position(f, toe) - a.position(f, toe)).norm();
    std::printf("  %s: heel +%.3f m, toe moved %.4f m\n", kNames[static_cast<size_t>(ankle)], heel_up, toe_moved);
    EXPECT_GT(heel_up, 0.01);
    EXPECT_LT(toe_moved, 0.01);
  }
}

// Largest change of a joint's per-frame velocity (metres per frame per frame): a pop shows here.
double largest_velocity_step(const MotionAnalysis& m, int joint) {
  double worst = 0;
  for (int f = 1; f + 1 < m.frame_count(); ++f) {
    const Vec3 step = m.position(f + 1, joint) - 2 * m.position(f, joint) + m.position(f - 1, joint);
    worst = std::max(worst, step.norm());
  }
  return worst;
}

TEST(Reach, AnEditOverTheWholeMotionDoesNotPopTheBody) {
  const test::Clip clip = wave();
  const MotionAnalysis a(clip.canonical, clip.body_height);
  const EditResult r =
      run(clip, "do_translate(\"right_hand\", \"up\", at_global_moment(\"entire_motion\"), amount=\"a_lot\")");
  const MotionAnalysis out(r.motion, a.body().height, a.body().floor);
  for (int j : {kPelvis, kLeftAnkle, kRightAnkle}) {
    const double src = largest_velocity_step(a, j), edit = largest_velocity_step(out, j);
    std::printf("  %s: largest velocity step %.4f m (source %.4f m)\n", kNames[static_cast<size_t>(j)], edit, src);
    EXPECT_LT(edit, src + 0.005) << kNames[static_cast<size_t>(j)];
  }
  EXPECT_TRUE(r.report.ops[0].passed) << r.report.ops[0].check;
}

// The trunk bends within what a spine does: a hanging hand pushed down or out leans the trunk at
// most 35 degrees sideways, not the 70 a forward bend may take.
TEST(Reach, TheTrunkBendsNoFurtherThanASpineDoes) {
  const test::Clip clip = wave();
  const MotionAnalysis a(clip.canonical, clip.body_height);
  for (const char* dir : {"down", "outward"}) {
    const EditResult r =
        run(clip, std::string("do_translate(\"right_hand\", \"") + dir + "\", at_frame(0), amount=\"a_lot\")");
    const MotionAnalysis out(r.motion, a.body().height, a.body().floor);
    const Vec3 t0 = a.position(0, kNeck) - a.position(0, kSpine1);
    const Vec3 t1 = out.position(0, kNeck) - out.position(0, kSpine1);
    const double bend = rad_to_deg(std::atan2(t0.cross(t1).norm(), t0.dot(t1)));
    std::printf("  hand %s a_lot at frame 0: trunk bent %.1f deg; %s\n", dir, bend, r.report.ops[0].check.c_str());
    EXPECT_LE(bend, 35.5) << dir;
  }
}

TEST(Reach, AHangingArmMustReallyRise) {
  const test::Clip clip = wave();
  const MotionAnalysis a(clip.canonical, clip.body_height);
  const PoseEditor pose(clip.canonical, 0);
  const LimbChain arm = limb_chain(kRightWrist);
  EXPECT_FALSE(at_full_reach(pose, arm, Vec3::UnitY(), kFullReachDeg));
  EXPECT_TRUE(at_full_reach(pose, arm, Vec3(0, -1, 0), kFullReachDeg));
  const EditResult r = run(clip, "do_translate(\"right_hand\", \"up\", at_frame(0))");
  ASSERT_EQ(r.report.ops.size(), 1u);
  EXPECT_TRUE(r.report.ops[0].passed) << r.report.ops[0].check;
  EXPECT_FALSE(r.report.ops[0].at_limit) << r.report.ops[0].check;
}

TEST(Reach, AKickFurtherCarriesTheHipsAndKeepsTheStandingFoot) {
  const test::Clip kick =
      test::load_clip("bandai kick 9.5-11.9 s", "bandai-eval/dataset-1_kick_normal_001.bvh", 9.5, 11.9);
  const MotionAnalysis a(kick.canonical, kick.body_height);
  const EditResult r =
      run(kick, "do_translate(\"right_foot\", \"forward\", when_joint(\"right_foot\", \"highest\"), amount=\"a_lot\")");
  ASSERT_EQ(r.report.ops.size(), 1u);
  const OpOutcome& o = r.report.ops[0];
  const int f = o.first;
  const MotionAnalysis out(r.motion, a.body().height, a.body().floor);
  const Vec3 fwd = a.forward(f);
  const double foot = (out.position(f, kRightAnkle) - a.position(f, kRightAnkle)).dot(fwd);
  const double hips = (out.position(f, kPelvis) - a.position(f, kPelvis)).dot(fwd);
  const double stand = (out.position(f, kLeftAnkle) - a.position(f, kLeftAnkle)).norm();
  std::printf("  frame %d: foot +%.3f m forward, hips +%.3f m, standing ankle moved %.4f m; %s\n", f, foot, hips, stand,
              o.check.c_str());
  ASSERT_TRUE(a.in_contact(f, kLeftAnkle));
  EXPECT_GT(foot, 0.10);  // 0.040 m with the leg alone
  EXPECT_GT(hips, 0.03);
  EXPECT_LT(stand, 0.01);
  EXPECT_TRUE(o.passed) << o.check;
}

}  // namespace
}  // namespace meo
