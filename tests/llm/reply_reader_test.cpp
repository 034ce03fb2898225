// The reply reader (meo/llm/reply_reader.hpp) on its own: each reply shape gives the reading the
// translator acts on. The replay suite (llm_replay_test.cpp) drives the same shapes end to end.
#include "meo/llm/reply_reader.hpp"

#include <gtest/gtest.h>

#include <functional>
#include <nlohmann/json.hpp>

#include "meo/core/program/printer.hpp"
#include "meo/llm/program_schema.hpp"

namespace meo {
namespace {

using llm::ReplyReading;
using Kind = ReplyReading::Kind;

const std::string kLeft =
    "def edit():\n    # the left hand, mid-walk\n    load_motion(\"motion_0\")\n"
    "    do_translate(\"left_hand\", \"up\", at_global_moment(\"middle_of_motion\"))\n    save_motion(\"motion_1\")\n";
const std::string kRight =
    "def edit():\n    load_motion(\"motion_0\")\n"
    "    do_translate(\"right_hand\", \"up\", at_global_moment(\"middle_of_motion\"))\n    save_motion(\"motion_1\")\n";

std::string fenced(const std::string& code, const std::string& lang = "python") {
  return "```" + lang + "\n" + code + "```\n";
}

const std::string kJson =
    R"({"reasoning":"raise the left hand at mid-walk","kind":"program","message":null,"load":"motion_0",)"
    R"("save":"motion_1","ops":[{"op":"translate","joint":"left_hand","direction":"up","amount":null,)"
    R"("time":{"fn":"at_global_moment","moment":"middle_of_motion"}}]})";

void expect_left(const ReplyReading& r) {
  ASSERT_EQ(r.kind, Kind::kProgram) << r.message;
  ASSERT_EQ(r.program.ops.size(), 1u);
  EXPECT_EQ(r.program.ops[0].joint, "left_hand");
  EXPECT_EQ(r.program.load, "motion_0");
  EXPECT_EQ(r.program.save, "motion_1");
}

TEST(ReplyReader, PythonFencedAndBare) {
  expect_left(llm::read_reply_text(fenced(kLeft)));
  expect_left(llm::read_reply_text(kLeft));
  expect_left(llm::read_reply_text("Here you go:\n" + fenced(kLeft) + "That raises it."));
  EXPECT_EQ(llm::read_reply_text(kLeft).reasoning, "the left hand, mid-walk");
}

TEST(ReplyReader, JsonFencedBareAndWithNulls) {
  const ReplyReading a = llm::read_reply_text(fenced(kJson, "json"));
  expect_left(a);
  EXPECT_TRUE(a.json);
  EXPECT_EQ(a.reasoning, "raise the left hand at mid-walk");
  expect_left(llm::read_reply_text(kJson));
  expect_left(llm::read_reply_text("The answer: " + kJson));
  // The program JSON of program_json.hpp, with nulls for optional fields (strict schemas).
  const std::string ir =
      R"({"format":"meo-program","version":1,"load":"motion_0","save":"motion_1","ops":[{"op":"translate",)"
      R"("joint":"left_hand","direction":"up","amount":null,"time":{"fn":"when_joint","joint":"left_foot",)"
      R"("moment":"highest","is_verb":null,"occurrence":null}}]})";
  expect_left(llm::read_reply_text(ir));
  // A broken JSON object is an error for the model, not prose.
  const ReplyReading bad = llm::read_reply_text(R"({"kind":"program","ops":[)");
  EXPECT_EQ(bad.kind, Kind::kInvalid);
  EXPECT_NE(bad.message.find("JSON"), std::string::npos) << bad.message;
}

TEST(ReplyReader, ThinkBlocksAreNeverRead) {
  expect_left(llm::read_reply_text("<think>Maybe:\n" + kRight + "no, the left.</think>\n" + fenced(kLeft)));
  // A server that strips the opening tag.
  expect_left(llm::read_reply_text("draft:\n" + fenced(kRight) + "</think>\n\n" + kLeft));
  // Only thinking, never finished.
  const ReplyReading r = llm::read_reply_text("<think>let me see\n" + kRight);
  EXPECT_EQ(r.kind, Kind::kInvalid);
  EXPECT_NE(r.message.find("only a <think> block"), std::string::npos) << r.message;
  EXPECT_EQ(llm::strip_think("a<think>x</think>b<think>y</think>c"), "abc");
}

TEST(ReplyReader, TwoProgramsAreRefused) {
  for (const std::string& text : {fenced(kRight) + "or\n" + fenced(kLeft), fenced(kRight + "\n" + kLeft),
                                  kRight + "\n" + kLeft, kJson + "\n" + kJson}) {
    const ReplyReading r = llm::read_reply_text(text);
    EXPECT_EQ(r.kind, Kind::kInvalid) << text;
    EXPECT_NE(r.message.find("2 programs"), std::string::npos) << r.message;
  }
}

TEST(ReplyReader, RefusalsAndQuestions) {
  ReplyReading r = llm::read_reply_text("I'm sorry, I can't map \"moonwalk\" onto these functions.");
  EXPECT_EQ(r.kind, Kind::kNotUnderstood);
  EXPECT_NE(r.message.find("moonwalk"), std::string::npos);
  r = llm::read_reply_text("NOT_UNDERSTOOD: there is no function for facial expressions");
  EXPECT_EQ(r.kind, Kind::kNotUnderstood);
  EXPECT_EQ(r.message, "there is no function for facial expressions");
  r = llm::read_reply_text(R"({"reasoning":"no smile op","kind":"not_understood","message":"meo cannot smile",)"
                           R"("load":null,"save":null,"ops":[]})");
  EXPECT_EQ(r.kind, Kind::kNotUnderstood);
  EXPECT_EQ(r.message, "meo cannot smile");
  r = llm::read_reply_text(
      R"({"reasoning":"two kicks","kind":"question","message":"Which kick, the first or the second?",)"
      R"("load":null,"save":null,"ops":[]})");
  EXPECT_EQ(r.kind, Kind::kQuestion);
  EXPECT_EQ(r.message, "Which kick, the first or the second?");
  r = llm::read_reply_text("Do you mean the left hand or the right hand?");
  EXPECT_EQ(r.kind, Kind::kQuestion);
  r = llm::read_reply_text("QUESTION: which hand?");
  EXPECT_EQ(r.kind, Kind::kQuestion);
  EXPECT_EQ(r.message, "which hand?");
  // A refusal written as a comment in a fence, with no def.
  r = llm::read_reply_text("```python\n# NOT_UNDERSTOOD: no function turns the head into a hat\n```");
  EXPECT_EQ(r.kind, Kind::kNotUnderstood);
  EXPECT_EQ(r.message, "no function turns the head into a hat");
  // Prose that is neither goes back to the model.
  r = llm::read_reply_text("Raising the hand now.");
  EXPECT_EQ(r.kind, Kind::kInvalid);
  EXPECT_NE(r.message.find("holds no program"), std::string::npos);
}

TEST(ReplyReader, RestoresAreNotEmptyEdits) {
  ReplyReading r = llm::read_reply_text(fenced(
      "def edit():\n    # undo: back to motion_1\n    load_motion(\"motion_1\")\n    save_motion(\"motion_3\")\n"));
  ASSERT_EQ(r.kind, Kind::kRestore) << r.message;
  EXPECT_EQ(r.restore, 1);
  EXPECT_EQ(r.restore_save, "motion_3");
  r = llm::read_reply_text(
      R"({"reasoning":"undo","kind":"undo","message":null,"load":"motion_0","save":"motion_2","ops":[]})");
  ASSERT_EQ(r.kind, Kind::kRestore) << r.message;
  EXPECT_EQ(r.restore, 0);
  // "undo" naming no motion: the translator asks the session what an undo goes back to.
  r = llm::read_reply_text(R"({"reasoning":"undo","kind":"undo","message":null,"load":null,"save":null,"ops":[]})");
  ASSERT_EQ(r.kind, Kind::kRestore) << r.message;
  EXPECT_TRUE(r.undo_target);
  // A restore must name its motion.
  r = llm::read_reply_text(R"({"reasoning":"back","kind":"restore","message":null,"load":null,"save":null,"ops":[]})");
  EXPECT_EQ(r.kind, Kind::kInvalid);
}

TEST(ReplyReader, EmptyToolCallsAndTruncated) {
  llm::ChatReply empty;
  empty.has_content = true;
  EXPECT_NE(llm::read_reply(empty).message.find("empty"), std::string::npos);
  llm::ChatReply tool;
  tool.tool_calls = 1;
  tool.tool_call_text = "edit_motion({\"joint\":\"left_hand\"})";
  const ReplyReading t = llm::read_reply(tool);
  EXPECT_EQ(t.kind, Kind::kInvalid);
  EXPECT_NE(t.message.find("called a tool (edit_motion("), std::string::npos) << t.message;
  llm::ChatReply cut;
  cut.has_content = true;
  cut.content = fenced(kLeft).substr(0, 60);
  cut.finish_reason = "length";
  const ReplyReading c = llm::read_reply(cut);
  EXPECT_EQ(c.kind, Kind::kInvalid);
  EXPECT_TRUE(c.truncated);
  EXPECT_NE(c.message.find("token limit"), std::string::npos);
}

TEST(ProgramSchema, GeneratedFromTheVocabulary) {
  const auto rf = nlohmann::ordered_json::parse(llm::program_response_format_json());
  EXPECT_EQ(rf.at("type"), "json_schema");
  const auto& schema = rf.at("json_schema").at("schema");
  EXPECT_EQ(schema.at("properties").begin().key(), "reasoning") << "reasoning comes first";
  const auto kinds = schema.at("properties").at("kind").at("enum");
  for (const char* k : {"program", "undo", "restore", "not_understood", "question"}) {
    EXPECT_NE(std::find(kinds.begin(), kinds.end(), k), kinds.end()) << k;
  }
  const std::string text = rf.dump();
  for (const char* word : {"\"left_hand\"", "\"middle_of_motion\"", "\"highest\"", "\"abduct\"", "\"change_speed\"",
                           "\"relative_translate\"", "\"fix_joint\"", "\"in_place\""}) {
    EXPECT_NE(text.find(word), std::string::npos) << word;
  }
  EXPECT_EQ(schema.at("properties").at("ops").at("items").at("anyOf").size(), 5u) << "one branch per operator";
  // Strict mode (OpenAI): every object lists all its properties as required and allows no others.
  std::function<void(const nlohmann::ordered_json&)> strict = [&](const nlohmann::ordered_json& j) {
    if (j.is_object()) {
      if (j.contains("properties")) {
        EXPECT_EQ(j.at("additionalProperties"), false);
        EXPECT_EQ(j.at("required").size(), j.at("properties").size());
      }
      EXPECT_FALSE(j.contains("pattern"));
      EXPECT_FALSE(j.contains("minimum"));
      for (const auto& item : j.items()) strict(item.value());
    } else if (j.is_array()) {
      for (const auto& v : j) strict(v);
    }
  };
  strict(schema);
}

}  // namespace
}  // namespace meo
