// The motion's own extremes for the notes reader (src/llm/notes_extremes.cpp; docs/NATURAL_LANGUAGE.md,
// "Phases of the motion"), on real clips: one distinct excursion is found where the clip has it and
// not in a walk's cycle, and a change of how far the motion goes is placed there.
#include "notes_extremes.hpp"

#include <gtest/gtest.h>

#include <string>

#include "clips.hpp"
#include "meo/core/program/printer.hpp"
#include "meo/core/session/session.hpp"
#include "meo/llm/rule_translator.hpp"

namespace meo {
namespace {

Session session_on(const std::string& relative, double start, double end) {
  const test::Clip c = test::load_clip(relative, relative, start, end);
  auto s = Session::from_canonical(c.canonical, c.body_height);
  EXPECT_TRUE(s.ok());
  return std::move(s).value();
}

// The ops of the rule translator's reading of `note`, printed, or its refusal.
std::string read(Session& s, const std::string& note, const std::string& context) {
  llm::RuleTranslator rules;
  auto t = rules.translate({note, context, &s});
  if (!t.ok()) return "error: " + t.status().message();
  if (t->kind != Translation::Kind::kProgram) return "refused: " + t->message;
  std::string out;
  for (const auto& op : t->program.ops) out += (out.empty() ? "" : "; ") + program::print_op(op);
  return out;
}

TEST(NotesExtremes, OneExcursionIsFoundAndAWalksCycleIsNot) {
  const test::Clip crouch = test::load_clip("crouch", "cmu-mb/131_01.bvh", 2.5, 4.2);
  const MotionAnalysis c(crouch.canonical, crouch.body_height);
  const auto low = llm::detail::distinct_extreme(c, "waist", "lowest");
  ASSERT_TRUE(low.has_value());
  EXPECT_GT(low->travel, 0.10);
  const auto bottom = llm::detail::clip_extreme(c, false);
  ASSERT_TRUE(bottom.has_value());
  EXPECT_EQ(bottom->joint, "waist") << "a crouch's bottom is the waist's lowest: the head drops with it";

  const test::Clip walk = test::load_clip("walk", "cmu-cc/002_01.bvh", 0, 0);
  const MotionAnalysis w(walk.canonical, walk.body_height);
  EXPECT_FALSE(llm::detail::distinct_extreme(w, "left_foot", "highest").has_value()) << "every step lifts the foot";
  EXPECT_FALSE(llm::detail::distinct_extreme(w, "waist", "lowest").has_value());
  EXPECT_FALSE(llm::detail::clip_extreme(w, true).has_value());
  EXPECT_FALSE(llm::detail::clip_extreme(w, false).has_value());

  const test::Clip bow = test::load_clip("bow", "bandai-eval/dataset-1_bow_normal_001.bvh", 0, 0);
  const MotionAnalysis b(bow.canonical, bow.body_height);
  const auto bow_bottom = llm::detail::clip_extreme(b, false);
  ASSERT_TRUE(bow_bottom.has_value());
  EXPECT_EQ(bow_bottom->joint, "head") << "a bow's bottom is the head's lowest: the trunk folds";
}

TEST(NotesExtremes, HowFarTheMotionGoesIsChangedWhereItGoesFurthest) {
  Session crouch = session_on("cmu-mb/131_01.bvh", 2.5, 4.2);
  const std::string low = "when_joint(\"waist\", \"lowest\")";
  EXPECT_EQ(read(crouch, "get lower", "a dancer"), "do_translate(\"waist\", \"down\", " + low + ")");
  EXPECT_EQ(read(crouch, "sink lower, a little", ""),
            "do_translate(\"waist\", \"down\", " + low + ", amount=\"slightly\")");

  Session leg = session_on("cmu-cc/005_03.bvh", 0.5, 2.0);
  EXPECT_EQ(read(leg, "the left leg higher", "a ballet dancer"),
            "do_translate(\"left_foot\", \"up\", when_joint(\"left_foot\", \"highest\"))");

  Session arm = session_on("cmu-mb/131_01.bvh", 1.5, 2.7);
  EXPECT_EQ(read(arm, "right arm higher", "a dancer"),
            "do_rotate(\"right_shoulder\", \"flex\", when_joint(\"right_hand\", \"highest\"))");

  Session bow = session_on("bandai-eval/dataset-1_bow_normal_001.bvh", 0, 0);
  EXPECT_EQ(read(bow, "bend further at the waist", "a man greets someone"),
            "do_rotate(\"waist\", \"flex\", when_joint(\"head\", \"lowest\"), amount=\"a_lot\")");
  EXPECT_EQ(read(bow, "pause at the bottom of the bow", ""),
            "do_change_speed(\"pause\", when_joint(\"head\", \"lowest\"))");
}

TEST(NotesExtremes, PhasesSaidInTheirOwnWords) {
  // The landing of a leap: the first foot down after the top, for "the contact" and "the plant".
  Session jump = session_on("cmu-mb/01_01.bvh", 4.4, 6.0);
  for (const char* note : {"softer knees at the contact", "bend the knees more on the plant"}) {
    const std::string got = read(jump, note, "a jump");
    EXPECT_NE(got.find("touches_ground"), std::string::npos) << note << ": " << got;
  }
  // "going down" is the way down: before the bottom.
  Session bow = session_on("bandai-eval/dataset-1_bow_normal_001.bvh", 0, 0);
  EXPECT_EQ(read(bow, "bend the knees a little going down", "he bows"),
            "do_rotate(\"left_knee\", \"flex\", before_joint(\"head\", \"lowest\"), amount=\"slightly\"); "
            "do_rotate(\"right_knee\", \"flex\", before_joint(\"head\", \"lowest\"), amount=\"slightly\")");
  // What is held is the movement's extreme; "hold the pose" stays at the playhead.
  Session point = session_on("cmu-mb/131_01.bvh", 1.5, 2.7);
  EXPECT_EQ(read(point, "hold the point a moment", "a dancer points"),
            "do_change_speed(\"pause\", when_joint(\"right_hand\", \"furthest_from_body\"))");
  EXPECT_EQ(read(point, "hold the pose", "a dancer points"), "do_change_speed(\"pause\", get_current_frame())");
  // A "now" followed by the note's words is no playhead; one that ends the note is.
  Session kick = session_on("cmu-daz/martial/03.bvh", 13.5, 16.5);
  EXPECT_EQ(read(kick, "now kick higher please", "a fighter kicks with the left leg"),
            "do_translate(\"left_foot\", \"up\", when_joint(\"left_foot\", \"highest\"))");
  EXPECT_EQ(read(kick, "freeze right now", ""), "do_change_speed(\"pause\", get_current_frame())");
}

TEST(NotesExtremes, ALimbAndItsMovementAreTimedWhereTheyPeak) {
  // A hand sent to the floor reaches it where the scoop takes it lowest, around that moment.
  Session scoop = session_on("cmu-cc/002_06.bvh", 0.0, 3.0);
  EXPECT_EQ(read(scoop, "the right hand has to touch the ground", "a person scoops something up"),
            "do_relative_translate(\"right_hand\", \"ground\", \"contact\", before_joint(\"right_hand\", \"lowest\"), "
            "after_joint(\"right_hand\", \"lowest\"))");
  // One leg in the air is the lifted one, at its highest; both legs in the air are the jump's.
  Session balance = session_on("cmu-cc/005_03.bvh", 0.5, 2.0);
  EXPECT_EQ(read(balance, "straighten the knee of the leg in the air", "a dancer balances on one leg"),
            "do_rotate(\"left_knee\", \"extend\", when_joint(\"left_foot\", \"highest\"))");
  // The kicking foot's shape is shown at the kick; the top of a movement the grammar does not
  // name is the clip's own top.
  Session kick = session_on("cmu-daz/martial/03.bvh", 13.5, 16.5);
  EXPECT_EQ(read(kick, "point the toe", "a fighter kicks with the left leg"),
            "do_rotate(\"left_foot\", \"extend\", when_joint(\"left_foot\", \"highest\"))");
  Session chop = session_on("cmu-cc/002_07.bvh", 2.3, 4.3);
  const std::string got = read(chop, "at the top of the lift, look up", "a person lifts a sword over the head");
  EXPECT_NE(got.find("hand\", \"highest\")"), std::string::npos) << got;
}

TEST(NotesExtremes, AChangeAgainstTheMotionIsAtItsExtremeToo) {
  // A raise held at its top to the end still has its top; "lower" there is less of it.
  Session raise = session_on("bandai-eval/dataset-2_raise-up-left-hand_normal_001.bvh", 0, 0);
  const std::string top = "when_joint(\"left_hand\", \"highest\")";
  EXPECT_EQ(read(raise, "the left hand lower", ""), "do_translate(\"left_hand\", \"down\", " + top + ")");
  EXPECT_EQ(read(raise, "a little lower", ""),
            "do_translate(\"left_hand\", \"down\", " + top + ", amount=\"slightly\")");
  Session both = session_on("bandai-eval/dataset-2_raise-up-both-hands_normal_001.bvh", 0, 0);
  EXPECT_NE(read(both, "both arms higher", "").find("hand\", \"highest\")"), std::string::npos);
  // "hips higher" in a crouch: less deep, at its bottom.
  Session crouch = session_on("cmu-mb/131_01.bvh", 2.5, 4.2);
  EXPECT_EQ(read(crouch, "hips higher", ""), "do_translate(\"waist\", \"up\", when_joint(\"waist\", \"lowest\"))");
}

TEST(NotesExtremes, ABareDegreeDeepensTheClipsOwnExtreme) {
  Session crouch = session_on("cmu-mb/131_01.bvh", 2.5, 4.2);
  EXPECT_EQ(read(crouch, "deeper", ""), "do_translate(\"waist\", \"down\", when_joint(\"waist\", \"lowest\"))");
  Session bow = session_on("bandai-eval/dataset-1_bow_normal_001.bvh", 0, 0);
  EXPECT_EQ(read(bow, "go deeper", ""),
            "do_rotate(\"waist\", \"flex\", when_joint(\"head\", \"lowest\"), amount=\"a_lot\")");
  const std::string higher = read(bow, "a bit higher", "");
  EXPECT_EQ(higher.rfind("do_rotate(\"waist\", \"extend\", when_joint(\"head\", \"lowest\")", 0), 0u) << higher;
  // A walk has no one top or bottom: a bare "deeper" names nothing to change.
  Session walk = session_on("cmu-cc/002_01.bvh", 0, 0);
  EXPECT_EQ(read(walk, "deeper", "").rfind("refused", 0), 0u);
}

// The LLM translator's prompt gets the same phases (src/llm/prompt.cpp).
TEST(NotesExtremes, ThePromptNamesTheClipsExtremes) {
  const test::Clip crouch = test::load_clip("crouch", "cmu-mb/131_01.bvh", 2.5, 4.2);
  const std::string c = llm::detail::clip_phase_notes(crouch.canonical, crouch.body_height);
  EXPECT_NE(c.find("waist lowest (frame "), std::string::npos) << c;
  EXPECT_NE(c.find("Its bottom (\"at the bottom\"): when_joint(\"waist\", \"lowest\")"), std::string::npos) << c;
  const test::Clip walk = test::load_clip("walk", "cmu-cc/002_01.bvh", 0, 0);
  EXPECT_NE(llm::detail::clip_phase_notes(walk.canonical, walk.body_height).find("no one distinct extreme"),
            std::string::npos);
}

// "near the floor" was once next_to the ground, which the language does not define: the reading is
// towards it, a valid program (the translator refuses, never errs, on one it cannot make valid).
TEST(NotesExtremes, NearTheFloorIsTowardsIt) {
  Session slash = session_on("bandai-eval/dataset-1_slash_normal_001.bvh", 5.5, 8.5);
  const std::string got = read(slash, "the right hand should finish down near the floor", "a sword cut");
  EXPECT_NE(got.find("\"ground\", \"towards\""), std::string::npos) << got;
}

TEST(NotesExtremes, TimesSaidBesideTheChange) {
  // A landing said beside a squat verb is its moment; "come up quicker" on a bow is after its bottom.
  Session jump = session_on("cmu-mb/01_01.bvh", 4.4, 6.0);
  EXPECT_NE(read(jump, "sink deeper on the landing", "a jump").find("touches_ground"), std::string::npos);
  Session bow = session_on("bandai-eval/dataset-1_bow_normal_001.bvh", 0, 0);
  EXPECT_EQ(read(bow, "come up quicker", "a man bows"),
            "do_change_speed(\"fast\", after_joint(\"head\", \"lowest\"), at_global_moment(\"end_of_motion\"))");
  // The time clause's own side names the striking hand.
  Session cross = session_on("bandai-eval/dataset-1_punch_normal_002.bvh", 3.0, 4.5);
  EXPECT_EQ(read(cross, "keep the left hand up when you throw the right", "a boxer"),
            "do_translate(\"left_hand\", \"up\", when_joint(\"right_hand\", \"furthest_from_body\"))");
}

TEST(NotesExtremes, NoExtremeKeepsTheWholeMotion) {
  // A walk's knees and hips go as far at every step: the change is the whole time.
  Session walk = session_on("cmu-cc/002_01.bvh", 0, 0);
  const std::string entire = "at_global_moment(\"entire_motion\")";
  EXPECT_EQ(read(walk, "lower the hips a bit", "a person walks"),
            "do_translate(\"waist\", \"down\", " + entire + ", amount=\"slightly\")");
  // A problem read as its fix ("the foot drags": higher) asks no degree of the kick's top.
  Session kick = session_on("cmu-daz/martial/03.bvh", 13.5, 16.5);
  EXPECT_EQ(read(kick, "the left foot drags", ""), "do_translate(\"left_foot\", \"up\", " + entire + ")");
}

}  // namespace
}  // namespace meo
