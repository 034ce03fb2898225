// The LLM path against a loopback OpenAI-compatible server that replays scripted replies: valid
// programs, invalid ones (the error goes back to the model), prose around a fence, 429 and 5xx with
// retries, timeouts, broken and huge bodies, and the fidelity feedback. Each test checks what the
// client sent as well as the outcome, and that no failure changes the session.
#include "meo/llm/llm_translator.hpp"

#include <gtest/gtest.h>

#include <cstdio>
#include <nlohmann/json.hpp>
#include <set>

#include "manifest.hpp"
#include "meo/core/bvh/bvh_reader.hpp"
#include "meo/core/program/parser.hpp"
#include "meo/core/session/session.hpp"
#include "meo/llm/prompt.hpp"
#include "scripted_llm_server.hpp"

namespace meo {
namespace {

using test::chat_reply;
using test::ScriptedLlmServer;
using test::ScriptedReply;

const char* kKey = "sk-test-never-print-me";

std::string program(int load, int save, const std::string& call) {
  return "def edit():\n    load_motion(\"motion_" + std::to_string(load) + "\")\n    " + call +
         "\n    save_motion(\"motion_" + std::to_string(save) + "\")\n";
}

std::string fenced(const std::string& code) { return "```python\n" + code + "```\n"; }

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
  o.api_key = kKey;
  o.request_timeout_seconds = 5;
  o.deadline_seconds = 10;
  o.initial_backoff_seconds = 0.05;
  return o;
}

// The last user message of a recorded request.
std::string last_user(const std::string& request) {
  const auto j = nlohmann::json::parse(request);
  std::string out;
  for (const auto& m : j.at("messages")) {
    if (m.at("role") == "user") out = m.at("content").get<std::string>();
  }
  return out;
}

void expect_unchanged(const Session& s, int count) { EXPECT_EQ(s.motion_count(), count); }

// Every request carries the API stubs, the instruction and the name to save.
void expect_prompt(const std::vector<std::string>& requests, const std::string& instruction) {
  ASSERT_FALSE(requests.empty());
  for (const auto& r : requests) {
    const std::string u = nlohmann::json::parse(r).at("messages").at(1).at("content").get<std::string>();
    EXPECT_NE(u.find("def do_change_speed(speed, start_time"), std::string::npos);
    // Repeated moments (docs/MEO_LANGUAGE.md): the stub and the phrase notes name occurrence=.
    EXPECT_NE(u.find("def when_joint(joint, moment, is_verb=False, occurrence=None)"), std::string::npos);
    EXPECT_NE(u.find("\"the second kick\" = occurrence=2"), std::string::npos);
    EXPECT_NE(u.find("# Instruction: \"" + instruction + "\""), std::string::npos) << u.substr(u.size() - 300);
    EXPECT_NE(u.find("save the result as \"motion_1\""), std::string::npos);
  }
}

TEST(LlmTranslator, AValidProgramAndWhatWasSent) {
  const std::string raise =
      program(0, 1, "do_translate(\"left_hand\", \"up\", at_global_moment(\"middle_of_motion\"))");
  const std::string lean = program(1, 2, "do_rotate(\"waist\", \"flex\", at_global_moment(\"entire_motion\"))");
  ScriptedLlmServer server({{200, chat_reply(fenced(raise))}, {200, chat_reply(fenced(lean))}});
  Session s = walk();
  llm::LlmTranslator t(options(server));
  auto r = s.edit("raise your left hand", t, "a person walks forward");
  ASSERT_TRUE(r.ok()) << r.status().message();
  EXPECT_EQ(s.motion_count(), 2);
  EXPECT_EQ(r->translation.tries, std::vector<std::string>{"try 1: a valid program"});
  auto r2 = s.edit("now lean forward", t, "a person walks forward");
  ASSERT_TRUE(r2.ok()) << r2.status().message();
  const auto reqs = server.requests();
  ASSERT_EQ(reqs.size(), 2u);
  const auto body = nlohmann::json::parse(reqs[0]);
  EXPECT_EQ(body.at("model"), "test-model");
  const std::string first = last_user(reqs[0]);
  EXPECT_NE(first.find("def do_relative_translate(joint, target, direction"), std::string::npos) << "the API stubs";
  EXPECT_NE(first.find("ROTATING_JOINTS = [\"waist\""), std::string::npos) << "the allowed words";
  EXPECT_NE(first.find("# Instruction: \"raise your left hand\""), std::string::npos);
  EXPECT_NE(first.find("# Motion context: a person walks forward"), std::string::npos);
  EXPECT_NE(first.find("save the result as \"motion_1\""), std::string::npos);
  // The motion itself is summarised: extrema and foot contacts of the latest motion.
  EXPECT_NE(first.find("#   left_foot: highest"), std::string::npos);
  EXPECT_NE(first.find("#   right_foot on the ground: frames 0-"), std::string::npos);
  // The second request carries the history: the first instruction and its program.
  const std::string second = last_user(reqs[1]);
  EXPECT_NE(second.find("motion_1 was made from motion_0 by \"raise your left hand\""), std::string::npos);
  EXPECT_NE(second.find("do_translate(\"left_hand\", \"up\""), std::string::npos);
  EXPECT_NE(second.find("save the result as \"motion_2\""), std::string::npos);
  for (const auto& a : server.authorization_headers()) EXPECT_EQ(a, std::string("Bearer ") + kKey);
}

TEST(LlmTranslator, AnInvalidProgramIsSentBackWithItsError) {
  ScriptedLlmServer server(
      {{200, chat_reply(fenced(program(0, 1, "do_translate(\"right_elbow\", \"up\", at_frame(10))")))},
       {200, chat_reply(fenced(program(0, 1, "do_translate(\"right_hand\", \"up\", at_frame(10))")))}});
  Session s = walk();
  llm::LlmTranslator t(options(server));
  auto r = s.edit("raise your right arm", t);
  ASSERT_TRUE(r.ok()) << r.status().message();
  const auto reqs = server.requests();
  ASSERT_EQ(reqs.size(), 2u);
  const std::string fix = last_user(reqs[1]);
  EXPECT_NE(fix.find("right_elbow cannot be translated; joints that translate are"), std::string::npos) << fix;
  // The rejected reply is part of the conversation the model sees.
  EXPECT_NE(reqs[1].find("right_elbow"), std::string::npos);
  ASSERT_EQ(r->translation.tries.size(), 2u);
  EXPECT_NE(r->translation.tries[0].find("try 1: line 3"), std::string::npos) << r->translation.tries[0];
}

TEST(LlmTranslator, ThreeInvalidProgramsFailClearly) {
  const std::string bad = chat_reply(fenced("def edit():\n    import os\n"));
  ScriptedLlmServer server({{200, bad}, {200, bad}, {200, bad}, {200, bad}});
  Session s = walk();
  llm::LlmTranslator t(options(server));
  auto r = s.edit("do something", t);
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.status().message().find("no valid program in 3 tries"), std::string::npos) << r.status().message();
  EXPECT_NE(r.status().message().find("imports are not allowed"), std::string::npos);
  EXPECT_EQ(server.requests().size(), 3u);
  expect_prompt(server.requests(), "do something");
  // Each retry carries the previous error.
  EXPECT_NE(last_user(server.requests()[2]).find("imports are not allowed"), std::string::npos);
  expect_unchanged(s, 1);
}

