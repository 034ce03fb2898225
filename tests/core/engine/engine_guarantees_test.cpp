// The guarantees of (docs/ENGINE.md, "The pipeline") on real clips, each tested directly: frames outside every
// window are bit-identical, edited joints reach their targets within 1 cm, no velocity jump at the
// window seams, planted feet stay planted; retiming changes exactly the segment asked for.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "clips.hpp"
#include "meo/core/engine/engine.hpp"
#include "meo/core/engine/operators.hpp"
#include "meo/core/fk.hpp"
#include "meo/core/program/parser.hpp"
#include "meo/core/query/motion_query.hpp"
#include "meo/core/resample.hpp"
#include "meo/core/rig/canonical_body.hpp"

namespace meo {
namespace {
using namespace canonical;

std::string wrap(const std::string& calls) {
  return "def edit():\n    load_motion(\"motion_0\")\n" + calls + "    save_motion(\"motion_1\")\n";
}

EditResult run(const test::Clip& clip, const std::string& calls) {
  auto p = program::parse_program(wrap(calls));
  EXPECT_TRUE(p.ok()) << p.status().message();
  EditInput in;
  in.loaded = &clip.canonical;
  in.body_height = clip.body_height;
  auto r = run_program(*p, in);
  EXPECT_TRUE(r.ok()) << r.status().message();
  return std::move(r).value();
}

bool frame_identical(const Motion& a, const Motion& b, int fa, int fb) {
  for (int j = 0; j < a.joint_count(); ++j) {
    if (!(a.rotation(fa, j).coeffs() == b.rotation(fb, j).coeffs())) return false;
  }
  return a.root_translation(fa) == b.root_translation(fb);
}

bool in_windows(const EditReport& r, int f) {
  for (const auto& w : r.windows) {
    if (f >= w.first && f <= w.last) return true;
  }
  return false;
}

class Guarantees : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    kick_ = new test::Clip(test::kick_clip());
    walk_ = new test::Clip(test::walk_clip());
  }
  static void TearDownTestSuite() {
    delete kick_;
    delete walk_;
  }
  static test::Clip* kick_;
  static test::Clip* walk_;
};
test::Clip* Guarantees::kick_ = nullptr;
test::Clip* Guarantees::walk_ = nullptr;

TEST_F(Guarantees, FramesOutsideWindowsAreBitIdentical) {
  for (const auto* clip : {kick_, walk_}) {
    const EditResult r = run(*clip,
                             "    do_translate(\"left_foot\", \"up\", when_joint(\"left_foot\", \"highest\"))\n"
                             "    do_rotate(\"right_shoulder\", \"abduct\", at_frame(40))\n");
    ASSERT_FALSE(r.report.windows.empty());
    int outside = 0, changed_inside = 0;
    for (int f = 0; f < clip->canonical.frame_count(); ++f) {
      if (in_windows(r.report, f)) {
        changed_inside += frame_identical(r.motion, clip->canonical, f, f) ? 0 : 1;
        continue;
      }
      ++outside;
      EXPECT_TRUE(frame_identical(r.motion, clip->canonical, f, f)) << clip->name << " frame " << f;
    }
    EXPECT_GT(outside, 0) << clip->name;
    EXPECT_GT(changed_inside, 0) << clip->name;
  }
}

TEST_F(Guarantees, EditedJointsReachTheirTargets) {
  const test::Clip& c = *walk_;
  const MotionAnalysis before(c.canonical, c.body_height);
  const int f = c.canonical.frame_count() / 2;
  const EditResult r = run(c, "    do_translate(\"left_hand\", \"forward\", at_frame(" + std::to_string(f) + "))\n");
  const MotionAnalysis after(r.motion, c.body_height);
  const Vec3 target = before.position(f, kLeftWrist) +
                      translate_offset(kLeftWrist, program::Direction::kForward, program::Amount::kNormal, before, f);
  EXPECT_LT((after.position(f, kLeftWrist) - target).norm(), 0.01);

  // A foot fixed in place over a contact run stays on its pin at every frame of it.
  const auto runs = before.contact_runs(kRightAnkle);
  ASSERT_FALSE(runs.empty());
  const auto& run_ = runs[runs.size() / 2];
  const EditResult fixed = run(c, "    do_fix_joint(\"right_foot\", \"in_place\", at_frame(" +
                                      std::to_string(run_.first) + "), at_frame(" + std::to_string(run_.last) + "))\n");
  const MotionAnalysis pinned(fixed.motion, c.body_height);
  for (int k = run_.first; k <= run_.last; ++k) {
    EXPECT_LT((pinned.position(k, kRightAnkle) - pinned.position(run_.first, kRightAnkle)).norm(), 0.01)
        << "frame " << k;
  }
}

