// Repeated moments (docs/MEO_LANGUAGE.md, "Repeated moments"): occurrence="all" edits every kick,
// a number the nth, "playhead" the one nearest the playhead; without it, the most extreme one. On a
// clip with several kicks (bandai-eval/dataset-1_kick_normal_001) and a martial-arts clip (cmu-daz/martial/03).
#include <gtest/gtest.h>

#include <cstdio>

#include "clips.hpp"
#include "meo/core/engine/engine.hpp"
#include "meo/core/engine/time_resolver.hpp"
#include "meo/core/program/parser.hpp"
#include "meo/core/program/printer.hpp"
#include "meo/core/program/program_json.hpp"
#include "meo/core/query/motion_query.hpp"
#include "meo/core/rig/canonical_body.hpp"

namespace meo {
namespace {
using namespace canonical;

std::string wrap(const std::string& calls) {
  return "def edit():\n    load_motion(\"motion_0\")\n" + calls + "    save_motion(\"motion_1\")\n";
}

Expected<EditResult> run(const test::Clip& clip, const std::string& calls, int playhead = 0) {
  auto p = program::parse_program(wrap(calls));
  if (!p.ok()) return p.status();
  EditInput in;
  in.loaded = &clip.canonical;
  in.body_height = clip.body_height;
  in.playhead = playhead;
  return run_program(*p, in);
}

// The kicking foot's peaks: the foot of the two with more "highest" occurrences.
std::vector<int> peaks(const test::Clip& clip, const std::string& foot) {
  auto p = program::parse_program(wrap("    do_translate(\"" + foot + "\", \"up\", when_joint(\"" + foot +
                                       "\", \"highest\", occurrence=\"all\"))\n"));
  EXPECT_TRUE(p.ok()) << p.status().message();
  TimeContext tc;
  tc.motion = &clip.canonical;
  tc.body_height = clip.body_height;
  TimeResolver r(tc);
  auto t = program::compile_time(p->ops[0].time);
  EXPECT_TRUE(t.ok()) << t.status().message();
  if (!t.ok()) return {};
  auto f = r.resolve_all(*t, -1);
  EXPECT_TRUE(f.ok()) << f.status().message();
  return f.ok() ? *f : std::vector<int>{};
}

TEST(Occurrence, ParsesPrintsAndRoundTripsThroughJson) {
  auto p = program::parse_program(
      wrap("    do_translate(\"right_foot\", \"up\", when_joint(\"right_foot\", \"highest\", occurrence=\"all\"))\n"
           "    do_rotate(\"left_knee\", \"flex\", as_joint(\"left_foot\", \"highest\", occurrence=2))\n"
           "    do_fix_joint(\"left_hand\", \"in_place\", when_joint(\"right_foot\", \"lowest\", "
           "occurrence=\"playhead\"))\n"));
  ASSERT_TRUE(p.ok()) << p.status().message();
  EXPECT_EQ(p->ops[0].time.occurrence, "all");
  EXPECT_EQ(p->ops[1].time.occurrence, "2");
  EXPECT_EQ(p->ops[2].time.occurrence, "playhead");
  const std::string printed = program::print_program(*p);
  EXPECT_NE(printed.find("occurrence=\"all\""), std::string::npos) << printed;
  EXPECT_NE(printed.find("occurrence=2)"), std::string::npos) << printed;
  auto again = program::parse_program(printed);
  ASSERT_TRUE(again.ok());
  EXPECT_TRUE(*again == *p);
  auto json = program::program_from_json(program::program_to_json(*p));
  ASSERT_TRUE(json.ok()) << json.status().message();
  EXPECT_TRUE(*json == *p);
}

TEST(Occurrence, BadUsesAreRefusedWithClearMessages) {
  struct Bad {
    const char* call;
    const char* expect;
  } bad[] = {
      {"    do_change_speed(\"fast\", before_joint(\"right_foot\", \"highest\", occurrence=\"all\"), "
       "at_global_moment(\"end_of_motion\"))\n",
       "needs occurrence=\"all\" on its end"},
      {"    do_change_speed(\"fast\", before_joint(\"right_foot\", \"highest\"), "
       "after_joint(\"right_foot\", \"highest\", occurrence=\"all\"))\n",
       "needs occurrence=\"all\" on its start"},
      {"    do_rotate(\"left_knee\", \"flex\", when_joint(\"right_foot\", \"highest\", occurrence=\"sometimes\"))\n",
       "is not an occurrence"},
      {"    do_rotate(\"left_knee\", \"flex\", when_joint(\"right_foot\", \"highest\", occurrence=0))\n",
       "from 1 to 1000"},
  };
  for (const Bad& b : bad) {
    auto p = program::parse_program(wrap(b.call));
    ASSERT_FALSE(p.ok()) << b.call;
    EXPECT_NE(p.status().message().find(b.expect), std::string::npos) << p.status().message();
  }
}

void check_clip(const test::Clip& clip) {
  SCOPED_TRACE(clip.name);
  std::string foot = "right_foot";
  std::vector<int> occ = peaks(clip, foot);
  if (std::vector<int> l = peaks(clip, "left_foot"); l.size() > occ.size()) {
    occ = l;
    foot = "left_foot";
  }
  const int ankle = foot == "left_foot" ? kLeftAnkle : kRightAnkle;
  std::printf("  %s: %s highest at %zu frames:", clip.name.c_str(), foot.c_str(), occ.size());
  for (int f : occ) std::printf(" %d", f);
  std::printf("\n");
  ASSERT_GE(occ.size(), 2u) << "the clip should hold several kicks";
  const MotionAnalysis src(clip.canonical, clip.body_height);
  const double s = src.body().scale;

  // Every kick is edited; the report lists the call once per occurrence, under the program's index.
  auto all = run(clip, "    do_translate(\"" + foot + "\", \"up\", when_joint(\"" + foot +
                           "\", \"highest\", occurrence=\"all\"))\n");
  ASSERT_TRUE(all.ok()) << all.status().message();
  ASSERT_EQ(all->report.ops.size(), occ.size());
  const MotionAnalysis out(all->motion, src.body().height, src.body().floor);
  for (size_t i = 0; i < occ.size(); ++i) {
    const OpOutcome& o = all->report.ops[i];
    EXPECT_EQ(o.index, 0);
    EXPECT_EQ(o.first, occ[i]);
    const double raised = out.position(occ[i], ankle).y() - src.position(occ[i], ankle).y();
    std::printf("    kick at frame %d: foot %+.3f m (%s)\n", occ[i], raised, o.passed ? "passed" : "not passed");
    EXPECT_GT(raised, 0.1 * s) << "frame " << occ[i];
  }

  // Without occurrence=, only the highest kick moves.
  auto one = run(clip, "    do_translate(\"" + foot + "\", \"up\", when_joint(\"" + foot + "\", \"highest\"))\n");
  ASSERT_TRUE(one.ok()) << one.status().message();
  ASSERT_EQ(one->report.ops.size(), 1u);
  const MotionAnalysis out1(one->motion, src.body().height, src.body().floor);
  int moved = 0;
  for (int f : occ) moved += out1.position(f, ankle).y() - src.position(f, ankle).y() > 0.05 * s ? 1 : 0;
  EXPECT_EQ(moved, 1);

  // The nth, and the one nearest the playhead.
  auto second = run(
      clip, "    do_translate(\"" + foot + "\", \"up\", when_joint(\"" + foot + "\", \"highest\", occurrence=2))\n");
  ASSERT_TRUE(second.ok()) << second.status().message();
  EXPECT_EQ(second->report.ops[0].first, occ[1]);
  auto near = run(clip,
                  "    do_translate(\"" + foot + "\", \"up\", when_joint(\"" + foot +
                      "\", \"highest\", occurrence=\"playhead\"))\n",
                  occ.back() - 3);
  ASSERT_TRUE(near.ok()) << near.status().message();
  EXPECT_EQ(near->report.ops[0].first, occ.back());
  auto past = run(
      clip, "    do_translate(\"" + foot + "\", \"up\", when_joint(\"" + foot + "\", \"highest\", occurrence=99))\n");
  ASSERT_FALSE(past.ok());
  EXPECT_NE(past.status().message().find(std::to_string(occ.size()) + " times"), std::string::npos)
      << past.status().message();
}

// An interval at every occurrence: the k-th start pairs with the k-th end, one interval a kick.
TEST(Occurrence, EveryKickFasterAndEveryKickWithTheHandsPinned) {
  const test::Clip clip = test::load_clip("bandai kick", "bandai-eval/dataset-1_kick_normal_001.bvh", 0, 0);
  const std::vector<int> occ = peaks(clip, "right_foot");
  ASSERT_GE(occ.size(), 2u);
  auto faster = run(clip,
                    "    do_change_speed(\"fast\", before_joint(\"right_foot\", \"highest\", occurrence=\"all\"), "
                    "after_joint(\"right_foot\", \"highest\", occurrence=\"all\"))\n");
  ASSERT_TRUE(faster.ok()) << faster.status().message();
  ASSERT_EQ(faster->report.ops.size(), occ.size());
  const int beat = static_cast<int>(0.4 * clip.canonical.fps() + 0.5);
  for (size_t i = 0; i < occ.size(); ++i) {
    const OpOutcome& o = faster->report.ops[i];
    EXPECT_EQ(o.index, 0);
    EXPECT_TRUE(o.passed) << o.check;
    std::printf("    kick %zu: %s\n", i + 1, o.check.c_str());
  }
  // Each kick's 0.8 s is shorter: the clip loses about 0.4 s a kick at "fast" (twice the speed).
  const int lost = clip.canonical.frame_count() - faster->motion.frame_count();
  EXPECT_GT(lost, static_cast<int>(occ.size()) * beat / 2) << lost << " frames shorter";
  // Between the kicks: each start (after a kick) pairs with the next end (before the next kick), so
  // two spans for three kicks, each running forwards.
  auto between = run(clip,
                     "    do_change_speed(\"slow\", after_joint(\"right_foot\", \"highest\", occurrence=\"all\"), "
                     "before_joint(\"right_foot\", \"highest\", occurrence=\"all\"))\n");
  ASSERT_TRUE(between.ok()) << between.status().message();
  ASSERT_EQ(between->report.ops.size(), occ.size() - 1);
  for (size_t i = 0; i + 1 < occ.size(); ++i) {
    EXPECT_GT(between->report.ops[i].first, occ[i]);
    EXPECT_LT(between->report.ops[i].first, occ[i + 1]);
  }
  // A pinned hand at every kick, no end: one op a kick, at its peak.
  auto pinned = run(clip,
                    "    do_fix_joint(\"left_hand\", \"in_place\", when_joint(\"right_foot\", \"highest\", "
                    "occurrence=\"all\"))\n");
  ASSERT_TRUE(pinned.ok()) << pinned.status().message();
  ASSERT_EQ(pinned->report.ops.size(), occ.size());
  for (size_t i = 0; i < occ.size(); ++i) EXPECT_EQ(pinned->report.ops[i].first, occ[i]);
}

TEST(Occurrence, EveryKickOfAKickClip) {
  check_clip(test::load_clip("bandai kick", "bandai-eval/dataset-1_kick_normal_001.bvh", 0, 0));
}

TEST(Occurrence, EveryKickOfAMartialArtsClip) {
  check_clip(test::load_clip("cmu-daz/martial/04", "cmu-daz/martial/04.bvh", 0, 0));
}

}  // namespace
}  // namespace meo