TEST(LlmTranslator, ProseAroundTheFence) {
  ScriptedLlmServer server(
      {{200, chat_reply("Sure. The kick is on the right, so:\n\n" +
                        fenced(program(0, 1, "do_rotate(\"right_knee\", \"flex\", at_frame(20))")) +
                        "\nThis bends the knee at frame 20. Let me know!")}});
  Session s = walk();
  llm::LlmTranslator t(options(server));
  auto r = s.edit("bend the right knee at frame 20", t);
  ASSERT_TRUE(r.ok()) << r.status().message();
  EXPECT_EQ(r->ops[0].first, 20);
  expect_prompt(server.requests(), "bend the right knee at frame 20");
}

TEST(LlmTranslator, RetriesOn429And5xx) {
  ScriptedLlmServer server({{429, "{\"error\":{\"message\":\"slow down\"}}", 0, {{"Retry-After", "0"}}},
                            {503, "busy"},
                            {200, chat_reply(fenced(program(0, 1, "do_rotate(\"head\", \"flex\", at_frame(5))")))}});
  Session s = walk();
  llm::LlmTranslator t(options(server));
  auto r = s.edit("look down", t);
  ASSERT_TRUE(r.ok()) << r.status().message();
  EXPECT_EQ(server.requests().size(), 3u);
  expect_prompt(server.requests(), "look down");
  // A retried request is the same request.
  EXPECT_EQ(server.requests()[0], server.requests()[2]);
}

