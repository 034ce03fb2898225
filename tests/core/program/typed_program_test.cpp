// The typed program form (docs/ARCHITECTURE.md, "Typed programs"): every vocabulary word compiles to
// an enum and back to the same word (one table), joints become the right canonical indices,
// occurrences parse, every program the validator accepts compiles, and a program that skipped the
// validator fails with a message naming the line and the word.
#include "meo/core/program/typed_program.hpp"

#include <gtest/gtest.h>

#include <set>

#include "meo/core/program/parser.hpp"
#include "meo/core/program/validator.hpp"
#include "meo/core/program/vocabulary.hpp"
#include "meo/core/rig/canonical_body.hpp"

namespace meo::program {
namespace {

std::string body(const std::string& lines) {
  return "def edit():\n    load_motion(\"motion_0\")\n" + lines + "    save_motion(\"motion_1\")\n";
}

TEST(TypedProgram, EveryWordRoundTripsThroughItsEnum) {
  std::set<std::string> dirs;
  for (OpKind kind : {OpKind::kRotate, OpKind::kTranslate, OpKind::kRelativeTranslate}) {
    for (const std::string& j : editable_joints(kind)) {
      for (const std::string& d : directions_for(kind, j)) dirs.insert(d);
    }
  }
  EXPECT_EQ(dirs.size(), 18u);
  for (const std::string& d : dirs) {
    auto e = direction_of(d);
    ASSERT_TRUE(e.has_value()) << d;
    EXPECT_NE(*e, Direction::kNone);
    EXPECT_EQ(word(*e), d);
  }
  // The other way: every enum value but kNone is a word the validator lists.
  for (int i = static_cast<int>(Direction::kFlex); i <= static_cast<int>(Direction::kNextTo); ++i) {
    EXPECT_EQ(dirs.count(word(static_cast<Direction>(i))), 1u) << i;
  }
  for (const std::string& a : amounts()) EXPECT_EQ(word(*amount_of(a)), a);
  EXPECT_EQ(amounts().size(), 3u);
  for (const std::string& s : speeds()) EXPECT_EQ(word(*speed_of(s)), s);
  EXPECT_EQ(speeds().size(), 3u);
  for (const std::string& m : global_moments()) {
    auto e = moment_of(m);
    ASSERT_TRUE(e.has_value()) << m;
    EXPECT_EQ(word(*e), m);
  }
  for (const std::string& m : joint_moments()) EXPECT_EQ(word(*moment_of(m)), m);
  EXPECT_EQ(global_moments().size() + joint_moments().size(), 11u);
  EXPECT_EQ(word(*target_kind_of("ground")), std::string("ground"));
  EXPECT_EQ(word(*target_kind_of("in_place")), std::string("in_place"));
  EXPECT_FALSE(direction_of("sideways").has_value());
  EXPECT_FALSE(amount_of("").has_value());
  EXPECT_FALSE(moment_of("noon").has_value());
  EXPECT_FALSE(target_kind_of("left_hand").has_value());
  EXPECT_STREQ(word(Direction::kNone), "");
  EXPECT_STREQ(word(Speed::kNone), "");
}

TEST(TypedProgram, JointsMapToCanonicalIndices) {
  using namespace canonical;
  EXPECT_EQ(canonical_joint("waist"), kPelvis);
  EXPECT_EQ(canonical_joint("chest"), kSpine3);
  EXPECT_EQ(canonical_joint("head"), kHead);
  EXPECT_EQ(canonical_joint("left_hand"), kLeftWrist);
  EXPECT_EQ(canonical_joint("right_foot"), kRightAnkle);
  EXPECT_EQ(canonical_joint("left_shoulder"), kLeftShoulder);
  EXPECT_EQ(canonical_joint("right_knee"), kRightKnee);
  EXPECT_EQ(canonical_joint("ground"), -1);
  EXPECT_EQ(joint_names().size(), 15u);
  std::set<int> seen;
  for (const std::string& j : joint_names()) {
    const int c = canonical_joint(j);
    ASSERT_GE(c, 0) << j;
    EXPECT_TRUE(seen.insert(c).second) << j << " shares a canonical joint";
    EXPECT_EQ(joint_word(c), j);
  }
  EXPECT_STREQ(joint_word(kSpine1), "");
  EXPECT_STREQ(joint_word(-1), "");
}

TEST(TypedProgram, CompilesEachOperator) {
  using namespace canonical;
  auto p = parse_program(
      body("    do_rotate(\"left_hip\", \"abduct\", when_joint(\"right_foot\", \"highest\", occurrence=\"2\"))\n"
           "    do_translate(\"right_hand\", \"outward\", at_frame(12, is_verb=True), amount=\"a_lot\")\n"
           "    do_relative_translate(\"left_foot\", \"ground\", \"contact\", at_frame(1), at_frame(9))\n"
           "    do_relative_translate(\"waist\", \"right_hand\", \"in_front\", at_global_moment(\"entire_motion\"))\n"
           "    do_fix_joint(\"right_foot\", \"in_place\", after_joint(\"left_foot\", \"touches_ground\"), "
           "at_global_moment(\"end_of_motion\"))\n"
           "    do_change_speed(\"pause\", get_current_frame(), amount=\"slightly\")\n"));
  ASSERT_TRUE(p.ok()) << p.status().message();
  auto t = compile_program(*p);
  ASSERT_TRUE(t.ok()) << t.status().message();
  ASSERT_EQ(t->ops.size(), 6u);
  const TypedOp& rot = t->ops[0];
  EXPECT_EQ(rot.joint, kLeftHip);
  EXPECT_EQ(rot.side, Side::kLeft);
  EXPECT_EQ(rot.direction, Direction::kAbduct);
  EXPECT_EQ(rot.amount, Amount::kNormal);
  EXPECT_EQ(rot.time.fn, TimeFn::kWhenJoint);
  EXPECT_EQ(rot.time.joint, kRightAnkle);
  EXPECT_EQ(rot.time.moment, Moment::kHighest);
  EXPECT_EQ(rot.time.occurrence.kind, OccurrenceKind::kNth);
  EXPECT_EQ(rot.time.occurrence.nth, 2);
  EXPECT_EQ(rot.line, 3);
  EXPECT_EQ(rot.source, p->ops[0]);
  const TypedOp& tr = t->ops[1];
  EXPECT_EQ(tr.joint, kRightWrist);
  EXPECT_EQ(tr.side, Side::kRight);
  EXPECT_EQ(tr.direction, Direction::kOutward);
  EXPECT_EQ(tr.amount, Amount::kALot);
  EXPECT_EQ(tr.time.fn, TimeFn::kAtFrame);
  EXPECT_EQ(tr.time.frame, 12);
  EXPECT_TRUE(tr.time.is_verb);
  EXPECT_EQ(tr.target_kind, TargetKind::kNone);
  const TypedOp& ground = t->ops[2];
  EXPECT_EQ(ground.target_kind, TargetKind::kGround);
  EXPECT_EQ(ground.target, -1);
  EXPECT_EQ(ground.direction, Direction::kContact);
  ASSERT_TRUE(ground.end.has_value());
  EXPECT_EQ(ground.end->frame, 9);
  const TypedOp& waist = t->ops[3];
  EXPECT_EQ(waist.joint, kPelvis);
  EXPECT_EQ(waist.side, Side::kNone);
  EXPECT_EQ(waist.target_kind, TargetKind::kJoint);
  EXPECT_EQ(waist.target, kRightWrist);
  EXPECT_EQ(waist.time.moment, Moment::kEntireMotion);
  const TypedOp& fix = t->ops[4];
  EXPECT_EQ(fix.target_kind, TargetKind::kInPlace);
  EXPECT_EQ(fix.direction, Direction::kNone);
  EXPECT_EQ(fix.time.fn, TimeFn::kAfterJoint);
  EXPECT_EQ(fix.time.moment, Moment::kTouchesGround);
  EXPECT_EQ(fix.end->moment, Moment::kEndOfMotion);
  const TypedOp& speed = t->ops[5];
  EXPECT_EQ(speed.speed, Speed::kPause);
  EXPECT_EQ(speed.amount, Amount::kSlightly);
  EXPECT_EQ(speed.joint, -1);
  EXPECT_EQ(speed.time.fn, TimeFn::kCurrentFrame);
  EXPECT_EQ(t->source, *p);
}

TEST(TypedProgram, ParsesOccurrences) {
  EXPECT_EQ(parse_occurrence("")->kind, OccurrenceKind::kMostExtreme);
  EXPECT_EQ(parse_occurrence("all")->kind, OccurrenceKind::kAll);
  EXPECT_EQ(parse_occurrence("playhead")->kind, OccurrenceKind::kPlayhead);
  EXPECT_EQ(parse_occurrence("2")->kind, OccurrenceKind::kNth);
  EXPECT_EQ(parse_occurrence("2")->nth, 2);
  EXPECT_EQ(parse_occurrence("1000")->nth, 1000);
  for (const char* bad : {"0", "1001", "12345", "-1", "x", "first", "2a"}) {
    EXPECT_FALSE(parse_occurrence(bad).has_value()) << bad;
  }
  // The validator's aliases ("every", "second") become the words above before compiling.
  auto p =
      parse_program(body("    do_translate(\"left_foot\", \"up\", when_joint(\"left_foot\", \"highest\", "
                         "occurrence=\"second\"))\n"
                         "    do_translate(\"left_foot\", \"up\", when_joint(\"left_foot\", \"lowest\", "
                         "occurrence=\"every\"))\n"));
  ASSERT_TRUE(p.ok()) << p.status().message();
  auto t = compile_program(*p);
  ASSERT_TRUE(t.ok()) << t.status().message();
  EXPECT_EQ(t->ops[0].time.occurrence, (Occurrence{OccurrenceKind::kNth, 2}));
  EXPECT_EQ(t->ops[1].time.occurrence.kind, OccurrenceKind::kAll);
}

// Every operator, editable joint and direction the validator accepts compiles.
TEST(TypedProgram, EverythingTheValidatorAcceptsCompiles) {
  int checked = 0;
  for (OpKind kind : {OpKind::kRotate, OpKind::kTranslate, OpKind::kRelativeTranslate}) {
    for (const std::string& j : editable_joints(kind)) {
      for (const std::string& d : directions_for(kind, j)) {
        for (const std::string& a : amounts()) {
          Program p;
          p.load = "motion_0";
          p.save = "motion_1";
          Op op;
          op.kind = kind;
          op.joint = j;
          op.direction = d;
          op.amount = a;
          op.target = j == "head" ? "chest" : "head";
          op.time.fn = TimeFn::kWhenJoint;
          op.time.joint = j;
          op.time.moment = "highest";
          p.ops.push_back(op);
          if (!validate_program(p).ok()) continue;
          auto t = compile_program(p);
          ASSERT_TRUE(t.ok()) << t.status().message();
          EXPECT_STREQ(word(t->ops[0].direction), d.c_str());
          EXPECT_EQ(t->ops[0].joint, canonical_joint(j));
          ++checked;
        }
      }
    }
  }
  EXPECT_GT(checked, 200);
}

TEST(TypedProgram, AnUnvalidatedProgramNamesTheLineAndTheWord) {
  auto p =
      parse_program(body("    do_rotate(\"left_knee\", \"flex\", at_frame(3))\n"
                         "    do_translate(\"left_hand\", \"up\", at_frame(4))\n"));
  ASSERT_TRUE(p.ok()) << p.status().message();
  auto expect_error = [](Program q, const std::string& line, const std::string& w) {
    auto t = compile_program(q);
    ASSERT_FALSE(t.ok()) << w;
    EXPECT_EQ(t.status().code(), StatusCode::kInvalidArgument);
    EXPECT_NE(t.status().message().find(line), std::string::npos) << t.status().message();
    EXPECT_NE(t.status().message().find("\"" + w + "\""), std::string::npos) << t.status().message();
    EXPECT_NE(t.status().message().find("validate_program"), std::string::npos) << t.status().message();
  };
  Program q = *p;
  q.ops[1].direction = "sideways";
  expect_error(q, "line 4: do_translate()", "sideways");
  q = *p;
  q.ops[0].amount = "tons";
  expect_error(q, "line 3:", "tons");
  q = *p;
  q.ops[0].joint = "tail";
  expect_error(q, "line 3:", "tail");
  q = *p;
  q.ops[1].time.fn = TimeFn::kWhenJoint;
  q.ops[1].time.joint = "left_hand";
  q.ops[1].time.moment = "noon";
  expect_error(q, "line 4: when_joint()", "noon");
  q.ops[1].time.moment = "start_of_motion";  // a global moment is no joint moment
  expect_error(q, "line 4:", "start_of_motion");
  q.ops[1].time.moment = "highest";
  q.ops[1].time.occurrence = "zeroth";
  expect_error(q, "line 4:", "zeroth");
  q = *p;
  q.ops[1].kind = OpKind::kRelativeTranslate;
  q.ops[1].direction = "above";
  q.ops[1].target = "moon";
  expect_error(q, "line 4:", "moon");
  q = *p;
  q.ops[0].kind = OpKind::kChangeSpeed;
  q.ops[0].speed = "warp";
  expect_error(q, "line 3: do_change_speed()", "warp");
}

}  // namespace
}  // namespace meo::program