TEST_F(Guarantees, NoVelocityJumpAtWindowSeams) {
  // The change of velocity from one frame to the next (second difference), edit minus source, at a
  // seam must be of the same size as just inside the window: a C1 blend has no spike there, while a
  // velocity jump (a linear tent blend, say) gives a seam value many times the interior one.
  for (const auto* clip : {kick_, walk_}) {
    const EditResult r = run(
        *clip, "    do_translate(\"right_hand\", \"up\", at_global_moment(\"middle_of_motion\"), amount=\"a_lot\")\n");
    const auto src = compute_world_positions(clip->canonical, 0, clip->canonical.frame_count());
    const auto out = compute_world_positions(r.motion, 0, r.motion.frame_count());
    const double dt = 1.0 / clip->canonical.fps();
    int seams = 0;
    for (const auto& w : r.report.windows) {
      for (int side = 0; side < 2; ++side) {
        const int b = side == 0 ? w.first : w.last;
        const int in = side == 0 ? 1 : -1;  // direction into the window
        if (b <= 2 || b >= clip->canonical.frame_count() - 3) continue;
        ++seams;
        for (int j = 0; j < kJointCount; ++j) {
          auto dv = [&](int f) {
            auto at = [&](const std::vector<Vec3>& p, int k) {
              return p[static_cast<size_t>(k) * kJointCount + static_cast<size_t>(j)];
            };
            const Vec3 e = at(out, f + 1) - 2 * at(out, f) + at(out, f - 1);
            const Vec3 s = at(src, f + 1) - 2 * at(src, f) + at(src, f - 1);
            return (e - s).norm() / dt;  // m/s gained or lost in one frame
          };
          const double seam = dv(b);
          const double inside = std::max(dv(b + in), dv(b + 2 * in));
          EXPECT_LE(seam, 0.02 + 1.5 * inside) << clip->name << " joint " << j << " seam frame " << b;
          EXPECT_LT(seam, 0.5) << clip->name << " joint " << j << " seam frame " << b;
        }
      }
    }
    EXPECT_GT(seams, 0) << clip->name;
  }
}

TEST_F(Guarantees, PlantedFeetStayPlanted) {
  const test::Clip& c = *walk_;
  const MotionAnalysis before(c.canonical, c.body_height);
  const int f = c.canonical.frame_count() / 2;
  for (const std::string& calls :
       {"    do_translate(\"waist\", \"down\", at_frame(" + std::to_string(f) + "))\n",
        "    do_rotate(\"waist\", \"flex\", at_frame(" + std::to_string(f) + "), amount=\"a_lot\")\n",
        "    do_translate(\"left_hand\", \"up\", at_frame(" + std::to_string(f) + "))\n"}) {
    const EditResult r = run(c, calls);
    const MotionAnalysis after(r.motion, c.body_height);
    int checked = 0;
    for (int k = 0; k < c.canonical.frame_count(); ++k) {
      for (int ankle : {kLeftAnkle, kRightAnkle}) {
        if (!before.in_contact(k, ankle)) continue;
        ++checked;
        EXPECT_LT((after.position(k, ankle) - before.position(k, ankle)).norm(), 0.01) << calls << " frame " << k;
      }
    }
    EXPECT_GT(checked, 20);
  }
}