TEST(LlmTranslator, ServerErrorsUntilTheDeadline) {
  std::vector<ScriptedReply> errors(50, {500, "{\"error\":{\"message\":\"down\"}}"});
  ScriptedLlmServer server(errors);
  Session s = walk();
  auto o = options(server);
  o.deadline_seconds = 1.0;
  o.max_attempts = 50;
  o.initial_backoff_seconds = 0.1;
  llm::LlmTranslator t(o);
  auto r = s.edit("look down", t);
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.status().message().find("HTTP 500"), std::string::npos) << r.status().message();
  EXPECT_NE(r.status().message().find("gave no usable reply"), std::string::npos);
  EXPECT_EQ(r.status().message().find(kKey), std::string::npos) << "the key leaked";
  EXPECT_GE(server.requests().size(), 2u);
  EXPECT_LT(server.requests().size(), 20u);
  expect_prompt(server.requests(), "look down");
  expect_unchanged(s, 1);
}

TEST(LlmTranslator, AReplyThatNeverArrives) {
  ScriptedLlmServer server({{200, chat_reply("late"), 2.0}});
  Session s = walk();
  auto o = options(server);
  o.request_timeout_seconds = 0.3;
  o.max_attempts = 1;
  llm::LlmTranslator t(o);
  auto r = s.edit("look down", t);
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.status().message().find("no reply within the timeout"), std::string::npos) << r.status().message();
  expect_prompt(server.requests(), "look down");
  expect_unchanged(s, 1);
}

TEST(LlmTranslator, BrokenAndHugeBodies) {
  const std::string truncated =
      chat_reply(fenced(program(0, 1, "do_rotate(\"head\", \"flex\", at_frame(5))"))).substr(0, 40);
  ScriptedLlmServer server({{200, truncated},
                            {200, "<html>not json</html>"},
                            {200, "{\"choices\":[]}"},
                            {200, chat_reply(std::string(5 << 20, 'x'))}});
  Session s = walk();
  for (const char* expect :
       {"not a chat completion", "not a chat completion", "not a chat completion", "larger than"}) {
    llm::LlmTranslator t(options(server));
    auto r = s.edit("look down", t);
    ASSERT_FALSE(r.ok()) << expect;
    EXPECT_NE(r.status().message().find(expect), std::string::npos) << r.status().message();
    EXPECT_EQ(r.status().message().find(kKey), std::string::npos);
  }
  EXPECT_EQ(server.requests().size(), 4u);
  expect_prompt(server.requests(), "look down");
  expect_unchanged(s, 1);
}

