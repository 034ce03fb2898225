// The replay suite (issue 30): reply shapes that real models produce, each replayed by the scripted
// OpenAI-compatible server on 127.0.0.1 through LlmTranslator and Session::edit, with the outcome
// and the number of requests it takes. Every failure or refusal leaves the session as it was.
#include <gtest/gtest.h>

#include <chrono>
#include <functional>
#include <nlohmann/json.hpp>

#include "manifest.hpp"
#include "meo/core/bvh/bvh_reader.hpp"
#include "meo/core/session/session.hpp"
#include "meo/llm/llm_translator.hpp"
#include "scripted_llm_server.hpp"

namespace meo {
namespace {

using test::chat_reply;
using test::ScriptedLlmServer;
using test::ScriptedReply;

std::string program(int load, int save, const std::string& call) {
  return "def edit():\n    # reasoning in a comment\n    load_motion(\"motion_" + std::to_string(load) + "\")\n    " +
         call + "\n    save_motion(\"motion_" + std::to_string(save) + "\")\n";
}
std::string fenced(const std::string& code, const std::string& lang = "python") {
  return "```" + lang + "\n" + code + "```\n";
}
const std::string kLeftUp = "do_translate(\"left_hand\", \"up\", at_global_moment(\"middle_of_motion\"))";
const std::string kRightUp = "do_translate(\"right_hand\", \"up\", at_global_moment(\"middle_of_motion\"))";
std::string left_program() { return program(0, 1, kLeftUp); }

std::string json_program(const std::string& joint) {
  return R"({"reasoning":"raise the hand at mid-walk","kind":"program","message":null,"load":"motion_0",)"
         R"("save":"motion_1","ops":[{"op":"translate","joint":")" +
         joint + R"(","direction":"up","amount":null,"time":{"fn":"at_global_moment","moment":"middle_of_motion"}}]})";
}

Session walk() {
  auto m = read_bvh_file(test::mocap_file("cmu-cc/002_01.bvh"));
  EXPECT_TRUE(m.ok());
  auto s = Session::from_source(*m);
  EXPECT_TRUE(s.ok());
  return std::move(s).value();
}

llm::ChatOptions options(const ScriptedLlmServer& server) {
  llm::ChatOptions o;
  o.base_url = server.base_url();
  o.model = "test-model";
  o.request_timeout_seconds = 5;
  o.deadline_seconds = 10;
  o.initial_backoff_seconds = 0.05;
  return o;
}

std::string last_user(const std::string& request) {
  std::string out;
  const auto j = nlohmann::json::parse(request);  // kept: a range-for over parse(...).at() would dangle
  for (const auto& m : j.at("messages")) {
    if (m.at("role") == "user") out = m.at("content").get<std::string>();
  }
  return out;
}

enum class Outcome { kEdited, kNotUnderstood, kQuestion, kError };

struct Shape {
  const char* name;
  std::vector<ScriptedReply> replies;
  Outcome outcome;
  size_t requests;
  std::string says;       // in the error / refusal message, or in the edited motion's program
  std::string sent_back;  // in the last request's user message ("" when only one request)
};

ScriptedReply ok(const std::string& content) { return {200, chat_reply(content)}; }

