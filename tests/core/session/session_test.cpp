// Sessions: the motion stack, loading earlier motions (undo, "no, the other hand"), errors that leave
// the session untouched, the playhead, earlier edits preserved, and results on the user's own rig.
#include "meo/core/session/session.hpp"

#include <gtest/gtest.h>

#include "manifest.hpp"
#include "meo/core/bvh/bvh_reader.hpp"
#include "meo/core/fk.hpp"
#include "meo/core/program/parser.hpp"
#include "meo/core/rig/canonical_body.hpp"
#include "meo/llm/rule_translator.hpp"

namespace meo {
namespace {
using namespace canonical;

std::string program(int load, int save, const std::string& calls) {
  return "def edit():\n    load_motion(\"motion_" + std::to_string(load) + "\")\n" + calls +
         "    save_motion(\"motion_" + std::to_string(save) + "\")\n";
}

Session walk_session() {
  auto src = read_bvh_file(test::mocap_file("cmu-cc/002_01.bvh"));
  EXPECT_TRUE(src.ok());
  auto s = Session::from_source(*src);
  EXPECT_TRUE(s.ok()) << s.status().message();
  return std::move(s).value();
}

double wrist_height(const Motion& m, int frame, int wrist) {
  WorldPose p;
  compute_world_pose(m, frame, &p);
  return p.positions[static_cast<size_t>(wrist)].y();
}

TEST(Session, StackGrowsAndEarlierMotionsCanBeLoaded) {
  Session s = walk_session();
  ASSERT_EQ(s.motion_count(), 1);
  auto r1 = s.run(program(0, 1, "    do_translate(\"left_hand\", \"up\", at_frame(80))\n"), "raise your left hand");
  ASSERT_TRUE(r1.ok()) << r1.status().message();
  EXPECT_EQ(s.motion_count(), 2);
  EXPECT_EQ(s.entry(1).loaded_from, 0);
  EXPECT_EQ(s.entry(1).instruction, "raise your left hand");
  EXPECT_GT(wrist_height(s.motion(1), 80, kLeftWrist), wrist_height(s.motion(0), 80, kLeftWrist) + 0.1);

  // "No, the other hand": load motion_0 again; the result is motion_2 and the left hand is as in the source.
  auto r2 = s.run(program(0, 2, "    do_translate(\"right_hand\", \"up\", at_frame(80))\n"), "no, the other hand");
  ASSERT_TRUE(r2.ok()) << r2.status().message();
  EXPECT_EQ(s.entry(2).loaded_from, 0);
  EXPECT_NEAR(wrist_height(s.motion(2), 80, kLeftWrist), wrist_height(s.motion(0), 80, kLeftWrist), 1e-9);
  EXPECT_GT(wrist_height(s.motion(2), 80, kRightWrist), wrist_height(s.motion(0), 80, kRightWrist) + 0.1);
  // Building on motion_1 keeps its edit.
  auto r3 = s.run(program(1, 3, "    do_change_speed(\"fast\", at_global_moment(\"entire_motion\"))\n"));
  ASSERT_TRUE(r3.ok()) << r3.status().message();
  EXPECT_LT(s.motion(3).frame_count(), s.motion(1).frame_count());
}

TEST(Session, FailedEditsLeaveTheSessionUnchanged) {
  Session s = walk_session();
  ASSERT_TRUE(s.run(program(0, 1, "    do_translate(\"left_hand\", \"up\", at_frame(80))\n")).ok());
  const Motion before = s.motion(1);
  const char* bad[] = {"def edit():\n    load_motion(\"motion_1\")\n", "not a program at all"};
  for (const char* text : bad) EXPECT_FALSE(s.run(text).ok());
  auto wrong_save = s.run(program(1, 5, "    do_rotate(\"left_knee\", \"flex\", at_frame(3))\n"));
  ASSERT_FALSE(wrong_save.ok());
  EXPECT_NE(wrong_save.status().message().find("\"motion_2\""), std::string::npos) << wrong_save.status().message();
  auto missing = s.run(program(7, 2, "    do_rotate(\"left_knee\", \"flex\", at_frame(3))\n"));
  ASSERT_FALSE(missing.ok());
  EXPECT_NE(missing.status().message().find("motion_0 to motion_1"), std::string::npos) << missing.status().message();
  auto late = s.run(program(1, 2, "    do_rotate(\"left_knee\", \"flex\", at_frame(100000))\n"));
  ASSERT_FALSE(late.ok());
  EXPECT_EQ(s.motion_count(), 2);
  for (int f = 0; f < before.frame_count(); ++f) {
    for (int j = 0; j < before.joint_count(); ++j) {
      ASSERT_TRUE(before.rotation(f, j).coeffs() == s.motion(1).rotation(f, j).coeffs());
    }
  }
}

TEST(Session, PlayheadDrivesGetCurrentFrame) {
  Session s = walk_session();
  s.set_playhead(120);
  auto r = s.run(program(0, 1, "    do_rotate(\"right_elbow\", \"flex\", get_current_frame())\n"));
  ASSERT_TRUE(r.ok()) << r.status().message();
  EXPECT_EQ(r->ops[0].first, 120);
  s.set_playhead(99999);  // clamped to the last frame
  auto r2 = s.run(program(1, 2, "    do_rotate(\"right_elbow\", \"flex\", get_current_frame())\n"));
  ASSERT_TRUE(r2.ok());
  EXPECT_EQ(r2->ops[0].first, s.motion(1).frame_count() - 1);
}

TEST(Session, EarlierEditsArePreserved) {
  Session s = walk_session();
  ASSERT_TRUE(s.run(program(0, 1, "    do_translate(\"left_hand\", \"up\", at_frame(60))\n")).ok());
  // A second edit 0.5 s later: its window would cover frame 60, which stays as the first edit left it.
  auto r = s.run(program(1, 2, "    do_translate(\"left_hand\", \"forward\", at_frame(90))\n"));
  ASSERT_TRUE(r.ok()) << r.status().message();
  EXPECT_NE(std::find(r->preserved.begin(), r->preserved.end(), 60), r->preserved.end());
  for (int j = 0; j < s.motion(1).joint_count(); ++j) {
    EXPECT_TRUE(s.motion(2).rotation(60, j).coeffs() == s.motion(1).rotation(60, j).coeffs()) << "joint " << j;
  }
}

TEST(Session, ResultsComeBackOnTheUsersRig) {
  Session s = walk_session();
  ASSERT_TRUE(s.has_source_rig());
  ASSERT_TRUE(s.run(program(0, 1, "    do_change_speed(\"slow\", at_frame(40), at_frame(100))\n")).ok());
  auto rig = s.motion_on_source_rig(1);
  ASSERT_TRUE(rig.ok()) << rig.status().message();
  EXPECT_EQ(rig->frame_count(), s.motion(1).frame_count());
  EXPECT_GT(rig->joint_count(), 90);  // the Character Creator skeleton, fingers included
  auto zero = s.motion_on_source_rig(0);
  ASSERT_TRUE(zero.ok());
  EXPECT_FALSE(s.motion_on_source_rig(9).ok());
}

TEST(Session, JsonProgramsRunToo) {
  Session s = walk_session();
  auto r = s.run(
      "{\"format\":\"meo-program\",\"version\":1,\"load\":\"motion_0\",\"save\":\"motion_1\",\"ops\":[{\"op\":"
      "\"rotate\","
      "\"joint\":\"head\",\"direction\":\"flex\",\"time\":{\"fn\":\"at_global_moment\",\"moment\":\"entire_motion\"}}]"
      "}");
  ASSERT_TRUE(r.ok()) << r.status().message();
  EXPECT_EQ(r->fidelity_passed, 1);
}

// Undo after undo keeps stepping back through the edits, then says there is nothing left.
TEST(Session, UndoWalksBackTheStack) {
  Session s = walk_session();
  ASSERT_TRUE(s.run(program(0, 1, "    do_translate(\"left_hand\", \"up\", at_frame(80))\n")).ok());
  ASSERT_TRUE(s.run(program(1, 2, "    do_translate(\"right_hand\", \"up\", at_frame(80))\n")).ok());
  ASSERT_TRUE(s.run(program(2, 3, "    do_rotate(\"left_knee\", \"flex\", at_frame(40))\n")).ok());
  EXPECT_EQ(s.undo_target(), 2);
  for (int expect : {2, 1, 0}) {
    auto r = s.undo();
    ASSERT_TRUE(r.ok()) << r.status().message();
    EXPECT_EQ(r->load, "motion_" + std::to_string(expect));
    EXPECT_EQ(s.entry(s.motion_count() - 1).loaded_from, expect);
    EXPECT_TRUE(s.entry(s.motion_count() - 1).undo);
    EXPECT_NEAR(wrist_height(s.motion(s.motion_count() - 1), 80, kLeftWrist),
                wrist_height(s.motion(expect), 80, kLeftWrist), 1e-12);
  }
  EXPECT_EQ(s.motion_count(), 7);
  auto none = s.undo();
  ASSERT_FALSE(none.ok());
  EXPECT_NE(none.status().message().find("nothing left to undo"), std::string::npos) << none.status().message();
  EXPECT_EQ(s.motion_count(), 7);
  // An edit after the undos is itself undone back to the motion it loaded.
  ASSERT_TRUE(s.run(program(6, 7, "    do_translate(\"left_hand\", \"up\", at_frame(30))\n")).ok());
  EXPECT_EQ(s.undo_target(), 6);
}

// A stored program written as motion_0 -> motion_1 runs later in the session on the latest motion.
TEST(Session, StaleProgramIsRebasedOntoTheCurrentMotion) {
  Session s = walk_session();
  ASSERT_TRUE(s.run(program(0, 1, "    do_translate(\"left_hand\", \"up\", at_frame(80))\n")).ok());
  ASSERT_TRUE(s.run(program(1, 2, "    do_rotate(\"left_knee\", \"flex\", at_frame(40))\n")).ok());
  auto r = s.run(program(0, 1, "    do_translate(\"right_hand\", \"up\", at_frame(80))\n"));
  ASSERT_TRUE(r.ok()) << r.status().message();
  EXPECT_EQ(s.motion_count(), 4);
  EXPECT_EQ(s.entry(3).loaded_from, 2);
  EXPECT_EQ(r->load, "motion_2");
  EXPECT_EQ(r->save, "motion_3");
  ASSERT_EQ(r->warnings.size(), 1u);
  EXPECT_NE(r->warnings[0].find("stale"), std::string::npos) << r->warnings[0];
  // Both edits are there: the left hand of motion_1 and the right hand of this one.
  EXPECT_GT(wrist_height(s.motion(3), 80, kLeftWrist), wrist_height(s.motion(0), 80, kLeftWrist) + 0.1);
  EXPECT_GT(wrist_height(s.motion(3), 80, kRightWrist), wrist_height(s.motion(0), 80, kRightWrist) + 0.1);
  // A program that loaded an earlier motion on purpose keeps it ("no, the other hand" from the source).
  auto b = s.run(program(0, 2, "    do_translate(\"right_hand\", \"up\", at_frame(80))\n"));
  ASSERT_TRUE(b.ok()) << b.status().message();
  EXPECT_EQ(s.entry(4).loaded_from, 0);
  EXPECT_EQ(b->save, "motion_4");
  // Names that are current carry no warning.
  auto c = s.run(program(4, 5, "    do_rotate(\"left_knee\", \"flex\", at_frame(40))\n"));
  ASSERT_TRUE(c.ok()) << c.status().message();
  EXPECT_TRUE(c->warnings.empty());
}

// A translator that always writes the same program, to check what Session::edit accepts.
class FixedTranslator : public Translator {
 public:
  explicit FixedTranslator(std::string text) : text_(std::move(text)) {}
  const char* name() const override { return "fixed"; }
  Expected<Translation> translate(const TranslationRequest& request) override {
    last_from = request.from;
    auto p = program::parse_program(text_);
    if (!p.ok()) return p.status();
    Translation t;
    t.program = *p;
    return t;
  }
  int last_from = -2;