TEST(LlmTranslator, FailedChecksAreToldToTheModelOnce) {
  // The first program puts a walking character's hand on the ground for the second half, which the
  // upright walk cannot reach (docs/NATURAL_LANGUAGE.md, "Measured"); the model then corrects it.
  ScriptedLlmServer server(
      {{200,
        chat_reply(fenced(program(0, 1,
                                  "do_relative_translate(\"left_hand\", \"ground\", \"contact\", "
                                  "at_global_moment(\"middle_of_motion\"), at_global_moment(\"end_of_motion\"))")))},
       {200, chat_reply(fenced(program(0, 1, "do_translate(\"left_hand\", \"down\", at_frame(80))")))}});
  Session s = walk();
  llm::LlmTranslator t(options(server));
  auto r = s.edit("reach down to the floor with your left hand", t);
  ASSERT_TRUE(r.ok()) << r.status().message();
  const auto reqs = server.requests();
  ASSERT_EQ(reqs.size(), 2u);
  EXPECT_NE(last_user(reqs[1]).find("These checks of the intended change failed"), std::string::npos);
  EXPECT_NE(last_user(reqs[1]).find("do_relative_translate(\"left_hand\", \"ground\", \"contact\""), std::string::npos);
  expect_prompt(reqs, "reach down to the floor with your left hand");
  EXPECT_EQ(r->fidelity_passed, r->fidelity_total);
  EXPECT_NE(s.entry(1).program.find("do_translate(\"left_hand\", \"down\""), std::string::npos);
  EXPECT_EQ(r->translation.tries.size(), 2u);
  EXPECT_EQ(s.motion_count(), 2);
}

TEST(LlmTranslator, MissingConfigurationIsAClearError) {
  Session s = walk();
  llm::LlmTranslator t(llm::ChatOptions{});
  auto r = s.edit("look down", t);
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.status().message().find("MEO_LLM_BASE_URL"), std::string::npos);
}

// The examples are valid programs, each reasoned in the same template (the motion and the edit,
// the joints, the timing, whether it is a verb), and together they use every operator, every time
// function, is_verb and each kind of occurrence (docs/NATURAL_LANGUAGE.md, "The LLM translator").
TEST(LlmPrompt, TheExamplesAreValidPrograms) {
  const std::string ex = llm::examples();
  size_t pos = 0;
  int count = 0;
  std::set<program::OpKind> ops;
  std::set<program::TimeFn> fns;
  std::set<std::string> occurrences;
  bool verb = false;
  const auto note_time = [&](const program::TimeExpr& t) {
    fns.insert(t.fn);
    verb = verb || t.is_verb;
    if (!t.occurrence.empty())
      occurrences.insert(t.occurrence == "all" || t.occurrence == "playhead" ? t.occurrence : "N");
  };
  while ((pos = ex.find("def edit():", pos)) != std::string::npos) {
    size_t end = ex.find("\n\n", pos);
    const std::string block = ex.substr(pos, end == std::string::npos ? std::string::npos : end - pos);
    auto p = program::parse_program(block);
    EXPECT_TRUE(p.ok()) << block << "\n" << p.status().message();
    for (const char* part : {"# motion and edit: ", "joints: ", "timing: ", "verb: "}) {
      EXPECT_NE(block.find(part), std::string::npos) << part << " is missing from\n" << block;
    }
    if (p.ok()) {
      for (const program::Op& op : p->ops) {
        ops.insert(op.kind);
        note_time(op.time);
        if (op.end) note_time(*op.end);
      }
    }
    ++count;
    pos += 10;
  }
  EXPECT_GE(count, 10);
  EXPECT_EQ(ops.size(), 5u) << "an operator has no example";
  EXPECT_EQ(fns.size(), 7u) << "a time function has no example";
  EXPECT_TRUE(verb) << "no example with is_verb=True";
  EXPECT_EQ(occurrences, (std::set<std::string>{"N", "all", "playhead"}));
}

