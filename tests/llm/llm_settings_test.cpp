// The LLM translator's settings, one reading for the C ABI and the CLI (meo/llm/llm_settings.hpp):
// the environment under what the front end set, and each bad setting refused in the front end's
// own names.
#include "meo/llm/llm_settings.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>

#include "meo/llm/llm_module.hpp"

namespace meo::llm {
namespace {

void expect_refused(const LlmSettings& s, const LlmSettingNames& names, const std::string& fragment) {
  auto c = llm_chat_options(s, names);
  ASSERT_FALSE(c.ok()) << "accepted; expected a refusal naming " << fragment;
  EXPECT_EQ(c.status().code(), StatusCode::kInvalidArgument) << c.status().message();
  EXPECT_NE(c.status().message().find(fragment), std::string::npos) << c.status().message();
}

// Numbers and words are checked before the module is needed, in the names the caller gives.
TEST(LlmSettings, BadNumbersAndWordsAreRefusedByName) {
  LlmSettingNames cli;
  cli.temperature = "--llm-temperature";
  cli.tries = "--llm-tries";
  cli.structured = "--llm-structured";
  LlmSettings s;
  s.temperature = std::nan("");
  expect_refused(s, {}, "llm_temperature");
  expect_refused(s, cli, "--llm-temperature");
  s = {};
  s.timeout_seconds = -1;
  expect_refused(s, {}, "llm_timeout_seconds");
  s = {};
  s.deadline_seconds = INFINITY;
  expect_refused(s, {}, "llm_deadline_seconds");
  s = {};
  s.max_tries = 0;
  expect_refused(s, cli, "--llm-tries must be at least 1");
  s = {};
  s.max_tokens = -3;
  expect_refused(s, {}, "llm_max_tokens");
  s = {};
  s.seed = -1;
  expect_refused(s, {}, "llm_seed");
  s = {};
  s.structured = "json";
  expect_refused(s, cli, "--llm-structured must be schema, grammar or none");
}

// The environment under the settings: an unset setting takes MEO_LLM_*, a set one wins; no endpoint,
// a non-http endpoint and no model are refused naming the setting and its variable.
TEST(LlmSettings, TheEnvironmentUnderWhatTheFrontEndSet) {
  if (!llm_module().ok()) GTEST_SKIP() << "the LLM module is not built: " << llm_module().status().message();
  ::setenv("MEO_LLM_BASE_URL", "http://127.0.0.1:9/v1", 1);
  ::setenv("MEO_LLM_MODEL", "from-env", 1);
  ::setenv("MEO_LLM_TEMPERATURE", "0.7", 1);
  LlmSettings s;
  auto c = llm_chat_options(s);
  ASSERT_TRUE(c.ok()) << c.status().message();
  EXPECT_EQ(c->model, "from-env");
  ASSERT_TRUE(c->temperature.has_value());
  EXPECT_DOUBLE_EQ(*c->temperature, 0.7);
  s.model = "from-caller";
  s.temperature = 0.0;  // 0 is a temperature, sent as 0
  s.max_tries = 5;
  c = llm_chat_options(s);
  ASSERT_TRUE(c.ok()) << c.status().message();
  EXPECT_EQ(c->model, "from-caller");
  EXPECT_DOUBLE_EQ(*c->temperature, 0.0);
  EXPECT_EQ(c->max_tries, 5);
  s.base_url = "ftp://example.org/v1";
  expect_refused(s, {}, "llm_base_url must be an http:// or https:// URL");
  s.base_url = "ftp://user:secret@example.org/v1";  // the refusal names the scheme, never the rest
  auto shown = llm_chat_options(s);
  ASSERT_FALSE(shown.ok());
  EXPECT_NE(shown.status().message().find("\"ftp:\""), std::string::npos) << shown.status().message();
  EXPECT_EQ(shown.status().message().find("secret"), std::string::npos) << shown.status().message();
  ::setenv("MEO_LLM_BASE_URL", "file:///etc", 1);
  s.base_url.reset();
  expect_refused(s, {}, "(from MEO_LLM_BASE_URL)");
  ::unsetenv("MEO_LLM_BASE_URL");
  LlmSettingNames cli;
  cli.base_url = "--llm-url";
  cli.model = "--llm-model";
  expect_refused(s, cli, "no LLM endpoint: set --llm-url or MEO_LLM_BASE_URL");
  ::unsetenv("MEO_LLM_MODEL");
  s.base_url = "https://api.example.org/v1";
  s.model.reset();
  expect_refused(s, cli, "no LLM model: set --llm-model or MEO_LLM_MODEL");
  ::unsetenv("MEO_LLM_TEMPERATURE");
  // A good setting makes the module's translator.
  s.model = "m";
  auto made = make_llm_translator(*llm_chat_options(s));
  ASSERT_TRUE(made.ok()) << made.status().message();
  EXPECT_STREQ((*made)->name(), "llm");
}

}  // namespace
}  // namespace meo::llm
