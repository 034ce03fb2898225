// The LLM translator through the C ABI, against the loopback server: options, the log callback,
// cancellation, and an unknown translator name.
#include <gtest/gtest.h>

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

}  // namespace