// A long session is summarised, not carried whole: the latest edits keep their programs, older ones
// a line each, the oldest one line in all, so the prompt stops growing with the session.
TEST(LlmPrompt, LongHistoriesAreSummarised) {
  Session s = walk();
  const std::string first =
      "def edit():\n    load_motion(\"motion_0\")\n    do_rotate(\"head\", \"flex\", at_frame(10))\n"
      "    save_motion(\"motion_1\")\n";
  ASSERT_TRUE(s.run(first, "look down at frame 10").ok());
  for (int i = 0; i < 30; ++i) ASSERT_TRUE(s.restore(i % 2, "step " + std::to_string(i)).ok());
  const std::string last =
      "def edit():\n    load_motion(\"motion_0\")\n    do_translate(\"right_hand\", \"up\", "
      "at_global_moment(\"middle_of_motion\"))\n    save_motion(\"motion_32\")\n";
  ASSERT_TRUE(s.run(last, "raise the right hand").ok());
  const std::string h1 = llm::session_history(s);
  EXPECT_NE(h1.find(s.entry(32).program), std::string::npos) << h1;   // the latest, in full
  EXPECT_EQ(h1.find("do_rotate(\"head\""), std::string::npos) << h1;  // motion_1's program is summarised
  EXPECT_NE(h1.find("# motion_1 to motion_"), std::string::npos) << h1;
  EXPECT_NE(h1.find("\"look down at frame 10\""), std::string::npos) << h1;  // its instruction stays
  EXPECT_NE(h1.find("# motion_31 was made from motion_1 by \"step 29\""), std::string::npos) << h1;
  for (int i = 0; i < 40; ++i) ASSERT_TRUE(s.restore(0, "again " + std::to_string(i)).ok());
  const std::string h2 = llm::session_history(s);
  // 40 more edits add at most the summary line's cap (and a few digits), not 40 entries.
  EXPECT_LE(h2.size(), h1.size() + 450) << h1.size() << " -> " << h2.size();
  const auto messages = llm::build_prompt(s, "raise your left hand", "");
  EXPECT_NE(messages.back().content.find(h2), std::string::npos);
  // A short session is carried whole.
  Session fresh = walk();
  ASSERT_TRUE(fresh.run(first, "look down at frame 10").ok());
  EXPECT_NE(llm::session_history(fresh).find(fresh.entry(1).program), std::string::npos);
  EXPECT_EQ(llm::session_history(fresh).find("summarised"), std::string::npos);
}

// True when `s` is valid UTF-8 (every lead byte followed by its continuation bytes).
bool valid_utf8(const std::string& s) {
  for (size_t i = 0; i < s.size();) {
    const unsigned char c = static_cast<unsigned char>(s[i]);
    const size_t n = c < 0x80 ? 1 : (c >> 5) == 0x6 ? 2 : (c >> 4) == 0xE ? 3 : (c >> 3) == 0x1E ? 4 : 0;
    if (n == 0 || i + n > s.size()) return false;
    for (size_t k = 1; k < n; ++k) {
      if ((static_cast<unsigned char>(s[i + k]) & 0xC0) != 0x80) return false;
    }
    i += n;
  }
  return true;
}

// Instructions in a script of 3-byte characters, long and many: the history's cuts (300 bytes per
// instruction, 400 for the summary line) never split a character, so the request stays valid JSON.
TEST(LlmPrompt, CutsInTheHistoryKeepUtf8Whole) {
  Session s = walk();
  std::string long_note;
  for (int i = 0; i < 130; ++i) long_note += "\xe8\x85\xb3";  // U+8173, three bytes each: 390 bytes
  for (int i = 0; i < 30; ++i) ASSERT_TRUE(s.restore(0, long_note.substr(0, 3 * (1 + i % 130)) + "x" + long_note).ok());
  const std::string h = llm::session_history(s);
  EXPECT_NE(h.find("summarised"), std::string::npos) << h;
  EXPECT_TRUE(valid_utf8(h)) << h;
  for (const auto& m : llm::build_prompt(s, long_note, long_note)) EXPECT_TRUE(valid_utf8(m.content));
}

// The whole prompt for an instruction on a real clip stays a reasonable size (characters / 4 is
// about the tokens of English and code); printed so docs/NATURAL_LANGUAGE.md can quote it.
TEST(LlmPrompt, ThePromptStaysSmall) {
  Session s = walk();
  const auto messages = llm::build_prompt(s, "raise your left hand", "a person walks forward");
  size_t chars = 0;
  for (const auto& m : messages) chars += m.content.size();
  std::printf("prompt: %zu characters (~%zu tokens), of which examples %zu\n", chars, chars / 4,
              llm::examples().size());
  EXPECT_LT(chars, 40000u);
}

}  // namespace
}  // namespace meo
