// The LLM translator's settings from any front end (docs/NATURAL_LANGUAGE.md, "The LLM
// translator"): the C ABI's option structs and the CLI's --llm-* options both become LlmSettings,
// and one function reads the environment, applies them, checks them and makes the translator, so the
// front ends cannot disagree about a setting.
#pragma once

#include <memory>
#include <optional>
#include <string>

#include "meo/core/session/translator.hpp"
#include "meo/core/status.hpp"
#include "meo/llm/chat_client.hpp"

namespace meo::llm {

// What a front end set. Each field left unset takes MEO_LLM_* from the environment (the LLM
// module's options_from_environment), then ChatOptions' default.
struct LlmSettings {
  std::optional<std::string> base_url, model, api_key, structured;
  std::optional<double> temperature;  // 0 is sent as 0
  std::optional<double> timeout_seconds, deadline_seconds;
  std::optional<int> max_tries, max_tokens;
  std::optional<long long> seed;
};

// How the front end names each setting in its messages: the C field names by default; the CLI's
// option names (--llm-url, ...) for the command line.
struct LlmSettingNames {
  const char* base_url = "llm_base_url";
  const char* model = "llm_model";
  const char* temperature = "llm_temperature";
  const char* timeout = "llm_timeout_seconds";
  const char* deadline = "llm_deadline_seconds";
  const char* tries = "llm_max_tries";
  const char* max_tokens = "llm_max_tokens";
  const char* seed = "llm_seed";
  const char* structured = "llm_structured";
};

// The chat options of `settings` over the environment, checked. kUnsupported when the LLM module is
// missing (its message); kInvalidArgument naming the setting by `names`: a temperature that is not a
// finite number >= 0, a timeout or deadline that is not a finite number > 0, fewer than 1 try or
// token, a negative seed, a structured word other than schema, grammar or none, an endpoint that is
// not an http:// or https:// URL, no endpoint or no model (each with the environment variable that
// could set it).
Expected<ChatOptions> llm_chat_options(const LlmSettings& settings, const LlmSettingNames& names = {});

// The LLM translator on `options` (from llm_chat_options), made by the LLM module.
Expected<std::unique_ptr<Translator>> make_llm_translator(ChatOptions options);

}  // namespace meo::llm