// An arm raised over the whole clip leaves both legs as they were (within 1e-9 rad: the infill's
// renormalising may move a last bit): the foot clean-up does not solve a planted leg again when its
// foot is where the source had it (a solve would bend a straight leg by its reach margin, up to
// 1.7 deg on cmu-mb 131_01; hosts that write back only changed bones rely on this).
TEST_F(Guarantees, AnArmEditLeavesTheLegsAlone) {
  const test::Clip standing = test::load_clip("standing", "cmu-mb/131_01.bvh", 0, 0);
  const test::Clip walking = test::load_clip("walking", "cmu-cc/007_01.bvh", 0, 0);
  const std::vector<const test::Clip*> clips = {&standing, &walking, walk_, kick_};
  for (const test::Clip* c : clips) {
    for (const char* calls : {"    do_rotate(\"right_shoulder\", \"flex\", at_global_moment(\"entire_motion\"))\n",
                              "    do_translate(\"right_hand\", \"up\", at_global_moment(\"start_of_motion\"))\n"}) {
      const EditResult r = run(*c, calls);
      int changed_arm = 0;
      for (int f = 0; f < c->canonical.frame_count(); ++f) {
        for (int j : {kLeftHip, kRightHip, kLeftKnee, kRightKnee, kLeftAnkle, kRightAnkle, kLeftFoot, kRightFoot}) {
          ASSERT_LT(r.motion.rotation(f, j).angularDistance(c->canonical.rotation(f, j)), 1e-9)
              << c->name << ": " << calls << "joint " << j << " frame " << f;
        }
        changed_arm +=
            r.motion.rotation(f, kRightShoulder).angularDistance(c->canonical.rotation(f, kRightShoulder)) > 1e-3;
      }
      EXPECT_GT(changed_arm, 0) << c->name << ": " << calls << "the edit changed nothing";
    }
  }
}

TEST_F(Guarantees, SpeedChangesTouchOnlyTheirSegment) {
  const test::Clip& c = *walk_;
  const Motion& src = c.canonical;
  const double fps = src.fps();
  const int a = 40, b = 100;
  const EditResult fast = run(c, "    do_change_speed(\"fast\", at_frame(40), at_frame(100))\n");
  // The segment lasts half as long, so the clip is 30 frames shorter.
  EXPECT_EQ(fast.motion.frame_count(), src.frame_count() - (b - a) / 2);
  const int ramp = static_cast<int>(std::lround(0.15 * fps));
  for (int f = 0; f <= a - ramp; ++f) EXPECT_TRUE(frame_identical(fast.motion, src, f, f)) << "before, frame " << f;
  const int shift = (b - a) / 2;
  for (int f = b + ramp; f < src.frame_count(); ++f) {
    EXPECT_TRUE(frame_identical(fast.motion, src, f - shift, f)) << "after, source frame " << f;
  }
  EXPECT_TRUE(fast.report.ops[0].passed) << fast.report.ops[0].check;

  const EditResult slow = run(c, "    do_change_speed(\"slow\", at_frame(40), at_frame(100))\n");
  EXPECT_EQ(slow.motion.frame_count(), src.frame_count() + (b - a));
  EXPECT_TRUE(slow.report.ops[0].passed) << slow.report.ops[0].check;

  const EditResult pause = run(c, "    do_change_speed(\"pause\", at_frame(60))\n");
  EXPECT_EQ(pause.motion.frame_count(), src.frame_count() + static_cast<int>(std::lround(fps)));
  for (int f = 60; f <= 60 + static_cast<int>(fps); ++f) {
    EXPECT_TRUE(frame_identical(pause.motion, src, f, 60)) << "hold frame " << f;
  }
  EXPECT_TRUE(pause.report.ops[0].passed) << pause.report.ops[0].check;
  // The time map says which source moment each output frame shows, and only goes forward.
  for (size_t i = 1; i < pause.time_map.size(); ++i) EXPECT_GE(pause.time_map[i], pause.time_map[i - 1]);
}

TEST_F(Guarantees, TheLoadedMotionIsNeverModified) {
  const test::Clip& c = *kick_;
  const Motion copy = c.canonical;
  run(c,
      "    do_translate(\"waist\", \"down\", at_global_moment(\"entire_motion\"))\n    do_change_speed(\"slow\", "
      "at_frame(10), at_frame(90))\n");
  for (int f = 0; f < copy.frame_count(); ++f) ASSERT_TRUE(frame_identical(copy, c.canonical, f, f));
}