std::vector<Shape> shapes() {
  const std::string left = "do_translate(\"left_hand\", \"up\"";
  return {
      {"python fenced", {ok(fenced(left_program()))}, Outcome::kEdited, 1, left, ""},
      {"python bare", {ok(left_program())}, Outcome::kEdited, 1, left, ""},
      {"python with prose around",
       {ok("Sure! Here it is:\n" + fenced(left_program()) + "Hope that helps.")},
       Outcome::kEdited,
       1,
       left,
       ""},
      {"json fenced", {ok(fenced(json_program("left_hand"), "json"))}, Outcome::kEdited, 1, left, ""},
      {"json bare", {ok(json_program("left_hand"))}, Outcome::kEdited, 1, left, ""},
      {"think with a draft",
       {ok("<think>First idea:\n" + fenced(program(0, 1, kRightUp)) + "No: they said left.</think>\n" +
           fenced(left_program()))},
       Outcome::kEdited,
       1,
       left,
       ""},
      {"think with its opening tag stripped",
       {ok("draft " + program(0, 1, kRightUp) + "</think>\n" + left_program())},
       Outcome::kEdited,
       1,
       left,
       ""},
      {"refusal in prose",
       {ok("I'm sorry, I can't map a moonwalk onto these functions.")},
       Outcome::kNotUnderstood,
       1,
       "I'm sorry, I can't map a moonwalk",
       ""},
      {"NOT_UNDERSTOOD line",
       {ok("NOT_UNDERSTOOD: there is no function for facial expressions")},
       Outcome::kNotUnderstood,
       1,
       "there is no function for facial expressions",
       ""},
      {"json not_understood",
       {ok(R"({"reasoning":"no op smiles","kind":"not_understood","message":"meo cannot )"
           R"(change a face","load":null,"save":null,"ops":[]})")},
       Outcome::kNotUnderstood,
       1,
       "meo cannot change a face",
       ""},
      {"json question",
       {ok(R"({"reasoning":"two hands","kind":"question","message":"Which hand, left or right?",)"
           R"("load":null,"save":null,"ops":[]})")},
       Outcome::kQuestion,
       1,
       "Which hand, left or right?",
       ""},
      {"question in prose",
       {ok("Do you mean the left hand or the right one?")},
       Outcome::kQuestion,
       1,
       "Do you mean the left hand",
       ""},
      {"two fences",
       {ok(fenced(program(0, 1, kRightUp)) + "or\n" + fenced(left_program())), ok(fenced(left_program()))},
       Outcome::kEdited,
       2,
       left,
       "2 programs"},
      {"two defs in one fence",
       {ok(fenced(program(0, 1, kRightUp) + "\n" + left_program())), ok(left_program())},
       Outcome::kEdited,
       2,
       left,
       "2 programs"},
      {"empty reply", {ok(""), ok(fenced(left_program()))}, Outcome::kEdited, 2, left, "the reply was empty"},
      {"content null with tool_calls",
       {{200, test::tool_call_reply("edit_motion", "{\"joint\":\"left_hand\"}")}, ok(fenced(left_program()))},
       Outcome::kEdited,
       2,
       left,
       "called a tool (edit_motion("},
      {"truncated reply",
       {{200, chat_reply(fenced(left_program()).substr(0, 50), "length")}, ok(fenced(left_program()))},
       Outcome::kEdited,
       2,
       left,
       "cut off at the token limit"},
      {"truncated three times",
       std::vector<ScriptedReply>(3, {200, chat_reply("```python\ndef edit():\n    load_mo", "length")}),
       Outcome::kError, 3, "truncated at its token limit", "cut off at the token limit"},
      {"wrong motion name",
       {ok(fenced(program(5, 1, kLeftUp))), ok(fenced(left_program()))},
       Outcome::kEdited,
       2,
       left,
       "the session has motion_0 to motion_0"},
      {"wrong joint name",
       {ok(fenced(program(0, 1, "do_translate(\"left_elbow\", \"up\", at_frame(10))"))), ok(fenced(left_program()))},
       Outcome::kEdited,
       2,
       left,
       "left_elbow cannot be translated"},
      {"a frame past the clip (found while running)",
       {ok(fenced(program(0, 1, "do_translate(\"left_hand\", \"up\", at_frame(5000))"))), ok(fenced(left_program()))},
       Outcome::kEdited,
       2,
       left,
       "5000"},
      {"an occurrence the clip lacks (found while running)",
       {ok(fenced(program(0, 1,
                          "do_rotate(\"left_knee\", \"flex\", when_joint(\"left_foot\", \"highest\", "
                          "occurrence=7))"))),
        ok(fenced(left_program()))},
       Outcome::kEdited,
       2,
       left,
       "occurrence"},
      {"prose with no program",
       {ok("Raising the left hand now."), ok(left_program())},
       Outcome::kEdited,
       2,
       left,
       "holds no program"},
      {"three bad replies", std::vector<ScriptedReply>(3, ok(fenced("def edit():\n    import os\n"))), Outcome::kError,
       3, "no valid program in 3 tries", "imports are not allowed"},
      {"429 then 503 with Retry-After",
       {{429, "{\"error\":{\"message\":\"slow down\"}}", 0, {{"Retry-After", "0"}}},
        {503, "busy", 0, {{"Retry-After", "0"}}},
        ok(fenced(left_program()))},
       Outcome::kEdited,
       3,
       left,
       ""},
  };
}

