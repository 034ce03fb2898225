// The program language: the parser accepts what (docs/MEO_LANGUAGE.md, "What a program may contain") allows (and what
// LLMs write around it), rejects everything else with a message naming the line and the problem, and the
// printer and the JSON form round-trip.
#include <gtest/gtest.h>

#include "meo/core/program/parser.hpp"
#include "meo/core/program/printer.hpp"
#include "meo/core/program/program_json.hpp"

namespace meo::program {
namespace {

std::string body(const std::string& lines) {
  return "def edit():\n    load_motion(\"motion_0\")\n" + lines + "    save_motion(\"motion_1\")\n";
}

TEST(Parser, PaperStyleProgram) {
  auto p = parse_program(
      "def knee_to_chest():\n"
      "    # lift the right knee to the chest at the top of the jump\n"
      "    load_motion(\"motion_0\")\n"
      "    do_rotate(\"right_hip\", \"flex\", when_joint(\"waist\", \"highest\"))  # the hip carries the knee\n"
      "    do_rotate(\"right_knee\", \"flex\", time=when_joint(\"waist\", \"highest\"), amount=\"a_lot\")\n"
      "    save_motion(\"motion_1\")\n");
  ASSERT_TRUE(p.ok()) << p.status().message();
  EXPECT_EQ(p->function_name, "knee_to_chest");
  EXPECT_EQ(p->load, "motion_0");
  EXPECT_EQ(p->save, "motion_1");
  ASSERT_EQ(p->ops.size(), 2u);
  EXPECT_EQ(p->ops[0].kind, OpKind::kRotate);
  EXPECT_EQ(p->ops[0].joint, "right_hip");
  EXPECT_EQ(p->ops[0].time.fn, TimeFn::kWhenJoint);
  EXPECT_EQ(p->ops[0].time.joint, "waist");
  EXPECT_EQ(p->ops[0].line, 4);
  EXPECT_EQ(p->ops[1].amount, "a_lot");
}

TEST(Parser, EveryCallAndTimeFunction) {
  auto p = parse_program(
      body("    do_translate(\"left_hand\", \"up\", at_frame(3, is_verb=True))\n"
           "    do_relative_translate(\"right_hand\", \"head\", \"above\", at_global_moment(\"start_of_motion\"), "
           "at_global_moment(\"end_of_motion\"))\n"
           "    do_fix_joint(\"left_foot\", \"ground\", as_joint(\"right_foot\", \"leaves_ground\"), "
           "after_joint(\"right_foot\", "
           "\"touches_ground\"))\n"
           "    do_change_speed(\"pause\", before_joint(\"right_hand\", \"furthest_from_body\"))\n"
           "    do_rotate(\"waist\", \"flex\", get_current_frame())\n"
           "    do_change_speed(\"fast\", at_global_moment(\"entire_motion\"), amount=\"slightly\")\n"));
  ASSERT_TRUE(p.ok()) << p.status().message();
  ASSERT_EQ(p->ops.size(), 6u);
  EXPECT_TRUE(p->ops[0].time.is_verb);
  EXPECT_EQ(p->ops[0].time.frame, 3);
  EXPECT_EQ(p->ops[1].target, "head");
  ASSERT_TRUE(p->ops[2].end.has_value());
  EXPECT_EQ(p->ops[2].end->fn, TimeFn::kAfterJoint);
  EXPECT_FALSE(p->ops[3].end.has_value());
  EXPECT_EQ(p->ops[4].time.fn, TimeFn::kCurrentFrame);
  EXPECT_EQ(p->ops[5].amount, "slightly");
}

TEST(Parser, ToleratesFencesProseVariablesAndAliases) {
  const std::string reply =
      "Sure! The kick is done with the right leg, so I raise the right foot.\n\n"
      "```python\n"
      "def edit():\n"
      "    \"\"\"Kick higher.\"\"\"\n"
      "    motion = load_motion(\"motion_0\")\n"
      "    peak = when_joint(\"right_ankle\", \"highest\")  # ankle is an alias of foot\n"
      "    do_translate(joint=\"right_foot\", direction=\"up\", time=peak)\n"
      "    save_motion(\"motion_1\")\n"
      "    return\n"
      "```\n"
      "This moves the foot up at the top of the kick.\n";
  auto p = parse_program(reply);
  ASSERT_TRUE(p.ok()) << p.status().message();
  ASSERT_EQ(p->ops.size(), 1u);
  EXPECT_EQ(p->ops[0].time.joint, "right_foot");
  EXPECT_EQ(p->ops[0].time.moment, "highest");
  EXPECT_EQ(p->ops[0].line, 5);  // lines count inside the code block
}

TEST(Parser, DirectionFirstAsInThePaperFigures) {
  auto p = parse_program(body("    do_rotate(\"abduct\", \"right_shoulder\", at_frame(0))\n"));
  ASSERT_TRUE(p.ok()) << p.status().message();
  EXPECT_EQ(p->ops[0].joint, "right_shoulder");
  EXPECT_EQ(p->ops[0].direction, "abduct");
}

TEST(Printer, RoundTripsThroughPythonAndJson) {
  auto p = parse_program(
      body("    do_rotate(\"left_knee\", \"extend\", when_joint(\"left_foot\", \"lowest\", is_verb=True), "
           "amount=\"a_lot\")\n"
           "    do_relative_translate(\"left_hand\", \"right_hand\", \"contact\", at_frame(10), at_frame(20))\n"
           "    do_fix_joint(\"waist\", \"in_place\", at_global_moment(\"entire_motion\"))\n"
           "    do_change_speed(\"slow\", at_frame(5), at_frame(9))\n"));
  ASSERT_TRUE(p.ok()) << p.status().message();
  const std::string text = print_program(*p);
  auto again = parse_program(text);
  ASSERT_TRUE(again.ok()) << again.status().message() << "\n" << text;
  EXPECT_TRUE(*again == *p) << text;
  EXPECT_EQ(print_program(*again), text);
  const std::string json = program_to_json(*p);
  auto from_json = program_from_json(json);
  ASSERT_TRUE(from_json.ok()) << from_json.status().message() << "\n" << json;
  EXPECT_TRUE(*from_json == *p) << json;
  auto any = parse_any(json);
  ASSERT_TRUE(any.ok());
  EXPECT_TRUE(*any == *p);
}

struct Bad {
  const char* what;
  std::string text;
  const char* expect;  // substring of the message
};

std::vector<Bad> malformed() {
  return {
      {"empty", "", "no 'def'"},
      {"prose only", "I think the kick should be higher.", "no 'def'"},
      {"missing load",
       "def edit():\n    do_rotate(\"right_knee\", \"flex\", at_frame(0))\n    save_motion(\"motion_1\")\n",
       "before load_motion"},
      {"missing save",
       "def edit():\n    load_motion(\"motion_0\")\n    do_rotate(\"right_knee\", \"flex\", at_frame(0))\n",
       "never calls save_motion"},
      {"no edits", "def edit():\n    load_motion(\"motion_0\")\n    save_motion(\"motion_1\")\n", "makes no edit"},
      {"two loads", body("    load_motion(\"motion_0\")\n"), "only once"},
      {"edit after save",
       "def edit():\n    load_motion(\"motion_0\")\n    save_motion(\"motion_1\")\n    do_rotate(\"right_knee\", "
       "\"flex\", "
       "at_frame(0))\n",
       "after save_motion"},
      {"bad motion name",
       "def edit():\n    load_motion(\"walk\")\n    do_rotate(\"right_knee\", \"flex\", at_frame(0))\n    "
       "save_motion(\"motion_1\")\n",
       "motion_N"},
      {"unknown joint", body("    do_rotate(\"right_pinky\", \"flex\", at_frame(0))\n"),
       "\"right_pinky\" is not a joint"},
      {"joint cannot rotate", body("    do_rotate(\"right_hand\", \"flex\", at_frame(0))\n"),
       "right_hand cannot be rotated"},
      {"joint cannot translate", body("    do_translate(\"right_elbow\", \"up\", at_frame(0))\n"),
       "right_elbow cannot be translated; joints that translate are: left_hand"},
      {"wrong direction rotate", body("    do_rotate(\"right_knee\", \"abduct\", at_frame(0))\n"),
       "\"abduct\" is not a direction for right_knee"},
      {"wrong direction translate", body("    do_translate(\"left_hand\", \"flex\", at_frame(0))\n"), "use up, down"},
      {"waist outward", body("    do_translate(\"waist\", \"outward\", at_frame(0))\n"), "not a direction for waist"},
      {"bad relative direction", body("    do_relative_translate(\"left_hand\", \"head\", \"inside\", at_frame(0))\n"),
       "\"inside\" is not a direction"},
      {"bad target", body("    do_relative_translate(\"left_hand\", \"moon\", \"above\", at_frame(0))\n"),
       "\"moon\" is not a target"},
      {"relative to itself", body("    do_relative_translate(\"left_hand\", \"left_hand\", \"above\", at_frame(0))\n"),
       "relative to itself"},
      {"below the ground", body("    do_relative_translate(\"left_foot\", \"ground\", \"below\", at_frame(0))\n"),
       "the ground is not defined"},
      {"bad location", body("    do_fix_joint(\"left_foot\", \"table\", at_frame(0))\n"),
       "\"table\" is not a location"},
      {"waist to ground", body("    do_fix_joint(\"waist\", \"ground\", at_frame(0))\n"), "waist cannot be fixed"},
      {"bad speed", body("    do_change_speed(\"warp\", at_frame(0))\n"), "\"warp\" is not a speed"},
      {"bad amount", body("    do_rotate(\"right_knee\", \"flex\", at_frame(0), amount=\"huge\")\n"),
       "amount \"huge\""},
      {"bad moment", body("    do_rotate(\"right_knee\", \"flex\", when_joint(\"right_foot\", \"fastest\"))\n"),
       "\"fastest\" is not a moment"},
      {"bad global moment", body("    do_rotate(\"right_knee\", \"flex\", at_global_moment(\"noon\"))\n"),
       "\"noon\" is not a moment"},
      {"ground event on a hand",
       body("    do_rotate(\"right_knee\", \"flex\", when_joint(\"right_hand\", \"touches_ground\"))\n"),
       "needs a foot"},
      {"negative frame", body("    do_rotate(\"right_knee\", \"flex\", at_frame(-3))\n"), "between 0 and"},
      {"fractional frame", body("    do_rotate(\"right_knee\", \"flex\", at_frame(2.5))\n"), "whole number"},
      {"huge frame", body("    do_rotate(\"right_knee\", \"flex\", at_frame(100000000000))\n"), "out of range"},
      {"huge exponent", body("    do_rotate(\"right_knee\", \"flex\", at_frame(1e400))\n"), "out of range"},
      {"hex number", body("    do_rotate(\"right_knee\", \"flex\", at_frame(0x10))\n"), "not a decimal number"},
      {"bare number time", body("    do_rotate(\"right_knee\", \"flex\", 12)\n"), "not a bare number"},
      {"missing time", body("    do_rotate(\"right_knee\", \"flex\")\n"), "missing its argument 'time'"},
      {"too many arguments", body("    do_rotate(\"right_knee\", \"flex\", at_frame(0), \"a_lot\", 5)\n"), "at most 4"},
      {"unknown keyword", body("    do_rotate(\"right_knee\", \"flex\", at_frame(0), speed=\"fast\")\n"),
       "has no argument 'speed'"},
      {"duplicate keyword",
       body("    do_rotate(joint=\"right_knee\", joint=\"left_knee\", direction=\"flex\", time=at_frame(0))\n"),
       "given twice"},
      {"positional after keyword", body("    do_rotate(joint=\"right_knee\", \"flex\", at_frame(0))\n"),
       "positional argument follows"},
      {"unknown function", body("    do_explode(\"right_knee\")\n"), "'do_explode' is not an MEO function"},
      {"time function alone", body("    when_joint(\"waist\", \"highest\")\n"), "on its own does nothing"},
      {"import", "import os\ndef edit():\n    import os\n    load_motion(\"motion_0\")\n", "imports are not allowed"},
      {"from import", body("    from os import system\n"), "imports are not allowed"},
      {"attribute access", body("    os.system(\"rm -rf /\")\n"), "attribute access"},
      {"method on result", body("    load_motion(\"motion_0\").delete()\n"), "attribute access"},
      {"dunder call", body("    __import__(\"os\")\n"), "not an MEO function"},
      {"eval", body("    eval(\"1+1\")\n"), "not an MEO function"},
      {"open file", body("    open(\"/etc/passwd\")\n"), "not an MEO function"},
      {"for loop", body("    for i in [1, 2]:\n        do_rotate(\"right_knee\", \"flex\", at_frame(i))\n"),
       "loops are not allowed"},
      {"while loop", body("    while True:\n        pass\n"), "loops are not allowed"},
      {"if", body("    if True:\n        pass\n"), "conditionals are not allowed"},
      {"lambda", body("    f = lambda: 0\n"), "'lambda' is not allowed"},
      {"operator", body("    do_rotate(\"right_knee\", \"flex\", at_frame(1 + 2))\n"), "operators"},
      {"string concatenation", body("    do_rotate(\"right_\" + \"knee\", \"flex\", at_frame(0))\n"), "operators"},
      {"subscript", body("    x = [1, 2]\n    do_rotate(\"right_knee\", \"flex\", at_frame(x[0]))\n"), "indexing"},
      {"undefined name", body("    do_rotate(right_knee, \"flex\", at_frame(0))\n"),
       "name 'right_knee' is not defined"},
      {"dictionary", body("    x = {\"a\": 1}\n"), "dictionaries are not allowed"},
      {"tuple", body("    x = (1, 2)\n"), "tuples are not allowed"},
      {"nested def", body("    def inner():\n        pass\n"), "nested 'def'"},
      {"deep nesting", body("    x = [[[[[[[[[[[[1]]]]]]]]]]]]\n"), "nesting is too deep"},
      {"unterminated string", body("    do_rotate(\"right_knee, \"flex\", at_frame(0))\n"), ""},
      {"unclosed call", "def edit():\n    load_motion(\"motion_0\"\n", ""},
      {"non-ascii outside string", body("    do_rotate(\"right_knee\", \"flex\", at_frame(0)) \xc2\xa7\n"),
       "unexpected character"},
      {"NUL byte", body(std::string("    do_rotate(\"right_knee\"\0, \"flex\", at_frame(0))\n", 48)), "NUL"},
      {"very long string", body("    do_rotate(\"" + std::string(300, 'a') + "\", \"flex\", at_frame(0))\n"),
       "too long"},
      {"end on single-time op", body("    do_rotate(\"right_knee\", \"flex\", at_frame(0), at_frame(3))\n"), "amount"},
      {"entire motion as end",
       body("    do_fix_joint(\"left_foot\", \"ground\", at_frame(0), at_global_moment(\"entire_motion\"))\n"),
       "can only be the start"},
      {"is_verb not bool", body("    do_rotate(\"right_knee\", \"flex\", at_frame(0, is_verb=\"yes\"))\n"),
       "True or False"},
      {"joint as number", body("    do_rotate(3, \"flex\", at_frame(0))\n"), "must be a string"},
  };
}

TEST(Parser, MalformedProgramsGiveClearErrors) {
  const auto cases = malformed();
  EXPECT_GE(cases.size(), 40u);
  for (const Bad& b : cases) {
    auto p = parse_program(b.text);
    ASSERT_FALSE(p.ok()) << b.what << " was accepted";
    const std::string& m = p.status().message();
    EXPECT_FALSE(m.empty()) << b.what;
    EXPECT_LT(m.size(), 400u) << b.what << ": message too long: " << m;
    EXPECT_NE(m.find(b.expect), std::string::npos) << b.what << ": message was: " << m;
  }
}

TEST(Parser, ErrorsNameTheLine) {
  auto p = parse_program(body(
      "    do_rotate(\"right_knee\", \"flex\", at_frame(0))\n    do_translate(\"left_elbow\", \"up\", at_frame(0))\n"));
  ASSERT_FALSE(p.ok());
  EXPECT_EQ(p.status().message().rfind("line 4: ", 0), 0u) << p.status().message();
}

TEST(ProgramJson, RejectsBadDocuments) {
  const char* bad[] = {
      "{", "[]", "{\"format\":\"other\",\"version\":1}",
      "{\"format\":\"meo-program\",\"version\":2,\"load\":\"motion_0\",\"save\":\"motion_1\",\"ops\":[]}",
      "{\"format\":\"meo-program\",\"version\":1,\"load\":\"motion_0\",\"save\":\"motion_1\",\"ops\":{}}",
      "{\"format\":\"meo-program\",\"version\":1,\"load\":\"motion_0\",\"save\":\"motion_1\",\"ops\":[{\"op\":\"fly\"}]"
      "}",
      "{\"format\":\"meo-program\",\"version\":1,\"load\":\"motion_0\",\"save\":\"motion_1\",\"ops\":[{\"op\":"
      "\"rotate\","
      "\"joint\":\"right_knee\",\"direction\":\"flex\",\"time\":{\"fn\":\"at_frame\",\"frame\":-1}}]}",
      "{\"format\":\"meo-program\",\"version\":1,\"load\":\"motion_0\",\"save\":\"motion_1\",\"ops\":[{\"op\":"
      "\"rotate\","
      "\"joint\":\"right_hand\",\"direction\":\"flex\",\"time\":{\"fn\":\"at_frame\",\"frame\":1}}]}",
      // Found by the fuzzer: an out-of-range number used to escape as an exception.
      "9999e999", "{\"format\":\"meo-program\",\"version\":1e999}"};
  for (const char* text : bad) {
    auto p = program_from_json(text);
    EXPECT_FALSE(p.ok()) << text;
    EXPECT_FALSE(p.status().message().empty());
  }
}

TEST(ProgramJson, MessagesSayWhatWasGiven) {
  const std::string head =
      "{\"format\":\"meo-program\",\"version\":1,\"load\":\"motion_0\",\"save\":\"motion_1\",\"ops\":[{\"op\":"
      "\"rotate\",\"direction\":\"flex\",";
  // 2^64-1 is an unsigned number to the JSON reader; it once read as "frame -1".
  auto p =
      program_from_json(head + "\"joint\":\"head\",\"time\":{\"fn\":\"at_frame\",\"frame\":18446744073709551615}}]}");
  ASSERT_FALSE(p.ok());
  EXPECT_EQ(p.status().code(), StatusCode::kOutOfRange);
  EXPECT_NE(p.status().message().find("frame 18446744073709551615 is out of range"), std::string::npos)
      << p.status().message();
  p = program_from_json(head + "\"joint\":\"head\",\"time\":{\"fn\":\"at_frame\",\"frame\":-5}}]}");
  ASSERT_FALSE(p.ok());
  EXPECT_NE(p.status().message().find("frame -5 is out of range"), std::string::npos) << p.status().message();
  // A \u0000 in a string is refused and shown escaped, so the message is whole.
  p = program_from_json(head + "\"joint\":\"he\\u0000ad\",\"time\":{\"fn\":\"at_frame\",\"frame\":3}}]}");
  ASSERT_FALSE(p.ok());
  const std::string m = p.status().message();
  EXPECT_EQ(m.find('\0'), std::string::npos);
  EXPECT_NE(m.find("\"joint\" contains a control character: \"he\\u0000ad\""), std::string::npos) << m;
}

}  // namespace
}  // namespace meo::program

