// The RuleTranslator on a table of instructions with context strings: each must map to the expected
// program (the MEO calls, in order), or be refused with a message naming what was not understood.
// Then, end to end on real clips, the translated edits must pass Fidelity-Auto. Coverage and
// accuracy are printed (docs/BENCHMARKS.md records them).
#include "meo/llm/rule_translator.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <map>

#include "clips.hpp"
#include "manifest.hpp"
#include "meo/core/bvh/bvh_reader.hpp"
#include "meo/core/program/printer.hpp"
#include "meo/core/query/motion_query.hpp"
#include "meo/core/rig/canonical_body.hpp"
#include "meo/core/session/session.hpp"

namespace meo {
namespace {

struct Row {
  std::string instruction;
  std::string context;
  std::string expected;  // op calls joined by "; ", or "?" + words the refusal must contain
};

const char* kRightKick = "a person kicks with the right leg";
const char* kLeftKick = "a person does a front kick with the left leg";
const char* kPunch = "a boxer throws a punch with the right hand";
const char* kWalk = "a person walks forward";

std::string at(const std::string& j, const std::string& m, const char* fn = "when_joint") {
  return std::string(fn) + "(\"" + j + "\", \"" + m + "\")";
}
const std::string kEntire = "at_global_moment(\"entire_motion\")";
const std::string kStart = "at_global_moment(\"start_of_motion\")";
const std::string kMiddle = "at_global_moment(\"middle_of_motion\")";
const std::string kEnd = "at_global_moment(\"end_of_motion\")";

std::string tr(const std::string& j, const std::string& d, const std::string& t, const std::string& amount = "") {
  return "do_translate(\"" + j + "\", \"" + d + "\", " + t + (amount.empty() ? "" : ", amount=\"" + amount + "\"") +
         ")";
}
std::string rot(const std::string& j, const std::string& d, const std::string& t, const std::string& amount = "") {
  return "do_rotate(\"" + j + "\", \"" + d + "\", " + t + (amount.empty() ? "" : ", amount=\"" + amount + "\"") + ")";
}
std::string rel(const std::string& j, const std::string& target, const std::string& d, const std::string& times) {
  return "do_relative_translate(\"" + j + "\", \"" + target + "\", \"" + d + "\", " + times + ")";
}
std::string fix(const std::string& j, const std::string& loc, const std::string& times) {
  return "do_fix_joint(\"" + j + "\", \"" + loc + "\", " + times + ")";
}
std::string speed(const std::string& s, const std::string& times, const std::string& amount = "") {
  return "do_change_speed(\"" + s + "\", " + times + (amount.empty() ? "" : ", amount=\"" + amount + "\"") + ")";
}

std::vector<Row> table() {
  std::vector<Row> rows = {
      // Kicks: the leg from the context.
      {"kick higher", kRightKick, tr("right_foot", "up", at("right_foot", "highest"))},
      {"kick higher", kLeftKick, tr("left_foot", "up", at("left_foot", "highest"))},
      {"Can you get that kick higher?", kRightKick, tr("right_foot", "up", at("right_foot", "highest"))},
      {"kick a lot higher", kRightKick, tr("right_foot", "up", at("right_foot", "highest"), "a_lot")},
      {"kick slightly higher", kRightKick, tr("right_foot", "up", at("right_foot", "highest"), "slightly")},
      {"kick way higher", kLeftKick, tr("left_foot", "up", at("left_foot", "highest"), "a_lot")},
      {"kick lower", kRightKick, tr("right_foot", "down", at("right_foot", "highest"))},
      {"kick further forward", kRightKick, tr("right_foot", "forward", at("right_foot", "highest"))},
      {"kick out to the side", kLeftKick, tr("left_foot", "outward", at("left_foot", "highest"))},
      {"kick wider", kRightKick, tr("right_foot", "outward", at("right_foot", "highest"))},
      {"kick faster", kRightKick,
       speed("fast", at("right_foot", "highest", "before_joint") + ", " + at("right_foot", "highest", "after_joint"))},
      {"kick slower", kLeftKick,
       speed("slow", at("left_foot", "highest", "before_joint") + ", " + at("left_foot", "highest", "after_joint"))},
      {"kick a bit faster", kRightKick,
       speed("fast", at("right_foot", "highest", "before_joint") + ", " + at("right_foot", "highest", "after_joint"),
             "slightly")},
      {"pause at the top of the kick", kRightKick, speed("pause", at("right_foot", "highest"))},
      {"after you kick, guard your face with your hands", kRightKick,
       rel("left_hand", "head", "in_front", at("right_foot", "highest", "after_joint") + ", " + kEnd) + "; " +
           rel("right_hand", "head", "in_front", at("right_foot", "highest", "after_joint") + ", " + kEnd)},
      {"before you kick, cover your face with your left hand", kLeftKick,
       rel("left_hand", "head", "in_front",
           at("left_foot", "highest", "before_joint") + ", " + at("left_foot", "highest"))},
      {"guard your face the whole time", kRightKick,
       rel("left_hand", "head", "in_front", kEntire) + "; " + rel("right_hand", "head", "in_front", kEntire)},
      {"when you kick, lean back", kRightKick, rot("waist", "extend", at("right_foot", "highest"))},
      {"as you kick, throw your arms out to the side", kRightKick,
       rot("left_shoulder", "abduct", at("right_foot", "highest", "as_joint")) + "; " +
           rot("right_shoulder", "abduct", at("right_foot", "highest", "as_joint"))},
      {"bend your knee more when you kick", kRightKick,
       rot("right_knee", "flex", at("right_foot", "highest"), "a_lot")},
      {"lift your knee higher when you kick", kLeftKick, rot("left_hip", "flex", at("left_foot", "highest"))},
      // Punches.
      {"punch higher", kPunch, tr("right_hand", "up", at("right_hand", "furthest_from_body"))},
      {"punch further", kPunch, tr("right_hand", "forward", at("right_hand", "furthest_from_body"))},
      {"punch harder", kPunch, tr("right_hand", "forward", at("right_hand", "furthest_from_body"), "a_lot")},
      {"punch lower", kPunch, tr("right_hand", "down", at("right_hand", "furthest_from_body"))},
      {"punch faster", kPunch,
       speed("fast", at("right_hand", "furthest_from_body", "before_joint") + ", " +
                         at("right_hand", "furthest_from_body", "after_joint"))},
      {"before you punch, block your face with your left hand", kPunch,
       rel("left_hand", "head", "in_front",
           at("right_hand", "furthest_from_body", "before_joint") + ", " + at("right_hand", "furthest_from_body"))},
      {"after the punch, bring your hands up to your face", kPunch,
       rel("left_hand", "head", "contact", at("right_hand", "furthest_from_body", "after_joint") + ", " + kEnd) + "; " +
           rel("right_hand", "head", "contact", at("right_hand", "furthest_from_body", "after_joint") + ", " + kEnd)},
      // Jumps.
      {"jump higher", "a person jumps", tr("waist", "up", at("waist", "highest"))},
      {"jump a lot higher", "", tr("waist", "up", at("waist", "highest"), "a_lot")},
      {"at the top of the jump, bring your right knee to your chest", "",
       rot("right_hip", "flex", at("waist", "highest")) + "; " + rot("right_knee", "flex", at("waist", "highest"))},
      {"as you jump, spread your arms", "",
       rot("left_shoulder", "abduct", at("waist", "highest", "as_joint")) + "; " +
           rot("right_shoulder", "abduct", at("waist", "highest", "as_joint"))},
      {"when you jump, raise your arms", "",
       rot("left_shoulder", "flex", at("waist", "highest")) + "; " +
           rot("right_shoulder", "flex", at("waist", "highest"))},
      {"pause at the top of the jump", "", speed("pause", at("waist", "highest"))},
      {"after you land, squat", "a person jumps and lands on the left foot",
       tr("waist", "down", at("left_foot", "touches_ground", "after_joint"))},
      // Posture over the whole motion.
      {"squat the whole time", kWalk, tr("waist", "down", kEntire)},
      {"stay low throughout", kWalk, tr("waist", "down", kEntire)},
      {"crouch a little", kWalk, tr("waist", "down", kEntire, "slightly")},
      {"get lower", kWalk, tr("waist", "down", kEntire)},
      {"stand taller", kWalk, tr("waist", "up", kEntire)},
      {"lean forward", kWalk, rot("waist", "flex", kEntire)},
      {"lean forward a lot", kWalk, rot("waist", "flex", kEntire, "a_lot")},
      {"lean back at the end", kWalk, rot("waist", "extend", kEnd)},
      {"bend over at the start", kWalk, rot("waist", "flex", kStart)},
      {"look down", kWalk, rot("head", "flex", kEntire)},
      {"look up at the end", kWalk, rot("head", "extend", kEnd)},
      {"nod in the middle", kWalk, rot("head", "flex", kMiddle)},
      {"bend your knees", kWalk, rot("left_knee", "flex", kEntire) + "; " + rot("right_knee", "flex", kEntire)},
      {"bend your left knee at frame 40", kWalk, rot("left_knee", "flex", "at_frame(40)")},
      {"straighten your legs", kWalk,
       rot("left_knee", "extend", kEntire) + "; " + rot("right_knee", "extend", kEntire)},
      {"bend your elbows", kWalk, rot("left_elbow", "flex", kEntire) + "; " + rot("right_elbow", "flex", kEntire)},
      {"straighten your right arm", kWalk, rot("right_elbow", "extend", kEntire)},
      {"arms out to the sides", kWalk,
       rot("left_shoulder", "abduct", kEntire) + "; " + rot("right_shoulder", "abduct", kEntire)},
      {"hold your arms out wide the whole time", kWalk,
       rot("left_shoulder", "abduct", kEntire) + "; " + rot("right_shoulder", "abduct", kEntire)},
      {"raise your arms at the start", kWalk,
       rot("left_shoulder", "flex", kStart) + "; " + rot("right_shoulder", "flex", kStart)},
      {"put your arms down", kWalk,
       rot("left_shoulder", "adduct", kEntire) + "; " + rot("right_shoulder", "adduct", kEntire)},
      {"swing your arms back", kWalk,
       rot("left_shoulder", "extend", kEntire) + "; " + rot("right_shoulder", "extend", kEntire)},
      {"lift your left knee at frame 60", kWalk, rot("left_hip", "flex", "at_frame(60)")},
      // Hands and feet.
      {"raise your left hand", kWalk, tr("left_hand", "up", kEntire)},
      {"raise your right hand in the middle", kWalk, tr("right_hand", "up", kMiddle)},
      {"lift your left foot at the start", kWalk, tr("left_foot", "up", kStart)},
      {"lower your right hand", kWalk, tr("right_hand", "down", kEntire)},
      {"move your left hand forward at frame 50", kWalk, tr("left_hand", "forward", "at_frame(50)")},
      {"move your right foot back at the end", kWalk, tr("right_foot", "backward", kEnd)},
      {"hands higher", kWalk, tr("left_hand", "up", kEntire) + "; " + tr("right_hand", "up", kEntire)},
      {"feet apart", kWalk, tr("left_foot", "outward", kEntire) + "; " + tr("right_foot", "outward", kEntire)},
      {"bring your hands in", kWalk, tr("left_hand", "inward", kEntire) + "; " + tr("right_hand", "inward", kEntire)},
      {"left hand up right here", kWalk, tr("left_hand", "up", "get_current_frame()")},
      {"raise your left hand now", kWalk, tr("left_hand", "up", "get_current_frame()")},
      {"move your hips forward", kWalk, tr("waist", "forward", kEntire)},
      {"hips down at the end", kWalk, tr("waist", "down", kEnd)},
      // Relations.
      {"put your right hand above your head", kWalk, rel("right_hand", "head", "above", kEntire)},
      {"hold your left hand over your head at the end", kWalk,
       rel("left_hand", "head", "above", kMiddle + ", " + kEnd)},
      {"left hand on your hip the whole time", kWalk, fix("left_hand", "left_hip", kEntire)},
      {"keep your hands on your hips", kWalk,
       fix("left_hand", "left_hip", kEntire) + "; " + fix("right_hand", "right_hip", kEntire)},
      {"touch your left knee with your left hand at frame 30", kWalk,
       rel("left_hand", "left_knee", "contact", "at_frame(30)")},
      {"right hand in front of your chest", kWalk, rel("right_hand", "chest", "in_front", kEntire)},
      {"left hand behind your head", kWalk, rel("left_hand", "head", "behind", kEntire)},
      {"put your right foot next to your left foot at the end", kWalk,
       rel("right_foot", "left_foot", "next_to", kMiddle + ", " + kEnd)},
      {"move your left hand towards your head", kWalk, rel("left_hand", "head", "towards", kEntire)},
      {"right hand away from your head", kWalk, rel("right_hand", "head", "away", kEntire)},
      {"clap your hands at frame 45", kWalk, rel("left_hand", "right_hand", "contact", "at_frame(45)")},
      {"hands together at the end", kWalk, rel("left_hand", "right_hand", "contact", kMiddle + ", " + kEnd)},
      {"keep your left foot planted", kWalk, fix("left_foot", "ground", kEntire)},
      {"keep your right foot on the ground at the start", kWalk, fix("right_foot", "ground", kStart + ", " + kMiddle)},
      {"keep your left hand still", kWalk, fix("left_hand", "in_place", kEntire)},
      {"stay in place", kWalk, fix("waist", "in_place", kEntire)},
      {"put your left hand on the ground at the end", kWalk,
       rel("left_hand", "ground", "contact", kMiddle + ", " + kEnd)},
      // Speed.
      {"faster", kWalk, speed("fast", kEntire)},
      {"go slower", kWalk, speed("slow", kEntire)},
      {"a lot faster", kWalk, speed("fast", kEntire, "a_lot")},
      {"slightly slower", kWalk, speed("slow", kEntire, "slightly")},
      {"speed up at the start", kWalk, speed("fast", kStart + ", " + kMiddle)},
      {"slow down at the end", kWalk, speed("slow", kMiddle + ", " + kEnd)},
      {"pause at frame 90", kWalk, speed("pause", "at_frame(90)")},
      {"pause here", kWalk, speed("pause", "get_current_frame()")},
      {"stop for a second", kWalk, speed("pause", "get_current_frame()")},
      {"freeze in the middle", kWalk, speed("pause", kMiddle)},
      {"hold still for a bit at the end", kWalk, speed("pause", kEnd, "slightly")},
      {"kick higher at frame 166", kLeftKick, tr("left_foot", "up", "at_frame(166)")},
      {"take your kick up a lot", kRightKick, tr("right_foot", "up", at("right_foot", "highest"), "a_lot")},
      {"when you punch, lean forward", kPunch, rot("waist", "flex", at("right_hand", "furthest_from_body"))},
      {"look up when you jump", "", rot("head", "extend", at("waist", "highest"))},
      {"squat at the end", kWalk, tr("waist", "down", kEnd)},
      {"lean back slightly in the middle", kWalk, rot("waist", "extend", kMiddle, "slightly")},
      // Refusals: one sentence naming what was not understood.
      // A side the context does not name comes from the motion (the limb that moves most), named in the
      // assumptions (docs/NATURAL_LANGUAGE.md, "Sides from the motion"); without a context it is asked.
      {"raise your hand", kWalk, tr("left_hand", "up", kEntire)},
      {"bend your elbow", kWalk, rot("left_elbow", "flex", kEntire)},
      {"raise your hand", "", "?which hand"},
      {"spin around", kWalk, "?spin around"},
      {"wave", kWalk, "?how to change the movement"},
      {"", kWalk, "?empty"},
      // Text in another script is not "empty": the translator says it reads English.
      {"подними левую руку", kWalk, "?has no words the rule translator knows: it reads English"},
      {"抬起左手", kWalk, "?has no words the rule translator knows"},
      {"?!", kWalk, "?has no words the rule translator knows"},
      {"make it more dramatic", kWalk, "?make it more dramatic"},
      {"kick", kRightKick, "?how to change the kick"},
      {"move your head up", kWalk, rot("head", "extend", kEntire)},
      {"move your chest forward", kWalk, "?how to move the chest"},
      {"do a backflip", kWalk, "?backflip"},
      {"undo", kWalk, "?nothing to undo"},
      {"again", kWalk, "?no earlier edit"},
      {"no, the other hand", kWalk, "?no earlier edit"},
  };
  // Families written out by template: every side and part with every direction word.
  const char* sides[] = {"left", "right"};
  struct Dir {
    const char* word;
    const char* direction;
  };
  const Dir dirs[] = {{"higher", "up"},     {"lower", "down"},  {"forward", "forward"},
                      {"back", "backward"}, {"out", "outward"}, {"in", "inward"}};
  for (const char* side : sides) {
    for (const char* part : {"hand", "foot"}) {
      for (const Dir& d : dirs) {
        rows.push_back({std::string("move your ") + side + " " + part + " " + d.word + " at the start", kWalk,
                        tr(std::string(side) + "_" + part, d.direction, kStart)});
      }
    }
    rows.push_back(
        {std::string("bend your ") + side + " knee at the end", kWalk, rot(std::string(side) + "_knee", "flex", kEnd)});
    rows.push_back({std::string("straighten your ") + side + " elbow in the middle", kWalk,
                    rot(std::string(side) + "_elbow", "extend", kMiddle)});
    rows.push_back({std::string("put your ") + side + " hand on your head", kWalk,
                    rel(std::string(side) + "_hand", "head", "contact", kEntire)});
    rows.push_back({std::string("put your ") + side + " hand in front of your face at frame 20", kWalk,
                    rel(std::string(side) + "_hand", "head", "in_front", "at_frame(20)")});
    rows.push_back({std::string("keep your ") + side + " foot planted at the end", kWalk,
                    fix(std::string(side) + "_foot", "ground", kMiddle + ", " + kEnd)});
    rows.push_back({std::string("raise your ") + side + " hand a lot when you jump", "",
                    tr(std::string(side) + "_hand", "up", at("waist", "highest"), "a_lot")});
  }
  return rows;
}

Session session_on(const std::string& relative, double start, double end) {
  const test::Clip c = test::load_clip(relative, relative, start, end);
  auto s = Session::from_canonical(c.canonical, c.body_height);
  EXPECT_TRUE(s.ok());
  return std::move(s).value();
}

std::string ops_text(const program::Program& p) {
  std::string out;
  for (const auto& op : p.ops) out += (out.empty() ? "" : "; ") + program::print_op(op);
  return out;
}

TEST(RuleTranslator, TableOfInstructions) {
  const auto rows = table();
  EXPECT_GE(rows.size(), 150u);
  Session kick = session_on("cmu-daz/martial/03.bvh", 13.5, 16.5);
  llm::RuleTranslator rules;
  int right = 0, understood = 0, refusals_expected = 0;
  for (const Row& r : rows) {
    TranslationRequest req{r.instruction, r.context, &kick};
    auto t = rules.translate(req);
    ASSERT_TRUE(t.ok()) << r.instruction << ": " << t.status().message();
    if (r.expected[0] == '?') {
      ++refusals_expected;
      EXPECT_EQ(t->kind, Translation::Kind::kNotUnderstood) << r.instruction << " was read as " << ops_text(t->program);
      if (t->kind == Translation::Kind::kNotUnderstood) {
        const bool names = t->message.find(r.expected.substr(1)) != std::string::npos;
        EXPECT_TRUE(names) << r.instruction << ": " << t->message;
        EXPECT_EQ(std::count(t->message.begin(), t->message.end(), '.'), 1) << "one sentence: " << t->message;
        if (names) ++right;
      }
      continue;
    }
    if (t->kind != Translation::Kind::kProgram) {
      ADD_FAILURE() << r.instruction << " (" << r.context << "): not understood: " << t->message;
      continue;
    }
    ++understood;
    const std::string got = ops_text(t->program);
    EXPECT_EQ(got, r.expected) << r.instruction << " (" << r.context << ")";
    if (got == r.expected) ++right;
    EXPECT_EQ(t->program.load, "motion_0");
    EXPECT_EQ(t->program.save, "motion_1");
  }
  std::printf("RuleTranslator table: %zu instructions, %d to translate (%d understood), %d to refuse; %d / %zu right\n",
              rows.size(), static_cast<int>(rows.size()) - refusals_expected, understood, refusals_expected, right,
              rows.size());
}

TEST(RuleTranslator, ConversationUsesTheHistory) {
  Session s = session_on("cmu-daz/martial/03.bvh", 13.5, 16.5);
  llm::RuleTranslator rules;
  auto r1 = s.edit("kick higher", rules, kRightKick);
  ASSERT_TRUE(r1.ok()) << r1.status().message();
  // "even higher" builds on motion_1 with the same edit, a lot.
  auto r2 = s.edit("even higher", rules, kRightKick);
  ASSERT_TRUE(r2.ok()) << r2.status().message();
  EXPECT_EQ(r2->load, "motion_1");
  EXPECT_NE(s.entry(2).program.find("amount=\"a_lot\""), std::string::npos) << s.entry(2).program;
  // "faster" on motion_2.
  auto r3 = s.edit("faster", rules, kRightKick);
  ASSERT_TRUE(r3.ok());
  EXPECT_EQ(r3->load, "motion_2");
  EXPECT_LT(s.motion(3).frame_count(), s.motion(2).frame_count());
  // "undo" is a copy of motion_2.
  auto r4 = s.edit("undo", rules, kRightKick);
  ASSERT_TRUE(r4.ok());
  EXPECT_EQ(r4->load, "motion_2");
  EXPECT_EQ(s.motion(4).frame_count(), s.motion(2).frame_count());
  // "no, the other leg" redoes the last program's edit with the left leg, on the motion it loaded.
  auto r5 = s.edit("no, the other leg", rules, kRightKick);
  ASSERT_TRUE(r5.ok()) << r5.status().message();
  EXPECT_EQ(r5->load, "motion_1");
  EXPECT_NE(s.entry(5).program.find("\"left_foot\""), std::string::npos) << s.entry(5).program;
  EXPECT_EQ(s.entry(5).program.find("right_foot"), std::string::npos) << s.entry(5).program;
  // Not understood: a clear error and the session unchanged.
  auto bad = s.edit("do a cartwheel", rules, kRightKick);
  ASSERT_FALSE(bad.ok());
  EXPECT_NE(bad.status().message().find("cartwheel"), std::string::npos);
  EXPECT_EQ(s.motion_count(), 6);
}

TEST(RuleTranslator, KickWithoutContextUsesTheMotion) {
  // In martial/03 13.5-16.5 s the left foot kicks highest.
  Session s = session_on("cmu-daz/martial/03.bvh", 13.5, 16.5);
  llm::RuleTranslator rules;
  auto t = rules.translate({"kick higher", "", &s});
  ASSERT_TRUE(t.ok());
  ASSERT_EQ(t->kind, Translation::Kind::kProgram);
  EXPECT_EQ(ops_text(t->program), tr("left_foot", "up", at("left_foot", "highest")));
  EXPECT_NE(t->message.find("left leg"), std::string::npos) << t->message;
}

TEST(RuleTranslator, TranslatedEditsPassFidelityOnRealClips) {
  // Every understood row of the table, run on a clip that has the movement it names.
  llm::RuleTranslator rules;
  int ran = 0, passed = 0;
  std::vector<std::string> failures;
  struct ClipFor {
    const char* path;
    double a, b;
  };
  const std::map<std::string, ClipFor> clip_for = {
      {kRightKick, {"cmu-daz/martial/03.bvh", 13.5, 16.5}},
      {kLeftKick, {"cmu-daz/martial/03.bvh", 13.5, 16.5}},
      {kPunch, {"cmu-cc/002_05.bvh", 11.5, 14.5}},
      {kWalk, {"cmu-cc/002_01.bvh", 0, 0}},
      {"a person jumps", {"cmu-cc/001_01.bvh", 2.4, 5.0}},
      {"a person jumps and lands on the left foot", {"cmu-cc/001_01.bvh", 2.4, 5.0}},
      {"", {"cmu-cc/001_01.bvh", 2.4, 5.0}}};
  std::map<std::string, Session> sessions;
  for (const auto& [ctx, c] : clip_for) sessions.emplace(ctx, session_on(c.path, c.a, c.b));
  for (const Row& r : table()) {
    if (r.expected[0] == '?') continue;
    Session& base = sessions.at(r.context);
    Session s = base;
    auto e = s.edit(r.instruction, rules, r.context);
    ++ran;
    if (!e.ok()) {
      failures.push_back(r.instruction + ": " + e.status().message());
      continue;
    }
    if (e->fidelity_passed == e->fidelity_total) {
      ++passed;
    } else {
      std::string why;
      for (const auto& o : e->ops) {
        if (!o.passed) why += " [" + o.text + ": " + o.check + "]";
      }
      failures.push_back(r.instruction + ":" + why);
    }
  }
  for (const auto& f : failures) std::printf("  not passed: %s\n", f.c_str());
  std::printf("RuleTranslator end to end: %d / %d edits pass Fidelity-Auto (%.1f%%)\n", passed, ran,
              100.0 * passed / ran);
  EXPECT_GE(static_cast<double>(passed) / ran, 0.9);
}

}  // namespace
}  // namespace meo