TEST(LlmReplay, ReplyShapes) {
  const auto all = shapes();
  EXPECT_GE(all.size(), 20u);
  for (const Shape& shape : all) {
    SCOPED_TRACE(shape.name);
    ScriptedLlmServer server(shape.replies);
    Session s = walk();
    llm::LlmTranslator t(options(server));
    auto r = s.edit("raise your left hand", t, "a person walks forward");
    EXPECT_EQ(server.requests().size(), shape.requests);
    if (shape.outcome == Outcome::kEdited) {
      ASSERT_TRUE(r.ok()) << r.status().message();
      ASSERT_EQ(s.motion_count(), 2);
      EXPECT_NE(s.entry(1).program.find(shape.says), std::string::npos) << s.entry(1).program;
      // One try per reply the model wrote (HTTP retries of 429 / 5xx are not tries).
      size_t written = 0;
      for (const ScriptedReply& reply : shape.replies) written += reply.status == 200 ? 1 : 0;
      EXPECT_EQ(r->translation.tries.size(), written);
    } else {
      ASSERT_FALSE(r.ok());
      EXPECT_EQ(s.motion_count(), 1) << "the session changed";
      const std::string& m = r.status().message();
      EXPECT_NE(m.find(shape.says), std::string::npos) << m;
      if (shape.outcome == Outcome::kNotUnderstood) {
        EXPECT_EQ(r.status().code(), StatusCode::kInvalidArgument) << m;
        EXPECT_NE(m.find("did not understand"), std::string::npos) << m;
      }
      if (shape.outcome == Outcome::kQuestion) {
        // A question of its own kind, the question itself as the message (for the user to answer).
        EXPECT_EQ(r.status().code(), StatusCode::kQuestion) << m;
        EXPECT_EQ(m.find("did not understand"), std::string::npos) << m;
      }
    }
    if (!shape.sent_back.empty()) {
      ASSERT_GE(server.requests().size(), 2u);
      const std::string back = last_user(server.requests().back());
      EXPECT_NE(back.find(shape.sent_back), std::string::npos) << back.substr(0, 400);
    }
  }
}

// An undo through the LLM is a move on the stack: the next motion is a copy of the one before the
// last edit, marked as an undo (Session::restore), not a refused "makes no edit".
TEST(LlmReplay, UndoAndRestoreAreMovesOnTheStack) {
  ScriptedLlmServer server({ok(fenced(left_program())),
                            ok(fenced("def edit():\n    # undo\n    load_motion(\"motion_0\")\n"
                                      "    save_motion(\"motion_2\")\n")),
                            ok(R"({"reasoning":"back to the raised hand","kind":"restore","message":null,)"
                               R"("load":"motion_1","save":"motion_3","ops":[]})")});
  Session s = walk();
  llm::LlmTranslator t(options(server));
  ASSERT_TRUE(s.edit("raise your left hand", t).ok());
  auto undo = s.edit("undo", t);
  ASSERT_TRUE(undo.ok()) << undo.status().message();
  ASSERT_EQ(s.motion_count(), 3);
  EXPECT_EQ(s.entry(2).loaded_from, 0);
  EXPECT_TRUE(s.entry(2).undo);
  EXPECT_EQ(s.entry(2).program, "");
  auto back = s.edit("go back to the raised hand", t);
  ASSERT_TRUE(back.ok()) << back.status().message();
  ASSERT_EQ(s.motion_count(), 4);
  EXPECT_EQ(s.entry(3).loaded_from, 1);
  EXPECT_FALSE(s.entry(3).undo);
  EXPECT_NE(s.entry(3).reading.find("back to the raised hand"), std::string::npos) << s.entry(3).reading;
  EXPECT_EQ(server.requests().size(), 3u);
  // The model's comments are its reading, and later requests carry them in the history.
  EXPECT_NE(s.entry(1).reading.find("reasoning in a comment"), std::string::npos) << s.entry(1).reading;
  EXPECT_NE(last_user(server.requests()[2]).find("#   read as: reasoning in a comment"), std::string::npos);
}

