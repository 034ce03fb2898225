// The LLM translator through the C ABI, against the loopback server: options, the log callback,
// cancellation, and an unknown translator name.
#include <gtest/gtest.h>

#include <cstring>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "manifest.hpp"
#include "meo/meo.h"
#include "scripted_llm_server.hpp"

namespace {

void collect(int level, const char* message, void* user) {
  static_cast<std::vector<std::string>*>(user)->push_back(std::to_string(level) + " " + message);
}

int always_cancel(void*) { return 1; }

TEST(LlmCApi, EditThroughAnEndpoint) {
  meo::test::ScriptedLlmServer server(
      {{200, meo::test::chat_reply("```python\ndef edit():\n    load_motion(\"motion_0\")\n    do_rotate(\"head\", "
                                   "\"flex\", at_frame(10))\n    save_motion(\"motion_1\")\n```")}});
  meo_motion* walk = nullptr;
  ASSERT_EQ(meo_motion_load(&walk, meo::test::mocap_file("cmu-cc/002_01.bvh").c_str(), nullptr), MEO_OK);
  meo_session* s = nullptr;
  ASSERT_EQ(meo_session_create(&s, walk, nullptr), MEO_OK);
  std::vector<std::string> lines;
  meo_set_log_callback(collect, &lines);
  const std::string url = server.base_url();
  meo_edit_options o;
  ASSERT_EQ(meo_edit_options_init(&o, MEO_EDIT_OPTIONS_VERSION), MEO_OK);
  o.translator = "llm";
  o.llm_base_url = url.c_str();
  o.llm_model = "test-model";
  o.llm_api_key = "sk-capi-secret";
  int32_t index = -1;
  ASSERT_EQ(meo_session_edit_text(&index, s, "look down", "a person walks", &o), MEO_OK) << meo_last_error_message();
  EXPECT_EQ(index, 1);
  meo_set_log_callback(nullptr, nullptr);
  ASSERT_FALSE(lines.empty());
  EXPECT_NE(lines[0].find("asking test-model for a program (try 1 of 3)"), std::string::npos) << lines[0];
  for (const auto& l : lines) EXPECT_EQ(l.find("sk-capi-secret"), std::string::npos);
  char* report = nullptr;
  ASSERT_EQ(meo_session_report_json(&report, s, 1), MEO_OK);
  EXPECT_NE(std::string(report).find("try 1: a valid program"), std::string::npos) << report;
  meo_string_free(report);

  // Cancelled before the first byte: MEO_ERROR_CANCELLED (not UNSUPPORTED), nothing added.
  o.cancel = always_cancel;
  EXPECT_EQ(meo_session_edit_text(&index, s, "look up", nullptr, &o), MEO_ERROR_CANCELLED);
  EXPECT_NE(std::string(meo_last_error_message()).find("cancelled"), std::string::npos) << meo_last_error_message();
  o.translator = "oracle";
  EXPECT_EQ(meo_session_edit_text(&index, s, "look up", nullptr, &o), MEO_ERROR_INVALID_ARGUMENT);
  EXPECT_EQ(meo_session_motion_count(s), 2);
  meo_session_free(s);
  meo_motion_free(walk);
}

// A translator handle (meo_translator_create) as the session's default (session options version
// 3) and through edit options version 2; its cancel is MEO_ERROR_CANCELLED too.
TEST(LlmCApi, TranslatorHandle) {
  const std::string reply = meo::test::chat_reply(
      "def edit():\n    load_motion(\"motion_0\")\n    do_rotate(\"head\", \"flex\", at_frame(10))\n"
      "    save_motion(\"motion_1\")\n");
  meo::test::ScriptedLlmServer server({{200, reply}, {200, reply}});
  const std::string url = server.base_url();
  meo_translator_options to;
  ASSERT_EQ(meo_translator_options_init(&to, MEO_TRANSLATOR_OPTIONS_VERSION), MEO_OK);
  to.kind = "llm";
  to.llm_base_url = url.c_str();
  to.llm_model = "test-model";
  meo_translator* t = nullptr;
  ASSERT_EQ(meo_translator_create(&t, &to), MEO_OK) << meo_last_error_message();
  meo_motion* walk = nullptr;
  ASSERT_EQ(meo_motion_load(&walk, meo::test::mocap_file("cmu-cc/002_01.bvh").c_str(), nullptr), MEO_OK);
  meo_session_options so;
  ASSERT_EQ(meo_session_options_init(&so, MEO_SESSION_OPTIONS_VERSION), MEO_OK);
  so.infiller = "spline";
  so.translator = t;
  meo_session* s = nullptr;
  ASSERT_EQ(meo_session_create(&s, walk, &so), MEO_OK) << meo_last_error_message();
  int32_t index = -1;
  // No options: the session's default translator, the LLM (the rules do not know "nod forward").
  ASSERT_EQ(meo_session_edit_text(&index, s, "nod forward", nullptr, nullptr), MEO_OK) << meo_last_error_message();
  char* report = nullptr;
  ASSERT_EQ(meo_session_report_json(&report, s, index), MEO_OK);
  EXPECT_NE(std::string(report).find("try 1: a valid program"), std::string::npos) << report;
  meo_string_free(report);
  // The handle through edit options version 2, with a cancel: MEO_ERROR_CANCELLED, nothing added.
  meo_edit_options eo;
  ASSERT_EQ(meo_edit_options_init(&eo, MEO_EDIT_OPTIONS_VERSION), MEO_OK);
  eo.translator = nullptr;
  eo.translator_handle = t;
  eo.cancel = always_cancel;
  EXPECT_EQ(meo_session_edit_text(&index, s, "nod forward", nullptr, &eo), MEO_ERROR_CANCELLED);
  EXPECT_EQ(meo_session_motion_count(s), 2);
  meo_translator_free(t);
  meo_session_free(s);
  meo_motion_free(walk);
}

// A valid reply that saves motion_`save`.
std::string look_down(int save = 1) {
  return meo::test::chat_reply(
      "def edit():\n    load_motion(\"motion_0\")\n    do_rotate(\"head\", \"flex\", at_frame(10))\n"
      "    save_motion(\"motion_" +
      std::to_string(save) + "\")\n");
}

nlohmann::json body(const meo::test::ScriptedLlmServer& server, size_t i) {
  return nlohmann::json::parse(server.requests().at(i));
}

// meo_translator_options as version 1 declared it (an older caller's struct, shorter than today's).
struct TranslatorOptionsV1 {
  unsigned int version;
  const char *kind, *llm_base_url, *llm_model, *llm_api_key;
  double llm_temperature, llm_timeout_seconds, llm_deadline_seconds;
};
// meo_edit_options as version 2 declared it.
struct EditOptionsV2 {
  unsigned int version;
  const char *translator, *llm_base_url, *llm_model, *llm_api_key;
  double llm_temperature, llm_timeout_seconds, llm_deadline_seconds;
  meo_cancel_fn cancel;
  void* cancel_user_data;
  const meo_translator* translator_handle;
};

struct Clip {
  Clip() {
    EXPECT_EQ(meo_motion_load(&walk, meo::test::mocap_file("cmu-cc/002_01.bvh").c_str(), nullptr), MEO_OK);
    meo_session_options so;
    EXPECT_EQ(meo_session_options_init(&so, MEO_SESSION_OPTIONS_VERSION), MEO_OK);
    so.infiller = "spline";
    EXPECT_EQ(meo_session_create(&s, walk, &so), MEO_OK) << meo_last_error_message();
  }
  ~Clip() {
    meo_session_free(s);
    meo_motion_free(walk);
  }
  meo_motion* walk = nullptr;
  meo_session* s = nullptr;
};

// Translator options version 2: temperature 0 reaches the server as 0, with max_tokens, the seed,
// the grammar and the number of tries; a version 1 struct is still accepted, 0 then meaning 0.2.
TEST(LlmCApi, TranslatorSettingsReachTheServer) {
  const std::string bad = meo::test::chat_reply(
      "def edit():\n    load_motion(\"motion_0\")\n    do_rotate(\"left_wing\", "
      "\"flex\", at_frame(10))\n    save_motion(\"motion_1\")\n");
  meo::test::ScriptedLlmServer server({{200, look_down(1)}, {200, bad}, {200, look_down(2)}});
  const std::string url = server.base_url();
  Clip c;
  meo_translator_options to = MEO_TRANSLATOR_OPTIONS_INIT;
  to.kind = "llm";
  to.llm_base_url = url.c_str();
  to.llm_model = "m";
  to.llm_temperature = 0;
  to.llm_max_tokens = 333;
  to.llm_seed = 0;
  to.llm_max_tries = 1;
  to.llm_structured = "grammar";
  meo_translator* t = nullptr;
  ASSERT_EQ(meo_translator_create(&t, &to), MEO_OK) << meo_last_error_message();
  meo_edit_options eo = MEO_EDIT_OPTIONS_INIT;
  eo.translator_handle = t;
  int32_t index = -1;
  ASSERT_EQ(meo_session_edit_text(&index, c.s, "look down", nullptr, &eo), MEO_OK) << meo_last_error_message();
  auto b = body(server, 0);
  EXPECT_EQ(b["temperature"].get<double>(), 0.0);
  EXPECT_EQ(b["max_tokens"], 333);
  EXPECT_EQ(b["seed"], 0);
  ASSERT_TRUE(b.contains("grammar"));
  EXPECT_FALSE(b.contains("response_format"));
  // One try: the invalid program is not sent back for a second.
  EXPECT_EQ(meo_session_edit_text(&index, c.s, "look down", nullptr, &eo), MEO_ERROR_INVALID_ARGUMENT);
  EXPECT_NE(std::string(meo_last_error_message()).find("in 1 try"), std::string::npos) << meo_last_error_message();
  EXPECT_EQ(server.requests().size(), 2u);
  meo_translator_free(t);

  // An older caller's version 1 struct: read only as far as it goes; its 0 is the default 0.2.
  TranslatorOptionsV1 v1 = {1, "llm", url.c_str(), "m", nullptr, 0.0, 0.0, 0.0};
  ASSERT_EQ(meo_translator_create(&t, reinterpret_cast<const meo_translator_options*>(&v1)), MEO_OK)
      << meo_last_error_message();
  eo.translator_handle = t;
  ASSERT_EQ(meo_session_edit_text(&index, c.s, "look down", nullptr, &eo), MEO_OK) << meo_last_error_message();
  b = body(server, 2);
  EXPECT_EQ(b["temperature"].get<double>(), 0.2);
  EXPECT_FALSE(b.contains("seed"));
  EXPECT_EQ(b["response_format"]["type"], "json_schema");
  meo_translator_free(t);

  to.llm_structured = "xml";
  EXPECT_EQ(meo_translator_create(&t, &to), MEO_ERROR_INVALID_ARGUMENT);
  EXPECT_NE(std::string(meo_last_error_message()).find("llm_structured"), std::string::npos);
  to.llm_structured = nullptr;
  to.llm_max_tries = -2;
  EXPECT_EQ(meo_translator_create(&t, &to), MEO_ERROR_INVALID_ARGUMENT);
  EXPECT_NE(std::string(meo_last_error_message()).find("llm_max_tries"), std::string::npos);
  to.version = 3;
  EXPECT_EQ(meo_translator_create(&t, &to), MEO_ERROR_UNSUPPORTED);
  EXPECT_EQ(meo_translator_options_init(&to, 1), MEO_OK);
  EXPECT_EQ(meo_translator_options_init(&to, 3), MEO_ERROR_UNSUPPORTED);
}

// Edit options version 3 send temperature 0 as 0 and the seed; version 2 structs are still read.
TEST(LlmCApi, EditSettingsReachTheServer) {
  meo::test::ScriptedLlmServer server({{200, look_down(1)}, {200, look_down(2)}});
  const std::string url = server.base_url();
  Clip c;
  meo_edit_options eo;
  ASSERT_EQ(meo_edit_options_init(&eo, MEO_EDIT_OPTIONS_VERSION), MEO_OK);
  eo.translator = "llm";
  eo.llm_base_url = url.c_str();
  eo.llm_model = "m";
  eo.llm_temperature = 0;
  eo.llm_seed = 42;
  int32_t index = -1;
  ASSERT_EQ(meo_session_edit_text(&index, c.s, "look down", nullptr, &eo), MEO_OK) << meo_last_error_message();
  auto b = body(server, 0);
  EXPECT_EQ(b["temperature"].get<double>(), 0.0);
  EXPECT_EQ(b["seed"], 42);
  EditOptionsV2 v2 = {2, "llm", url.c_str(), "m", nullptr, 0.0, 0.0, 0.0, nullptr, nullptr, nullptr};
  ASSERT_EQ(meo_session_edit_text(&index, c.s, "look down", nullptr, reinterpret_cast<const meo_edit_options*>(&v2)),
            MEO_OK)
      << meo_last_error_message();
  b = body(server, 1);
  EXPECT_EQ(b["temperature"].get<double>(), 0.2);
  EXPECT_FALSE(b.contains("seed"));
  EXPECT_EQ(meo_session_motion_count(c.s), 3);
}

int never_cancel(void*) { return 0; }

// Options set up only to add a cancel callback keep the session's default translator: the INIT
// value of `translator` is NULL, not "rules".
TEST(LlmCApi, CancelOnlyOptionsKeepTheSessionsTranslator) {
  meo::test::ScriptedLlmServer server({{200, look_down(1)}});
  const std::string url = server.base_url();
  meo_translator_options to = MEO_TRANSLATOR_OPTIONS_INIT;
  to.kind = "llm";
  to.llm_base_url = url.c_str();
  to.llm_model = "m";
  meo_translator* t = nullptr;
  ASSERT_EQ(meo_translator_create(&t, &to), MEO_OK) << meo_last_error_message();
  meo_motion* walk = nullptr;
  ASSERT_EQ(meo_motion_load(&walk, meo::test::mocap_file("cmu-cc/002_01.bvh").c_str(), nullptr), MEO_OK);
  meo_session_options so = MEO_SESSION_OPTIONS_INIT;
  so.infiller = "spline";
  so.translator = t;
  meo_session* s = nullptr;
  ASSERT_EQ(meo_session_create(&s, walk, &so), MEO_OK) << meo_last_error_message();
  meo_edit_options eo = MEO_EDIT_OPTIONS_INIT;
  EXPECT_EQ(eo.translator, nullptr);
  eo.cancel = never_cancel;
  int32_t index = -1;
  // "look down" through the session's LLM (the rule translator would not ask the server).
  ASSERT_EQ(meo_session_edit_text(&index, s, "look down", nullptr, &eo), MEO_OK) << meo_last_error_message();
  EXPECT_EQ(server.requests().size(), 1u);
  meo_edit_options inited;
  ASSERT_EQ(meo_edit_options_init(&inited, MEO_EDIT_OPTIONS_VERSION), MEO_OK);
  EXPECT_EQ(inited.translator, nullptr);
  EXPECT_LT(inited.llm_temperature, 0);
  EXPECT_LT(inited.llm_seed, 0);
  meo_translator_free(t);
  meo_session_free(s);
  meo_motion_free(walk);
}

// A question from the model is MEO_QUESTION with the question as the message; nothing is added.
TEST(LlmCApi, AQuestionIsItsOwnStatus) {
  meo::test::ScriptedLlmServer server(
      {{200, meo::test::chat_reply(R"({"reasoning":"two hands","kind":"question","message":"Which hand, left or )"
                                   R"(right?","load":null,"save":null,"ops":[]})")}});
  const std::string url = server.base_url();
  Clip c;
  meo_edit_options eo = MEO_EDIT_OPTIONS_INIT;
  eo.translator = "llm";
  eo.llm_base_url = url.c_str();
  eo.llm_model = "m";
  int32_t index = -1;
  EXPECT_EQ(meo_session_edit_text(&index, c.s, "raise a hand", nullptr, &eo), MEO_QUESTION);
  EXPECT_EQ(std::string(meo_last_error_message()), "Which hand, left or right?");
  EXPECT_STREQ(meo_status_name(MEO_QUESTION), "MEO_QUESTION");
  EXPECT_EQ(index, -1);
  EXPECT_EQ(meo_session_motion_count(c.s), 1);
  EXPECT_EQ(server.requests().size(), 1u);
}

// Callers of the older versions get what those versions gave: their own init defaults, and a
// question as the invalid-argument status they knew, the question in the message.
TEST(LlmCApi, OlderVersionsKeepTheirDefaultsAndStatuses) {
  EditOptionsV2 v2;
  std::memset(&v2, 0x5a, sizeof v2);
  ASSERT_EQ(meo_edit_options_init(reinterpret_cast<meo_edit_options*>(&v2), 2), MEO_OK);
  EXPECT_EQ(v2.version, 2u);
  ASSERT_NE(v2.translator, nullptr);
  EXPECT_STREQ(v2.translator, "rules");
  EXPECT_EQ(v2.llm_temperature, 0.2);
  EXPECT_EQ(v2.llm_timeout_seconds, 60.0);
  EXPECT_EQ(v2.llm_deadline_seconds, 180.0);
  meo_translator_options to;
  ASSERT_EQ(meo_translator_options_init(&to, 1), MEO_OK);
  EXPECT_EQ(to.llm_temperature, 0.2);
  EXPECT_EQ(to.llm_timeout_seconds, 60.0);

  meo::test::ScriptedLlmServer server(
      {{200, meo::test::chat_reply(R"({"reasoning":"two hands","kind":"question","message":"Which hand, left or )"
                                   R"(right?","load":null,"save":null,"ops":[]})")}});
  const std::string url = server.base_url();
  Clip c;
  v2.translator = "llm";
  v2.llm_base_url = url.c_str();
  v2.llm_model = "m";
  int32_t index = -1;
  EXPECT_EQ(meo_session_edit_text(&index, c.s, "raise a hand", nullptr, reinterpret_cast<const meo_edit_options*>(&v2)),
            MEO_ERROR_INVALID_ARGUMENT);
  EXPECT_EQ(std::string(meo_last_error_message()), "Which hand, left or right?");
  EXPECT_EQ(meo_session_motion_count(c.s), 1);
}

}  // namespace

// One core in the process: a limit set through libmeo applies inside the LLM module's program
// parser, which reads the model's reply (docs/ARCHITECTURE.md, "Modules"). With a private copy of the
// core the module kept the default (1 MiB) and ran a 120-byte program past a 100-byte limit.
TEST(LlmCApi, ALimitSetThroughTheLibraryAppliesInTheModulesParser) {
  const std::string reply = look_down(1);
  meo::test::ScriptedLlmServer server({{200, reply}, {200, reply}, {200, reply}});
  const std::string url = server.base_url();
  meo_motion* walk = nullptr;
  ASSERT_EQ(meo_motion_load(&walk, meo::test::mocap_file("cmu-cc/002_01.bvh").c_str(), nullptr), MEO_OK);
  meo_session* s = nullptr;
  ASSERT_EQ(meo_session_create(&s, walk, nullptr), MEO_OK);
  double before = 0;
  ASSERT_EQ(meo_limit_get(&before, "program_bytes"), MEO_OK);
  ASSERT_EQ(meo_limit_set("program_bytes", 100), MEO_OK);
  meo_edit_options o;
  ASSERT_EQ(meo_edit_options_init(&o, MEO_EDIT_OPTIONS_VERSION), MEO_OK);
  o.translator = "llm";
  o.llm_base_url = url.c_str();
  o.llm_model = "test-model";
  int32_t index = -1;
  const meo_status st = meo_session_edit_text(&index, s, "look down", nullptr, &o);
  const std::string message = meo_last_error_message();
  ASSERT_EQ(meo_limit_set("program_bytes", before), MEO_OK);
  EXPECT_NE(st, MEO_OK);
  EXPECT_NE(message.find("program_bytes"), std::string::npos) << message;
  EXPECT_EQ(meo_session_motion_count(s), 1);
  // The module's parser refused the first reply and sent its words back with the second request.
  ASSERT_GE(server.requests().size(), 2u);
  EXPECT_NE(server.requests()[1].find("program_bytes"), std::string::npos) << server.requests()[1];
  // The same reply with the limit back: the module runs it.
  meo::test::ScriptedLlmServer again({{200, reply}});
  const std::string url2 = again.base_url();
  o.llm_base_url = url2.c_str();
  ASSERT_EQ(meo_session_edit_text(&index, s, "look down", nullptr, &o), MEO_OK) << meo_last_error_message();
  meo_session_free(s);
  meo_motion_free(walk);
}