namespace meo {
namespace {

// "every kick" / "the second kick" / "this kick" (docs/NATURAL_LANGUAGE.md, "How an instruction is read"):
// translated to occurrence= and run through the session on real clips with several kicks.
void check_kicks(const char* path) {
  SCOPED_TRACE(path);
  Session base = session_on(path, 0, 0);
  llm::RuleTranslator rules;
  const MotionAnalysis src(base.motion(0), base.body_height());
  const double scale = src.body().scale;

  Session all = base;
  auto every = all.edit("make every kick higher", rules, "");
  ASSERT_TRUE(every.ok()) << every.status().message();
  ASSERT_NE(all.entry(1).program.find("occurrence=\"all\""), std::string::npos) << all.entry(1).program;
  const int ankle =
      all.entry(1).program.find("left_foot") != std::string::npos ? canonical::kLeftAnkle : canonical::kRightAnkle;
  ASSERT_GE(every->ops.size(), 2u) << "the clip should hold several kicks";
  std::vector<int> kicks;
  const MotionAnalysis out(all.motion(1), src.body().height, src.body().floor);
  auto raised = [&](const MotionAnalysis& a, int f) { return a.position(f, ankle).y() - src.position(f, ankle).y(); };
  for (const OpOutcome& o : every->ops) {
    kicks.push_back(o.first);
    std::printf("  %s: every kick, kick at frame %d raised %+.3f m\n", path, o.first, raised(out, o.first));
    EXPECT_GT(raised(out, o.first), 0.1 * scale) << "frame " << o.first;
  }

  Session second = base;
  auto two = second.edit("the second kick higher", rules, "");
  ASSERT_TRUE(two.ok()) << two.status().message();
  EXPECT_NE(second.entry(1).program.find("occurrence=2"), std::string::npos) << second.entry(1).program;
  EXPECT_NE(two->translation.reading.find("time number 2"), std::string::npos) << two->translation.reading;
  ASSERT_EQ(two->ops.size(), 1u);
  EXPECT_EQ(two->ops[0].first, kicks[1]);
  const MotionAnalysis out2(second.motion(1), src.body().height, src.body().floor);
  for (size_t i = 0; i < kicks.size(); ++i) {
    if (i == 1)
      EXPECT_GT(raised(out2, kicks[i]), 0.1 * scale);
    else
      EXPECT_LT(raised(out2, kicks[i]), 0.05 * scale) << "only the second kick moves; frame " << kicks[i];
  }

  // "this kick" and "the kick here": the one nearest the playhead.
  for (const char* text : {"this kick higher", "raise the kick here", "kick higher at the playhead"}) {
    Session here = base;
    here.set_playhead(kicks.back() - 3);
    auto r = here.edit(text, rules, "");
    ASSERT_TRUE(r.ok()) << text << ": " << r.status().message();
    EXPECT_NE(here.entry(1).program.find("occurrence=\"playhead\""), std::string::npos) << here.entry(1).program;
    ASSERT_EQ(r->ops.size(), 1u);
    EXPECT_EQ(r->ops[0].first, kicks.back()) << text;
  }
}

TEST(RuleTranslator, EveryKickAndTheSecondKickOnABandaiKickClip) {
  check_kicks("bandai-eval/dataset-1_kick_normal_001.bvh");
}

TEST(RuleTranslator, EveryKickAndTheSecondKickOnAMartialArtsClip) { check_kicks("cmu-daz/martial/04.bvh"); }

TEST(RuleTranslator, OccurrenceWordsAndTheirRefusals) {
  Session s = session_on("cmu-daz/martial/03.bvh", 13.5, 16.5);
  llm::RuleTranslator rules;
  struct Case {
    const char* text;
    const char* expect;  // in the program, or "?" + words of the refusal
  };
  const Case cases[] = {
      {"the 3rd kick higher", "occurrence=3"},
      {"make each kick a bit lower", "occurrence=\"all\""},
      {"only the first kick should be higher", "occurrence=1"},
      {"after the second kick, guard your face", "after_joint(\"right_foot\", \"highest\", occurrence=2)"},
      {"slow down the second kick", "before_joint(\"right_foot\", \"highest\", occurrence=2)"},
      {"every punch further", "occurrence=\"all\""},
      {"the last kick higher", "?\"last kick\""},
      {"make the final punch go further", "?\"final punch\""},
      {"every kick slower",
       "do_change_speed(\"slow\", before_joint(\"right_foot\", \"highest\", occurrence=\"all\"), "
       "after_joint(\"right_foot\", \"highest\", occurrence=\"all\"))"},
      {"pause after each kick", "after_joint(\"right_foot\", \"highest\", occurrence=\"all\"))"},
      {"the second kick higher at the start", "?also a time of the clip"},
  };
  for (const Case& c : cases) {
    auto t = rules.translate({c.text, kRightKick, &s});
    ASSERT_TRUE(t.ok()) << c.text;
    if (c.expect[0] == '?') {
      ASSERT_EQ(t->kind, Translation::Kind::kNotUnderstood) << c.text << " was read as " << ops_text(t->program);
      EXPECT_NE(t->message.find(c.expect + 1), std::string::npos) << c.text << ": " << t->message;
      EXPECT_EQ(std::count(t->message.begin(), t->message.end(), '.'), 1) << "one sentence: " << t->message;
    } else {
      ASSERT_EQ(t->kind, Translation::Kind::kProgram) << c.text << ": " << t->message;
      EXPECT_NE(ops_text(t->program).find(c.expect), std::string::npos) << c.text << ": " << ops_text(t->program);
    }
  }
}

// Typed "undo" walks back the stack like Session::undo(): three in a row reach motion_0.
TEST(RuleTranslator, RepeatedUndoWalksBackTheStack) {
  Session s = session_on("cmu-daz/martial/03.bvh", 13.5, 16.5);
  llm::RuleTranslator rules;
  ASSERT_TRUE(s.edit("kick higher", rules, kRightKick).ok());   // motion_1 from motion_0
  ASSERT_TRUE(s.edit("faster", rules, kRightKick).ok());        // motion_2 from motion_1
  ASSERT_TRUE(s.edit("lean forward", rules, kRightKick).ok());  // motion_3 from motion_2
  const int frames[] = {s.motion(2).frame_count(), s.motion(1).frame_count(), s.motion(0).frame_count()};
  const char* words[] = {"undo", "go back", "undo"};
  for (int i = 0; i < 3; ++i) {
    auto r = s.edit(words[i], rules, kRightKick);
    ASSERT_TRUE(r.ok()) << r.status().message();
    EXPECT_EQ(r->load, "motion_" + std::to_string(2 - i)) << "undo number " << i + 1;
    EXPECT_EQ(s.motion(s.motion_count() - 1).frame_count(), frames[i]);
    EXPECT_TRUE(s.entry(s.motion_count() - 1).undo);
    EXPECT_EQ(s.undo_target(), i < 2 ? 1 - i : -1);
  }
  EXPECT_EQ(s.motion_count(), 7);
  // Back at motion_0: a fourth undo is refused and the session is unchanged.
  auto more = s.edit("undo", rules, kRightKick);
  ASSERT_FALSE(more.ok());
  EXPECT_NE(more.status().message().find("nothing left to undo"), std::string::npos) << more.status().message();
  EXPECT_EQ(s.motion_count(), 7);
  // A new edit after the undos is undone back to the motion it loaded (motion_6, a copy of motion_0).
  ASSERT_TRUE(s.edit("kick higher", rules, kRightKick).ok());
  auto again = s.edit("undo", rules, kRightKick);
  ASSERT_TRUE(again.ok());
  EXPECT_EQ(again->load, "motion_6");
}

// Families of phrasing from the fresh paraphrase table (docs/NATURAL_LANGUAGE.md, "The fresh table"):
// descriptive notes, informal body words, clip parts and extreme moments as times, take-off and
// push-off, counted time clauses, a smaller hop, the standing leg, pins, relations, purpose clauses,
// overdone descriptions and states. Each row was misread or refused before these families were added.
TEST(RuleTranslator, FreshPhrasingFamilies) {
  struct Case {
    const char* text;
    const char* context;
    std::string expect;
  };
  const std::string kRightFootTop = at("right_foot", "highest");
  const std::vector<Case> cases = {
      // Descriptive notes: what is wrong, read as the fix.
      {"he looks too stiff in the knees", "a man walks",
       rot("left_knee", "flex", kEntire) + "; " + rot("right_knee", "flex", kEntire)},
      {"his left elbow looks too bent", "", rot("left_elbow", "extend", kEntire)},
      {"her posture is too upright", "", rot("waist", "flex", kEntire)},
      {"his hips are sitting too low", "", tr("waist", "up", kEntire)},
      {"the arms look stiff", "", rot("left_elbow", "flex", kEntire) + "; " + rot("right_elbow", "flex", kEntire)},
      {"he is slouching", "", rot("waist", "extend", kEntire)},
      {"the kick looks weak", kRightKick, tr("right_foot", "up", kRightFootTop)},
      {"the walk feels rushed", "", speed("slow", kEntire)},
      {"the raised arm is bent, straighten it", "a person raises the right arm", rot("right_elbow", "extend", kEntire)},
      // Body words.
      {"tilt the noggin down", "", rot("head", "flex", kEntire)},
      {"tuck the chin more", "", rot("head", "flex", kEntire, "a_lot")},
      {"straighten up the torso", "", rot("waist", "extend", kEntire)},
      {"keep the torso upright during the kick", kRightKick, rot("waist", "extend", kRightFootTop)},
      {"stand more upright", "", rot("waist", "extend", kEntire, "a_lot")},
      // Clip parts and extreme moments.
      {"halfway through, he glances down", "", rot("head", "flex", kMiddle)},
      {"in the middle of the clip, lower the hips more", "", tr("waist", "down", kMiddle, "a_lot")},
      {"slow the middle part down", "", speed("slow", kMiddle)},
      {"on the last frame, raise both hands", "", tr("left_hand", "up", kEnd) + "; " + tr("right_hand", "up", kEnd)},
      {"at the bottom of the bow, drop the head further", "a bow", rot("head", "flex", at("head", "lowest"))},
      {"bend over further at the lowest point", "", rot("waist", "flex", at("waist", "lowest"))},
      {"tuck the knees in the air", "",
       rot("left_knee", "flex", at("waist", "highest")) + "; " + rot("right_knee", "flex", at("waist", "highest"))},
      // Take-off, push-off, a raised leg, counted time clauses.
      {"right before he takes off, crouch lower", "a man hops",
       tr("waist", "down", at("left_foot", "leaves_ground", "before_joint"))},
      {"as the left foot pushes off, swing the right arm forward more", "",
       rot("right_shoulder", "flex", at("left_foot", "leaves_ground"), "a_lot")},
      {"while the leg is up, pull the arms in", kRightKick,
       rot("left_shoulder", "adduct", kRightFootTop) + "; " + rot("right_shoulder", "adduct", kRightFootTop)},
      {"the second time the left foot hits the floor, pause", "",
       "do_change_speed(\"pause\", when_joint(\"left_foot\", \"touches_ground\", occurrence=2))"},
      {"every time the right foot lands, raise the left hand", "",
       "do_translate(\"left_hand\", \"up\", when_joint(\"right_foot\", \"touches_ground\", occurrence=\"all\"))"},
      {"straighten the right arm fully when punching", "a boxer throws punches",
       rot("right_elbow", "extend", at("right_hand", "furthest_from_body"), "a_lot")},
      // Actions made smaller or bigger; the standing leg; -ing verbs; tempo words.
      {"make the hop a bit smaller", "hopping", tr("waist", "down", at("waist", "highest"), "slightly")},
      {"more oomph on the kick", kRightKick, tr("right_foot", "up", kRightFootTop)},
      {"sort of bend the standing knee a little", kRightKick, rot("left_knee", "flex", kEntire, "slightly")},
      {"try leaning back slightly at the start", "", rot("waist", "extend", kStart, "slightly")},
      {"quicken it slightly", "", speed("fast", kEntire, "slightly")},
      // Pins, relations, two edits at once, a purpose clause.
      {"the left foot is sliding around, nail it to the floor", "", fix("left_foot", "ground", kEntire)},
      {"stop the right foot from sliding", "", fix("right_foot", "in_place", kEntire)},
      {"lock the right hand in place for the first half", "", fix("right_hand", "in_place", kStart + ", " + kMiddle)},
      {"keep the left foot well off the ground", "", rel("left_foot", "ground", "above", kEntire)},
      {"keep the hips above the knees", "", rel("waist", "left_knee", "above", kEntire)},
      {"make the hands meet over the head", "", rel("left_hand", "right_hand", "contact", kEntire)},
      {"scratch the head with the right hand", "", rel("right_hand", "head", "contact", kEntire)},
      {"lean forward while bending the knees", "",
       rot("waist", "flex", kEntire) + "; " + rot("left_knee", "flex", kEntire) + "; " +
           rot("right_knee", "flex", kEntire)},
      {"lower the left foot at the start so it is flat on the ground", "", tr("left_foot", "down", kStart)},
      // Overdone descriptions, states after a copula, terse lists, action-only time clauses.
      {"she leans forward too much", "", rot("waist", "extend", kEntire)},
      {"the kick is a little low", kRightKick, tr("right_foot", "up", kRightFootTop, "slightly")},
      {"the left foot drags", "", tr("left_foot", "up", kEntire)},
      {"less bend in the knees", "", rot("left_knee", "extend", kEntire) + "; " + rot("right_knee", "extend", kEntire)},
      {"make him more hunched", "", rot("waist", "flex", kEntire, "a_lot")},
      {"the landing is too stiff", "",
       rot("left_knee", "flex", at("left_foot", "touches_ground")) + "; " +
           rot("right_knee", "flex", at("left_foot", "touches_ground"))},
      {"speed it up", "", speed("fast", kEntire)},
      {"head up, chest out", "", rot("head", "extend", kEntire) + "; " + rot("waist", "extend", kEntire)},
      {"on the second kick, lean back", kRightKick,
       "do_rotate(\"waist\", \"extend\", when_joint(\"right_foot\", \"highest\", occurrence=2))"},
      {"lock the feet", "", fix("left_foot", "ground", kEntire) + "; " + fix("right_foot", "ground", kEntire)},
      {"in the opening seconds, raise the left hand", "", tr("left_hand", "up", kStart)},
      {"raise the left hand and the right foot", "",
       tr("left_hand", "up", kEntire) + "; " + tr("right_foot", "up", kEntire)},
      {"would you mind raising the right hand", "", tr("right_hand", "up", kEntire)},
      {"lock the elbows", "", rot("left_elbow", "extend", kEntire) + "; " + rot("right_elbow", "extend", kEntire)},
      {"the hands should touch", "", rel("left_hand", "right_hand", "contact", kEntire)},
  };
  Session s = session_on("cmu-daz/martial/03.bvh", 13.5, 16.5);
  llm::RuleTranslator rules;
  for (const Case& c : cases) {
    auto t = rules.translate({c.text, c.context, &s});
    ASSERT_TRUE(t.ok()) << c.text << ": " << t.status().message();
    if (t->kind != Translation::Kind::kProgram) {
      ADD_FAILURE() << c.text << ": not understood: " << t->message;
      continue;
    }
    EXPECT_EQ(ops_text(t->program), c.expect) << c.text << " (" << c.context << ")";
  }
}

// "undo the last two changes", "scrap that", "go back to the original": undo read from its words,
// stepping back that many edits; "tone it down" is the last edit again, one amount smaller, on the
// motion it was applied to.
TEST(RuleTranslator, UndoStepsAndToningDownFromTheirWords) {
  Session s = session_on("cmu-daz/martial/03.bvh", 13.5, 16.5);
  llm::RuleTranslator rules;
  ASSERT_TRUE(s.edit("kick higher", rules, kRightKick).ok());   // motion_1 from motion_0
  ASSERT_TRUE(s.edit("faster", rules, kRightKick).ok());        // motion_2 from motion_1
  ASSERT_TRUE(s.edit("lean forward", rules, kRightKick).ok());  // motion_3 from motion_2
  auto two = rules.translate({"undo the last two changes", kRightKick, &s});
  ASSERT_TRUE(two.ok());
  ASSERT_EQ(two->kind, Translation::Kind::kRestore) << two->message;
  EXPECT_EQ(two->restore, 1);
  auto one = rules.translate({"actually, scrap that", kRightKick, &s});
  ASSERT_TRUE(one.ok());
  ASSERT_EQ(one->kind, Translation::Kind::kRestore) << one->message;
  EXPECT_EQ(one->restore, 2);
  auto all = rules.translate({"go back to the original", kRightKick, &s});
  ASSERT_TRUE(all.ok());
  ASSERT_EQ(all->kind, Translation::Kind::kRestore) << all->message;
  EXPECT_EQ(all->restore, 0);
  auto named = rules.translate({"go back to motion_1", kRightKick, &s});
  ASSERT_TRUE(named.ok());
  ASSERT_EQ(named->kind, Translation::Kind::kRestore) << named->message;
  EXPECT_EQ(named->restore, 1);
  auto led = rules.translate({"undo the lean", kRightKick, &s});
  ASSERT_TRUE(led.ok());
  ASSERT_EQ(led->kind, Translation::Kind::kRestore) << led->message;
  EXPECT_EQ(led->restore, 2);
  // "lean back" is an edit, not an undo.
  auto lean = rules.translate({"lean back", kRightKick, &s});
  ASSERT_TRUE(lean.ok());
  EXPECT_EQ(lean->kind, Translation::Kind::kProgram);
  // Toning down: a lot -> normal, from the motion the last edit loaded.
  ASSERT_TRUE(s.edit("raise the left hand a lot", rules, kRightKick).ok());  // motion_4 from motion_3
  auto less = rules.translate({"tone it down", kRightKick, &s});
  ASSERT_TRUE(less.ok());
  ASSERT_EQ(less->kind, Translation::Kind::kProgram) << less->message;
  EXPECT_EQ(less->program.load, "motion_3");
  EXPECT_EQ(ops_text(less->program), tr("left_hand", "up", kEntire));
}

// Misspellings (docs/NATURAL_LANGUAGE.md, "Misspellings"): an unknown word of 4+ letters one
// edit away from exactly one vocabulary word is read as that word, and the reading says so.
TEST(RuleTranslator, MisspelledWordsReadAsTheirCorrectTwin) {
  struct Case {
    const char* typo;
    const char* correct;
    const char* context;
    const char* note;  // the assumption the reading reports
  };
  const std::vector<Case> cases = {
      {"kcik higher", "kick higher", kRightKick, "read \"kcik\" as \"kick\""},  // swapped letters
      {"raise the rigth arm", "raise the right arm", "", "read \"rigth\" as \"right\""},
      {"bend the left elbwo", "bend the left elbow", "", "read \"elbwo\" as \"elbow\""},
      {"straighten the rihgt knee", "straighten the right knee", "", "read \"rihgt\" as \"right\""},
      {"move the left arm to the rihgt sholder", "move the left arm to the right shoulder", "",
       "read \"sholder\" as \"shoulder\""},  // missing
      {"kick hgher", "kick higher", kLeftKick, "read \"hgher\" as \"higher\""},
      {"move the left leg forwrd", "move the left leg forward", "", "read \"forwrd\" as \"forward\""},
      {"make it slowwer", "make it slower", "", "read \"slowwer\" as \"slower\""},  // doubled letter
      {"kick fasster", "kick faster", kRightKick, "read \"fasster\" as \"faster\""},
      {"raise the lefft hand", "raise the left hand", "", "read \"lefft\" as \"left\""},
      {"lower the rught foot", "lower the right foot", "", "read \"rught\" as \"right\""},  // wrong letter
      {"bend the knres", "bend the knees", "", "read \"knres\" as \"knees\""},
      {"raise both arns", "raise both arms", "", "read \"arns\" as \"arms\""},
      {"make the jump slowet", "make the jump slower", "a person jumps", "read \"slowet\" as \"slower\""},
  };
  Session s = session_on("cmu-daz/martial/03.bvh", 13.5, 16.5);
  llm::RuleTranslator rules;
  for (const Case& c : cases) {
    auto typo = rules.translate(TranslationRequest{c.typo, c.context, &s});
    auto good = rules.translate(TranslationRequest{c.correct, c.context, &s});
    ASSERT_TRUE(typo.ok() && good.ok()) << c.typo;
    ASSERT_EQ(good->kind, Translation::Kind::kProgram) << c.correct << ": " << good->message;
    ASSERT_EQ(typo->kind, Translation::Kind::kProgram) << c.typo << ": " << typo->message;
    EXPECT_EQ(ops_text(typo->program), ops_text(good->program)) << c.typo;
    EXPECT_NE(std::find(typo->assumptions.begin(), typo->assumptions.end(), c.note), typo->assumptions.end())
        << c.typo << ": " << typo->message;
    EXPECT_NE(typo->message.find(c.note), std::string::npos) << typo->message;
  }
  // Never corrected: a known word ("lift" is not "left").
  auto known = rules.translate(TranslationRequest{"lift the left arm", "", &s});
  ASSERT_TRUE(known.ok());
  EXPECT_EQ(known->message.find("read \""), std::string::npos) << known->message;
  // Past the one-edit step, hunspell (with meo's vocabulary) reads what it can and says so: an
  // ambiguous word takes its best suggestion ("hnad": hand; "slowr": slower, the letters only left
  // out), and words under 4 letters too ("lef", "kik", "arn"). Skipped without hunspell.
  const char* read_as[][3] = {{"raise the left hnad", "", "read \"hnad\" as \"hand\""},
                              {"make the kick slowr", kRightKick, "read \"slowr\" as \"slower\""},
                              {"raise the lef arm", "", "read \"lef\" as \"left\""},
                              {"kik higher", kRightKick, "read \"kik\" as \"kick\""},
                              {"raise the left arn", "", "read \"arn\" as \"arm\""}};
  for (const auto& k : read_as) {
    auto t = rules.translate(TranslationRequest{k[0], k[1], &s});
    ASSERT_TRUE(t.ok()) << k[0];
    if (t->message.find("read \"") == std::string::npos) continue;  // no hunspell on this machine
    EXPECT_NE(std::find(t->assumptions.begin(), t->assumptions.end(), k[2]), t->assumptions.end())
        << k[0] << ": " << t->message;
  }
  auto lift = rules.translate(TranslationRequest{"lift the left arm", "", &s});
  auto raise = rules.translate(TranslationRequest{"raise the left arm", "", &s});
  ASSERT_TRUE(lift.ok() && raise.ok());
  EXPECT_EQ(ops_text(lift->program), ops_text(raise->program));
}

}  // namespace
}  // namespace meo