TEST_F(Guarantees, ALongClipGetsTheSameLocalEdit) {
  // The kick, then 30 s more: the same edit at the same frame changes the same frames the same way,
  // and every later frame is the source's.
  const test::Clip& c = *kick_;
  Motion long_clip = c.canonical;
  while (long_clip.duration() < 30) long_clip = *concatenate(long_clip, c.canonical);
  const std::string calls = "    do_translate(\"left_foot\", \"up\", at_frame(166))\n";
  const EditResult a = run(c, calls);
  test::Clip long_c{c.name, long_clip, c.body_height};
  EditInput in;
  auto p = program::parse_program(wrap(calls));
  ASSERT_TRUE(p.ok());
  in.loaded = &long_c.canonical;
  in.body_height = c.body_height;
  in.floor = MotionAnalysis(c.canonical, c.body_height).body().floor;
  auto b = run_program(*p, in);
  ASSERT_TRUE(b.ok()) << b.status().message();
  ASSERT_EQ(b->motion.frame_count(), long_clip.frame_count());
  for (int f = 0; f < c.canonical.frame_count(); ++f) EXPECT_TRUE(frame_identical(a.motion, b->motion, f, f)) << f;
  for (int f = c.canonical.frame_count(); f < long_clip.frame_count(); ++f) {
    ASSERT_TRUE(frame_identical(long_clip, b->motion, f, f)) << f;
  }
  EXPECT_EQ(a.report.keyframes, b->report.keyframes);
  EXPECT_LE(b->report.edited_to, c.canonical.frame_count());
}

TEST_F(Guarantees, ErrorsNameTheProblem) {
  auto p = program::parse_program(wrap("    do_rotate(\"right_knee\", \"flex\", at_frame(5000))\n"));
  ASSERT_TRUE(p.ok());
  EditInput in;
  in.loaded = &walk_->canonical;
  auto r = run_program(*p, in);
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.status().message().find("at_frame(5000)"), std::string::npos) << r.status().message();
  EXPECT_NE(r.status().message().find("171 frames"), std::string::npos) << r.status().message();
}

TEST_F(Guarantees, NumericFrameStringRunsWithAWarningInTheReport) {
  const EditResult r = run(*walk_, "    do_rotate(\"right_knee\", \"flex\", at_frame(\"40\"))\n");
  EXPECT_EQ(r.report.ops.at(0).first, 40);
  ASSERT_EQ(r.report.warnings.size(), 1u);
  EXPECT_NE(r.report.warnings[0].find("read as the number 40"), std::string::npos) << r.report.warnings[0];
}

// Contacts hold (docs/ENGINE.md, "Contacts"): a hand pinned in place, or held on the other hip, stays
// there while a later op bends the waist over its frames; before, the bend carried the pinned hand
// 0.74 m away on the walk (and the pin's own check still passed).
TEST(EngineGuarantees, AHandInContactStaysWhileTheWaistBends) {
  const test::Clip walk = test::load_clip("walk", "cmu-cc/002_01.bvh", 0, 0);
  const test::Clip kick = test::load_clip("kick", "cmu-daz/martial/03.bvh", 13.5, 16.5);
  for (const test::Clip* c : {&walk, &kick}) {
    SCOPED_TRACE(c->name);
    const std::string pin = "    do_fix_joint(\"left_hand\", \"in_place\", at_frame(20), at_frame(100))\n";
    const std::string bend = "    do_rotate(\"waist\", \"flex\", at_frame(60))\n";
    const EditResult r = run(*c, pin + bend);
    WorldPose start, p;
    compute_world_pose(r.motion, 20, &start);
    double worst = 0;
    for (int f = 20; f <= 100; ++f) {
      compute_world_pose(r.motion, f, &p);
      worst = std::max(worst, (p.positions[kLeftWrist] - start.positions[kLeftWrist]).norm());
    }
    EXPECT_LT(worst, 0.02) << "the pinned hand moved " << worst << " m";
    // On the hip: the hand is where the contact alone puts it, bend or no bend.
    const std::string on_hip = "    do_fix_joint(\"right_hand\", \"left_hip\", at_frame(20), at_frame(100))\n";
    const EditResult alone = run(*c, on_hip);
    const EditResult bent = run(*c, on_hip + bend);
    WorldPose a, b;
    compute_world_pose(alone.motion, 60, &a);
    compute_world_pose(bent.motion, 60, &b);
    const double gap_alone = (a.positions[kRightWrist] - a.positions[kLeftHip]).norm();
    const double gap_bent = (b.positions[kRightWrist] - b.positions[kLeftHip]).norm();
    EXPECT_LT(std::abs(gap_bent - gap_alone), 0.02)
        << "hand to hip " << gap_alone << " m alone, " << gap_bent << " m with the waist bent";
  }
}

}  // namespace
}  // namespace meo
