// Planted legs keep their contacts (docs/ENGINE.md, "Planted legs"): knee flex and extend (and
// hip and ankle, in a test of their own, with the hip rule: when a hip keeps its foot, and when it
// lifts the leg) at every time function on walks, jumps and a dance of three rigs keep the
// source-planted feet within
// 2 cm on at least 99% of their frames, and the pelvis moves instead. The three notes the issue
// started from ("walk with the knees bent, like sneaking", "land with your knees bent more", "bend
// your knees more at the start") keep every planted frame. A held-out rig (bandai, eval-only) is
// measured and printed apart.
#include <gtest/gtest.h>

#include <cstdio>
#include <string>
#include <vector>

#include "clips.hpp"
#include "meo/core/engine/engine.hpp"
#include "meo/core/program/parser.hpp"
#include "meo/core/query/motion_query.hpp"
#include "meo/core/rig/canonical_body.hpp"

namespace meo {
namespace {

std::string program_of(const std::vector<std::string>& calls) {
  std::string p = "def edit():\n    load_motion(\"motion_0\")\n";
  for (const auto& c : calls) p += "    " + c + "\n";
  return p + "    save_motion(\"motion_1\")\n";
}

Expected<EditResult> run(const test::Clip& clip, const std::vector<std::string>& calls) {
  auto p = program::parse_program(program_of(calls));
  if (!p.ok()) return p.status();
  EditInput in;
  in.loaded = &clip.canonical;
  in.body_height = clip.body_height;
  in.playhead = clip.canonical.frame_count() / 2;
  return run_program(*p, in);
}

std::vector<std::string> times(int frames) {
  return {"at_frame(" + std::to_string(frames / 3) + ")",
          "at_global_moment(\"start_of_motion\")",
          "at_global_moment(\"middle_of_motion\")",
          "at_global_moment(\"end_of_motion\")",
          "at_global_moment(\"entire_motion\")",
          "when_joint(\"waist\", \"lowest\")",
          "when_joint(\"left_foot\", \"touches_ground\")",
          "after_joint(\"right_foot\", \"leaves_ground\")",
          "get_current_frame()",
          "at_frame(" + std::to_string(frames / 4) + ", is_verb=True)"};
}

struct Tally {
  int planted = 0, lost = 0, edits = 0, lowered = 0;
  double worst_penetration = 0;
};

// Flex and extend of `joints` (each on both sides: "knee" is left_knee and right_knee) at every time.
Tally sweep(const test::Clip& clip, const std::vector<std::string>& joints) {
  Tally t;
  std::vector<std::string> sided;
  for (const auto& j : joints) {
    sided.push_back("left_" + j);
    sided.push_back("right_" + j);
  }
  for (const std::string& joint : sided) {
    for (const std::string dir : {"flex", "extend"}) {
      for (const auto& time : times(clip.canonical.frame_count())) {
        const std::string call = "do_rotate(\"" + joint + "\", \"" + dir + "\", " + time + ")";
        auto r = run(clip, {call});
        // A time the clip does not have (a foot that never leaves the ground in a pick-up) is an
        // error naming it; the sweep goes on without that edit.
        const bool no_such_time = !r.ok() && r.status().message().find(" never ") != std::string::npos;
        EXPECT_TRUE(r.ok() || no_such_time) << clip.name << ": " << call << ": " << r.status().message();
        if (!r.ok()) continue;
        const Plausibility& p = r->report.plausibility;
        t.planted += p.planted_frames;
        t.lost += p.planted_lost;
        t.worst_penetration = std::max(t.worst_penetration, p.worst_penetration);
        ++t.edits;
        if (r->report.ops.front().stance_frames > 0 && r->report.ops.front().stance_drop > 0.005) ++t.lowered;
        if (!p.plausible()) std::printf("  %s: %s: %s\n", clip.name.c_str(), call.c_str(), p.problem.c_str());
      }
    }
  }
  std::printf(
      "%-44s %3d edits: planted feet kept on %d of %d frames (%.2f%% lost), worst penetration %.3f m, "
      "pelvis lowered in %d\n",
      clip.name.c_str(), t.edits, t.planted - t.lost, t.planted, 100.0 * t.lost / std::max(1, t.planted),
      t.worst_penetration, t.lowered);
  return t;
}

TEST(Stance, KneesOnPlantedLegsKeepTheFeetOnTheGround) {
  const std::vector<test::Clip> clips = {
      test::walk_clip(),
      test::jump_clip(),
      test::dance_clip(),
      test::kick_clip(),
      test::load_clip("walk (cmu-mb/131_01, cmu31, 1-5 s)", "cmu-mb/131_01.bvh", 1.0, 5.0),
      test::load_clip("walk (cmu-cc/007_04, slow walk)", "cmu-cc/007_04.bvh", 0, 0)};
  Tally all;
  for (const auto& clip : clips) {
    const Tally t = sweep(clip, {"knee"});
    all.planted += t.planted;
    all.lost += t.lost;
    all.edits += t.edits;
    all.lowered += t.lowered;
    EXPECT_LE(t.lost, 0.01 * t.planted) << clip.name;
    EXPECT_LE(t.worst_penetration, 0.02) << clip.name;
  }
  std::printf("all: %d edits, planted feet kept on %d of %d frames (%.2f%% lost), pelvis lowered in %d\n", all.edits,
              all.planted - all.lost, all.planted, 100.0 * all.lost / std::max(1, all.planted), all.lowered);
  EXPECT_GT(all.lowered, all.edits / 4);  // the body moved instead of the feet
  // Held out (bandai, eval-only: never tuned on): printed apart.
  const test::Clip held =
      test::load_clip("held out: walk (bandai, eval-only)", "bandai-eval/dataset-1_walk_normal_001.bvh", 0, 0);
  const Tally h = sweep(held, {"knee"});
  EXPECT_LE(h.lost, 0.01 * h.planted);
}

// Hips and ankles too (ankles on a planted foot flex by the shin moving over the foot; a hip keeps
// its planted foot where the hip rule says so, its own foot then counted, and lifts the leg elsewhere,
// that foot then left out), on walks, a squat-like pick-up and jumps of the four rigs (cc, cmu31, daz;
// bandai held out, eval-only).
TEST(Stance, HipsKneesAnklesOnWalksSquatsJumps) {
  const std::vector<test::Clip> clips = {
      test::walk_clip(),
      test::jump_clip(),
      test::load_clip("squat-like pick-up (cmu-cc/002_06, 1-5 s)", "cmu-cc/002_06.bvh", 1.0, 5.0),
      test::load_clip("walk (cmu-mb/131_01, cmu31, 1-5 s)", "cmu-mb/131_01.bvh", 1.0, 5.0),
      test::load_clip("jumps (cmu-mb/01_01, cmu31, 2-6 s)", "cmu-mb/01_01.bvh", 2.0, 6.0),
      test::kick_clip(),
      test::load_clip("held out: walk (bandai, eval-only)", "bandai-eval/dataset-1_walk_normal_001.bvh", 0, 0)};
  Tally all;
  for (const auto& clip : clips) {
    const Tally t = sweep(clip, {"hip", "ankle"});
    all.planted += t.planted;
    all.lost += t.lost;
    all.edits += t.edits;
    EXPECT_LE(t.lost, 0.01 * t.planted) << clip.name;
    EXPECT_LE(t.worst_penetration, 0.02) << clip.name;
  }
  std::printf("hips and ankles, all: %d edits, planted feet kept on %d of %d frames (%.2f%% lost)\n", all.edits,
              all.planted - all.lost, all.planted, 100.0 * all.lost / std::max(1, all.planted));
}

// A planted ankle flexed: the foot stays flat on its place, the shin moves over it and the measure
// moves toward the limit.
TEST(Stance, AnkleFlexOnAPlantedFootTiltsTheShin) {
  const test::Clip walk = test::walk_clip();
  auto r = run(walk, {"do_rotate(\"left_foot\", \"flex\", when_joint(\"left_foot\", \"touches_ground\"))"});
  ASSERT_TRUE(r.ok()) << r.status().message();
  const auto& o = r->report.ops.front();
  EXPECT_TRUE(o.passed) << o.check;
  EXPECT_GT(o.stance_frames, 0);
  EXPECT_EQ(r->report.plausibility.planted_lost, 0) << r->report.plausibility.problem;
  std::printf("ankle flex on a planted foot: %s; pelvis down %.3f m\n", o.check.c_str(), o.stance_drop);
}

// The three notes: every planted frame kept, no foot through the floor, the pelvis lower.
TEST(Stance, TheThreeNotes) {
  const test::Clip walk = test::walk_clip();
  const test::Clip jump = test::jump_clip();
  struct Note {
    const char* text;
    const test::Clip* clip;
    std::vector<std::string> calls;
  };
  const std::vector<Note> notes = {
      {"walk with the knees bent, like sneaking",
       &walk,
       {"do_rotate(\"left_knee\", \"flex\", at_global_moment(\"entire_motion\"))",
        "do_rotate(\"right_knee\", \"flex\", at_global_moment(\"entire_motion\"))"}},
      {"land with your knees bent more",
       &jump,
       {"do_rotate(\"left_knee\", \"flex\", when_joint(\"left_foot\", \"touches_ground\"))",
        "do_rotate(\"right_knee\", \"flex\", when_joint(\"right_foot\", \"touches_ground\"))"}},
      {"bend your knees more at the start",
       &walk,
       {"do_rotate(\"left_knee\", \"flex\", at_global_moment(\"start_of_motion\"))",
        "do_rotate(\"right_knee\", \"flex\", at_global_moment(\"start_of_motion\"))"}},
  };
  for (const Note& n : notes) {
    auto r = run(*n.clip, n.calls);
    ASSERT_TRUE(r.ok()) << n.text << ": " << r.status().message();
    const Plausibility& p = r->report.plausibility;
    double drop = 0;
    for (const auto& o : r->report.ops) {
      drop = std::max(drop, o.stance_drop);
      EXPECT_TRUE(o.passed) << n.text << ": " << o.check;
    }
    std::printf("\"%s\": planted %d, lost %d, worst rise %.3f m, penetration %.3f m, pelvis down %.3f m\n", n.text,
                p.planted_frames, p.planted_lost, p.worst_rise, p.worst_penetration, drop);
    EXPECT_EQ(p.planted_lost, 0) << n.text << ": " << p.problem;
    EXPECT_LE(p.worst_penetration, 0.02) << n.text;
    EXPECT_GT(drop, 0.02) << n.text;
  }
}

// Over a walk, "knees bent" is a crouch-walk: about 30 degrees more than the source, not most of the
// way to the limit (docs/MEO_LANGUAGE.md, "The operators").
TEST(Stance, KneesBentOverAWalkIsACrouchWalk) {
  const test::Clip walk = test::walk_clip();
  auto r = run(walk, {"do_rotate(\"left_knee\", \"flex\", at_global_moment(\"entire_motion\"))",
                      "do_rotate(\"right_knee\", \"flex\", at_global_moment(\"entire_motion\"))"});
  ASSERT_TRUE(r.ok());
  for (const auto& o : r->report.ops) {
    const double moved = std::stod(o.check.substr(o.check.find("moved ") + 6));
    EXPECT_GE(moved, 20.0) << o.check;
    EXPECT_LE(moved, 40.0) << o.check;
  }
}

// Both knees bent a lot over a dance that crouches on one leg with the other foot lifted: the pelvis
// goes down only as far as the lifted leg can fold to keep its foot above the floor (a lower pelvis
// would leave it no room, and the foot went 4 cm through the floor).
TEST(Stance, ALoweredPelvisLeavesTheLiftedFootAboveTheFloor) {
  const test::Clip dance = test::load_clip("dance (cmu-daz/indian/07, 0-5 s)", "cmu-daz/indian/07.bvh", 0.0, 5.0);
  auto r = run(dance, {"do_rotate(\"left_knee\", \"flex\", at_global_moment(\"entire_motion\"), amount=\"a_lot\")",
                       "do_rotate(\"right_knee\", \"flex\", at_global_moment(\"entire_motion\"), amount=\"a_lot\")"});
  ASSERT_TRUE(r.ok()) << r.status().message();
  const Plausibility& p = r->report.plausibility;
  double drop = 0;
  for (const auto& o : r->report.ops) drop = std::max(drop, o.stance_drop);
  std::printf(
      "both knees bent a lot over a crouching dance: penetration %.3f m, planted lost %d of %d, pelvis down %.3f m\n",
      p.worst_penetration, p.planted_lost, p.planted_frames, drop);
  EXPECT_LE(p.worst_penetration, 0.02) << p.problem;
  EXPECT_EQ(p.planted_lost, 0) << p.problem;
  EXPECT_GT(drop, 0.05);  // the body still goes down
}

// Source-planted foot-frames of `ankle` in the clip.
int contact_frames(const MotionAnalysis& a, int ankle) {
  int n = 0;
  for (int f = 0; f < a.frame_count(); ++f) n += a.in_contact(f, ankle) ? 1 : 0;
  return n;
}

// The hip rule (docs/ENGINE.md, "Planted legs"), over a walk: a hip flexed or extended over the
// whole walk keeps its foot on every frame the source plants it (the feet take turns, so that leg
// carries the body) and the plausibility report counts that foot; the pelvis and trunk tilt about the
// hip instead, the head moving forward for a flex and back for an extend.
TEST(Stance, HipOverAWalkKeepsItsFootAndTiltsTheBody) {
  using namespace canonical;
  const test::Clip walk = test::walk_clip();
  const MotionAnalysis src(walk.canonical, walk.body_height);
  for (const std::string dir : {"flex", "extend"}) {
    auto r = run(walk, {"do_rotate(\"left_hip\", \"" + dir + "\", at_global_moment(\"entire_motion\"))"});
    ASSERT_TRUE(r.ok()) << r.status().message();
    const auto& o = r->report.ops.front();
    const Plausibility& p = r->report.plausibility;
    const MotionAnalysis out(r->motion, src.body().height, src.body().floor);
    double head = 0;  // the head's mean shift along the facing, metres
    for (int f = 0; f < src.frame_count(); ++f)
      head += (out.position(f, kHead) - src.position(f, kHead)).dot(src.forward(f)) / src.frame_count();
    std::printf(
        "left hip %s over a walk: %s; stance frames %d (limited %d); planted %d (both feet: %d), lost %d; "
        "head %+.3f m forward\n",
        dir.c_str(), o.check.c_str(), o.stance_frames, o.stance_limited, p.planted_frames,
        contact_frames(src, kLeftAnkle) + contact_frames(src, kRightAnkle), p.planted_lost, head);
    EXPECT_TRUE(o.passed) << o.check;
    EXPECT_GT(o.stance_frames, 0);
    EXPECT_FALSE(o.left_leg);  // not moved on purpose: its foot is judged
    EXPECT_EQ(p.planted_frames, contact_frames(src, kLeftAnkle) + contact_frames(src, kRightAnkle));
    EXPECT_EQ(p.planted_lost, 0) << p.problem;
    EXPECT_LE(p.worst_penetration, 0.02);
    if (dir == "flex") {
      EXPECT_GT(head, 0.03);
    } else {
      EXPECT_LT(head, -0.03);
    }
  }
}

// Standing (both feet planted): one hip flexed at a moment raises that knee (the foot lifts, left out
// of the count, the other foot kept); both hips flexed at the same moment (a bow) keep both feet and
// tilt the body forward over them, and so does a hip flexed with the waist or its knee.
TEST(Stance, HipAtAMomentLiftsTheLegUnlessBothHipsBow) {
  using namespace canonical;
  const test::Clip stand = test::load_clip("standing cmu-mb/131_01 0-2 s", "cmu-mb/131_01.bvh", 0, 2);
  const MotionAnalysis src(stand.canonical, stand.body_height);
  // The middle of the longest stretch with both feet planted.
  int f = -1;
  for (int g = 0, run = 0, best = 0; g < src.frame_count(); ++g) {
    run = src.in_contact(g, kLeftAnkle) && src.in_contact(g, kRightAnkle) ? run + 1 : 0;
    if (run > best) {
      best = run;
      f = g - run / 2;
    }
  }
  ASSERT_GE(f, 0);
  const std::string at = "at_frame(" + std::to_string(f) + ")";
  {
    auto r = run(stand, {"do_rotate(\"left_hip\", \"flex\", " + at + ")"});
    ASSERT_TRUE(r.ok()) << r.status().message();
    const MotionAnalysis out(r->motion, src.body().height, src.body().floor);
    const double rise = out.position(f, kLeftAnkle).y() - src.position(f, kLeftAnkle).y();
    const Plausibility& p = r->report.plausibility;
    std::printf("one hip flexed standing (frame %d): %s; left foot up %.3f m; planted %d, lost %d\n", f,
                r->report.ops[0].check.c_str(), rise, p.planted_frames, p.planted_lost);
    EXPECT_TRUE(r->report.ops[0].passed);
    EXPECT_TRUE(r->report.ops[0].left_leg);
    EXPECT_GT(rise, 0.05);
    EXPECT_GT(p.planted_frames, 0);  // the right foot
    EXPECT_EQ(p.planted_lost, 0) << p.problem;
  }
  {
    auto r =
        run(stand, {"do_rotate(\"left_hip\", \"flex\", " + at + ")", "do_rotate(\"right_hip\", \"flex\", " + at + ")"});
    ASSERT_TRUE(r.ok()) << r.status().message();
    const MotionAnalysis out(r->motion, src.body().height, src.body().floor);
    const Plausibility& p = r->report.plausibility;
    const double head = (out.position(f, kHead) - src.position(f, kHead)).dot(src.forward(f));
    std::printf("both hips flexed standing (a bow): %s / %s; planted %d, lost %d; head %+.3f m forward\n",
                r->report.ops[0].check.c_str(), r->report.ops[1].check.c_str(), p.planted_frames, p.planted_lost, head);
    for (const auto& o : r->report.ops) {
      EXPECT_TRUE(o.passed) << o.check;
      EXPECT_GT(o.stance_frames, 0);
    }
    EXPECT_EQ(p.planted_frames, contact_frames(src, kLeftAnkle) + contact_frames(src, kRightAnkle));
    EXPECT_EQ(p.planted_lost, 0) << p.problem;
    EXPECT_GT(head, 0.05);
  }
  // The hip with the waist flexed (a bow from the waist) or with its knee flexed (a squat): the foot
  // stays there too.
  for (const std::string& partner :
       {"do_rotate(\"waist\", \"flex\", " + at + ")", "do_rotate(\"left_knee\", \"flex\", " + at + ")"}) {
    auto r = run(stand, {"do_rotate(\"left_hip\", \"flex\", " + at + ")", partner});
    ASSERT_TRUE(r.ok()) << r.status().message();
    const Plausibility& p = r->report.plausibility;
    std::printf("left hip flexed with %s: %s; stance frames %d; planted %d, lost %d\n", partner.c_str(),
                r->report.ops[0].check.c_str(), r->report.ops[0].stance_frames, p.planted_frames, p.planted_lost);
    EXPECT_TRUE(r->report.ops[0].passed) << r->report.ops[0].check;
    EXPECT_GT(r->report.ops[0].stance_frames, 0);
    EXPECT_EQ(p.planted_frames, contact_frames(src, kLeftAnkle) + contact_frames(src, kRightAnkle));
    EXPECT_EQ(p.planted_lost, 0) << p.problem;
  }
}

// The waist moved down a lot and both knees bent over the whole of a dance that hops (both feet in
// the air under a pelvis 40 cm lower): a knee flexed on a leg in the air swung its toe 3.2 cm through
// the floor, the folded leg leaving the foot clean-up no room; the body rises instead.
TEST(Stance, WaistDownThenKneesKeepTheToesAboveTheFloor) {
  const test::Clip dance = test::load_clip("dance (cmu-daz/indian/07)", "cmu-daz/indian/07.bvh", 0.0, 0.0);
  auto r = run(dance, {"do_translate(\"waist\", \"down\", at_global_moment(\"entire_motion\"), amount=\"a_lot\")",
                       "do_rotate(\"left_knee\", \"flex\", at_global_moment(\"entire_motion\"))",
                       "do_rotate(\"right_knee\", \"flex\", at_global_moment(\"entire_motion\"))"});
  ASSERT_TRUE(r.ok()) << r.status().message();
  const Plausibility& p = r->report.plausibility;
  std::printf("waist down a lot, both knees bent, over cmu-daz/indian/07: penetration %.3f m, planted lost %d of %d\n",
              p.worst_penetration, p.planted_lost, p.planted_frames);
  for (const auto& o : r->report.ops) {
    std::printf("  %s: %s\n", o.text.c_str(), o.check.c_str());
    EXPECT_TRUE(o.passed) << o.text << ": " << o.check;
  }
  EXPECT_LE(p.worst_penetration, 0.02) << p.problem;
  EXPECT_EQ(p.planted_lost, 0) << p.problem;
}

}  // namespace
}  // namespace meo