namespace meo {
namespace {

// "every kick, not just the one" after an interval edit (a pin, a speed change) puts it at every
// kick, both ends at every occurrence (docs/MEO_LANGUAGE.md, "Repeated moments"), and it runs.
TEST(RuleTranslator, EveryKickNotJustTheOneAfterAnInterval) {
  const char* kContext = "a person kicks with the right leg";
  for (const char* first : {"keep the left foot planted during the kick", "slow down the second kick"}) {
    Session s = session_on("bandai-eval/dataset-1_kick_normal_001.bvh", 0, 0);
    llm::RuleTranslator rules;
    ASSERT_TRUE(s.edit(first, rules, kContext).ok()) << first;
    auto t = rules.translate({"every kick, not just the one", kContext, &s});
    ASSERT_TRUE(t.ok());
    ASSERT_EQ(t->kind, Translation::Kind::kProgram) << first << ": " << t->message;
    ASSERT_EQ(t->program.ops.size(), 1u);
    EXPECT_EQ(t->program.ops[0].time.occurrence, "all") << first;
    ASSERT_TRUE(t->program.ops[0].end.has_value());
    EXPECT_EQ(t->program.ops[0].end->occurrence, "all") << first;
    auto e = s.edit("every kick, not just the one", rules, kContext);
    ASSERT_TRUE(e.ok()) << first << ": " << e.status().message();
    EXPECT_GE(e->ops.size(), 3u) << first << ": one op a kick";
  }
}

}  // namespace
}  // namespace meo