namespace meo::program {
namespace {

// The paper's interpreter reads at_frame("50") as int("50"): a whole number in a string is
// accepted with a warning; any other string is still refused.
TEST(Parser, NumericFrameStringIsAcceptedWithAWarning) {
  auto p = parse_program(
      "def edit():\n    load_motion(\"motion_0\")\n"
      "    do_rotate(\"left_knee\", \"flex\", at_frame(\"50\"))\n    save_motion(\"motion_1\")\n");
  ASSERT_TRUE(p.ok()) << p.status().message();
  EXPECT_EQ(p->ops[0].time.frame, 50);
  ASSERT_EQ(p->warnings.size(), 1u);
  EXPECT_NE(p->warnings[0].find("line 3"), std::string::npos) << p->warnings[0];
  EXPECT_NE(p->warnings[0].find("at_frame(\"50\")"), std::string::npos) << p->warnings[0];
  for (const char* bad : {"5a", "1.5", "-3", "", "fifty"}) {
    auto q =
        parse_program(std::string("def edit():\n    load_motion(\"motion_0\")\n    do_rotate(\"left_knee\", \"flex\", "
                                  "at_frame(\"") +
                      bad + "\"))\n    save_motion(\"motion_1\")\n");
    ASSERT_FALSE(q.ok()) << bad;
    EXPECT_NE(q.status().message().find("whole number"), std::string::npos) << q.status().message();
  }
  auto huge = parse_program(
      "def edit():\n    load_motion(\"motion_0\")\n"
      "    do_rotate(\"left_knee\", \"flex\", at_frame(\"99999999999\"))\n    save_motion(\"motion_1\")\n");
  ASSERT_FALSE(huge.ok());
  EXPECT_NE(huge.status().message().find("between 0 and 10000000"), std::string::npos) << huge.status().message();
}

}  // namespace
}  // namespace meo::program
