#include "meo/llm/llm_translator.hpp"

#include "meo/core/log.hpp"
#include "meo/core/program/parser.hpp"
#include "meo/core/session/session.hpp"
#include "meo/llm/prompt.hpp"

namespace meo::llm {

LlmTranslator::LlmTranslator(ChatOptions options, int max_tries) : client_(std::move(options)), max_tries_(max_tries) {}
LlmTranslator::~LlmTranslator() = default;

Expected<Translation> LlmTranslator::converse(const TranslationRequest& req) {
  Translation t;
  std::string last_error;
  for (int attempt = 1; attempt <= max_tries_; ++attempt) {
    log(LogLevel::kInfo, "asking " + client_.options().model + " for a program (try " + std::to_string(attempt) +
                             " of " + std::to_string(max_tries_) + ")");
    auto reply = client_.complete(conversation_);
    if (!reply.ok()) {
      return Status(reply.status().code(), reply.status().message() + " (try " + std::to_string(attempt) + " of " +
                                               std::to_string(max_tries_) + ")");
    }
    conversation_.push_back({"assistant", *reply});
    auto p = program::parse_program(*reply);
    Status s = p.ok() ? req.session->check_names(*p) : p.status();
    if (s.ok()) {
      t.program = *p;
      t.tries.push_back("try " + std::to_string(attempt) + ": a valid program");
      t.message = "written by the model in " + std::to_string(attempt) + (attempt == 1 ? " try" : " tries");
      return t;
    }
    last_error = s.message();
    log(LogLevel::kWarning, "the model's program is not valid: " + last_error);
    t.tries.push_back("try " + std::to_string(attempt) + ": " + last_error);
    conversation_.push_back(
        {"user", "That program is not valid: " + last_error + "\nWrite the corrected function, in a ```python block."});
  }
  return InvalidArgument("the model gave no valid program in " + std::to_string(max_tries_) +
                         " tries; the last problem: " + last_error);
}

Expected<Translation> LlmTranslator::translate(const TranslationRequest& req) {
  if (!req.session) return InvalidArgument("LlmTranslator: the request has no session");
  conversation_ = build_prompt(*req.session, req.instruction, req.context);
  return converse(req);
}

Expected<Translation> LlmTranslator::revise(const TranslationRequest& req, const Translation& previous,
                                            const std::string& feedback) {
  (void)previous;
  if (conversation_.empty()) return InvalidArgument("LlmTranslator: revise() before translate()");
  conversation_.push_back({"user", "The program ran, but " + feedback +
                                       ".\nWrite a corrected function that makes the intended change, in a ```python "
                                       "block."});
  const int saved = max_tries_;
  max_tries_ = 1;  // one corrected attempt
  auto t = converse(req);
  max_tries_ = saved;
  if (t.ok()) {
    for (auto& line : t->tries) line = "revision " + line;
  }
  return t;
}

}  // namespace meo::llm