 private:
  std::string text_;
};

// Edit from motion k by index (a branch): the translator is told k, the result is the next motion,
// a program outside k's history is refused with the session unchanged, and the rule translator reads
// "no, the other hand" and "undo" against the edit that made motion k, not the latest.
TEST(Session, EditFromAnEarlierMotionReadsThatMotionsHistory) {
  Session s = walk_session();
  llm::RuleTranslator rules;
  ASSERT_TRUE(s.edit("raise your right hand", rules).ok());  // motion_1
  ASSERT_TRUE(s.edit("faster", rules).ok());                 // motion_2, from motion_1
  FixedTranslator other(program(2, 3, "    do_translate(\"left_hand\", \"up\", at_frame(80))\n"));
  auto refused = s.edit("raise your left hand", other, "", 1);
  EXPECT_EQ(other.last_from, 1);
  ASSERT_FALSE(refused.ok());
  EXPECT_NE(refused.status().message().find("motion_2"), std::string::npos) << refused.status().message();
  EXPECT_EQ(s.motion_count(), 3);
  EXPECT_FALSE(s.edit("faster", rules, "", 3).ok());  // no motion_3
  EXPECT_EQ(s.motion_count(), 3);

  // "No, the other hand" from motion_1: motion_1's own edit mirrored, from motion_0 (which made it).
  auto swapped = s.edit("no, the other hand", rules, "", 1);
  ASSERT_TRUE(swapped.ok()) << swapped.status().message();
  EXPECT_EQ(s.entry(3).loaded_from, 0);
  ASSERT_TRUE(s.entry(3).ir.has_value());
  ASSERT_FALSE(s.entry(3).ir->ops.empty());
  EXPECT_EQ(s.entry(3).ir->ops[0].joint, "left_hand");
  // The latest motion (motion_3) would undo to motion_0; from motion_2 undo goes to motion_1.
  auto undone = s.edit("undo", rules, "", 2);
  ASSERT_TRUE(undone.ok()) << undone.status().message();
  EXPECT_EQ(s.entry(4).loaded_from, 1);
}

}  // namespace
}  // namespace meo
