#include "meo/llm/llm_settings.hpp"

#include <cmath>

#include "meo/llm/llm_module.hpp"

namespace meo::llm {
namespace {

std::string number_text(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

// The numbers in range: "" when they are, else the problem.
std::string number_problem(const LlmSettings& s, const LlmSettingNames& n) {
  if (s.temperature && !(std::isfinite(*s.temperature) && *s.temperature >= 0)) {
    return std::string(n.temperature) + " must be a finite number of at least 0, got " + number_text(*s.temperature);
  }
  for (const auto& [name, v] : {std::pair{n.timeout, s.timeout_seconds}, std::pair{n.deadline, s.deadline_seconds}}) {
    if (v && !(std::isfinite(*v) && *v > 0)) {
      return std::string(name) + " must be a finite number of seconds above 0, got " + number_text(*v);
    }
  }
  if (s.max_tries && *s.max_tries < 1)
    return std::string(n.tries) + " must be at least 1, got " + std::to_string(*s.max_tries);
  if (s.max_tokens && *s.max_tokens < 1) {
    return std::string(n.max_tokens) + " must be at least 1, got " + std::to_string(*s.max_tokens);
  }
  if (s.seed && *s.seed < 0) return std::string(n.seed) + " must be at least 0, got " + std::to_string(*s.seed);
  return "";
}

bool http_url(const std::string& url) { return url.rfind("http://", 0) == 0 || url.rfind("https://", 0) == 0; }

}  // namespace

Expected<ChatOptions> llm_chat_options(const LlmSettings& s, const LlmSettingNames& n) {
  if (std::string problem = number_problem(s, n); !problem.empty()) return InvalidArgument(problem);
  if (s.structured && *s.structured != "schema" && *s.structured != "grammar" && *s.structured != "none") {
    return InvalidArgument(std::string(n.structured) + " must be schema, grammar or none, got \"" + *s.structured +
                           "\"");
  }
  auto module = llm_module();
  if (!module.ok()) return module.status();
  ChatOptions c = (*module)->options_from_environment({});
  if (s.base_url) c.base_url = *s.base_url;
  if (s.model) c.model = *s.model;
  if (s.api_key) c.api_key = *s.api_key;
  if (s.temperature) c.temperature = *s.temperature;
  if (s.timeout_seconds) c.request_timeout_seconds = *s.timeout_seconds;
  if (s.deadline_seconds) c.deadline_seconds = *s.deadline_seconds;
  if (s.max_tries) c.max_tries = *s.max_tries;
  if (s.max_tokens) c.max_tokens = *s.max_tokens;
  if (s.seed) c.seed = *s.seed;
  if (s.structured) c.structured = *s.structured;
  if (c.base_url.empty()) {
    return InvalidArgument(std::string("no LLM endpoint: set ") + n.base_url +
                           " or MEO_LLM_BASE_URL (for example http://127.0.0.1:8080/v1)");
  }
  if (!http_url(c.base_url)) {
    // The scheme only: the rest of a URL may hold a user name or a password.
    const auto colon = c.base_url.find(':');
    const std::string scheme = colon == std::string::npos ? "no scheme" : "\"" + c.base_url.substr(0, colon) + ":\"";
    return InvalidArgument(std::string(n.base_url) + " must be an http:// or https:// URL, got " + scheme +
                           (s.base_url ? "" : " (from MEO_LLM_BASE_URL)"));
  }
  if (c.model.empty()) return InvalidArgument(std::string("no LLM model: set ") + n.model + " or MEO_LLM_MODEL");
  return c;
}

Expected<std::unique_ptr<Translator>> make_llm_translator(ChatOptions options) {
  auto module = llm_module();
  if (!module.ok()) return module.status();
  return (*module)->make_translator(std::move(options));
}

}  // namespace meo::llm