// A JSON "undo" that names no motion goes back to Session::undo_target(); with nothing to undo it is
// an error at once (the model cannot fix the stack), and the session is unchanged.
TEST(LlmReplay, UndoWithoutAMotion) {
  const std::string undo = R"({"reasoning":"undo","kind":"undo","message":null,"load":null,"save":null,"ops":[]})";
  ScriptedLlmServer server({ok(undo), ok(fenced(left_program())), ok(undo)});
  Session s = walk();
  llm::LlmTranslator t(options(server));
  auto none = s.edit("undo", t);
  ASSERT_FALSE(none.ok());
  EXPECT_NE(none.status().message().find("nothing left to undo"), std::string::npos) << none.status().message();
  EXPECT_EQ(s.motion_count(), 1);
  ASSERT_TRUE(s.edit("raise your left hand", t).ok());
  auto r = s.edit("undo", t);
  ASSERT_TRUE(r.ok()) << r.status().message();
  ASSERT_EQ(s.motion_count(), 3);
  EXPECT_EQ(s.entry(2).loaded_from, 0);
  EXPECT_TRUE(s.entry(2).undo);
  EXPECT_EQ(server.requests().size(), 3u);
}

// A server that refuses response_format (HTTP 400) gets plain fenced Python from then on.
TEST(LlmReplay, ResponseFormatRefusedFallsBackForTheTranslatorsLifetime) {
  ScriptedLlmServer server(
      {{400, R"({"error":{"message":"Unrecognized request argument supplied: response_format"}})"},
       ok(fenced(left_program())),
       ok(fenced(program(1, 2, "do_rotate(\"waist\", \"flex\", at_global_moment(\"entire_motion\"))")))});
  Session s = walk();
  llm::LlmTranslator t(options(server));
  EXPECT_TRUE(t.structured());
  auto r = s.edit("raise your left hand", t);
  ASSERT_TRUE(r.ok()) << r.status().message();
  EXPECT_FALSE(t.structured());
  ASSERT_TRUE(s.edit("lean forward", t).ok());
  const auto reqs = server.requests();
  ASSERT_EQ(reqs.size(), 3u);
  EXPECT_TRUE(nlohmann::json::parse(reqs[0]).contains("response_format"));
  EXPECT_FALSE(nlohmann::json::parse(reqs[1]).contains("response_format"));
  EXPECT_FALSE(nlohmann::json::parse(reqs[2]).contains("response_format")) << "the fallback is remembered";
  EXPECT_EQ(r->translation.tries.size(), 1u) << "the refused request is not one of the model's tries";
  // Another 400 is an error, not a fallback.
  ScriptedLlmServer other({{400, R"({"error":{"message":"model not found"}})"}});
  Session s2 = walk();
  llm::LlmTranslator t2(options(other));
  auto e = s2.edit("raise your left hand", t2);
  ASSERT_FALSE(e.ok());
  EXPECT_NE(e.status().message().find("model not found"), std::string::npos);
  EXPECT_TRUE(t2.structured());
  EXPECT_EQ(other.requests().size(), 1u);
}

TEST(LlmReplay, RetryAfterIsHonoured) {
  ScriptedLlmServer server(
      {{429, "{}", 0, {{"Retry-After", "1"}}}, {503, "busy", 0, {{"Retry-After", "1"}}}, ok(fenced(left_program()))});
  Session s = walk();
  llm::LlmTranslator t(options(server));
  const auto start = std::chrono::steady_clock::now();
  auto r = s.edit("raise your left hand", t);
  const double took = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  ASSERT_TRUE(r.ok()) << r.status().message();
  EXPECT_EQ(server.requests().size(), 3u);
  EXPECT_GE(took, 1.9) << "Retry-After: 1 twice";
}

// A revision after failed checks that is itself invalid gets its own tries.
TEST(LlmReplay, ARevisionGetsItsOwnTries) {
  ScriptedLlmServer server(
      {ok(fenced(program(0, 1,
                         "do_relative_translate(\"left_hand\", \"ground\", \"contact\", "
                         "at_global_moment(\"middle_of_motion\"), at_global_moment(\"end_of_motion\"))"))),
       ok(fenced(program(0, 1, "do_translate(\"left_hand\", \"down\", at_frame(5000))"))),
       ok(fenced(program(0, 1, "do_translate(\"left_hand\", \"down\", at_frame(80))")))});
  Session s = walk();
  llm::LlmTranslator t(options(server));
  auto r = s.edit("reach down to the floor with your left hand", t);
  ASSERT_TRUE(r.ok()) << r.status().message();
  EXPECT_EQ(server.requests().size(), 3u);
  EXPECT_NE(last_user(server.requests()[2]).find("5000"), std::string::npos);
  EXPECT_NE(s.entry(1).program.find("at_frame(80)"), std::string::npos) << s.entry(1).program;
}

}  // namespace
}  // namespace meo
