// LlmTranslator: instructions to programs through an OpenAI-compatible chat model (docs/ARCHITECTURE.md
// section 6). It sends the prompt of prompt.hpp, extracts the program from the reply (code fences and
// prose around it are fine), and validates it against the language and the session's stack. On an
// error the validator's message goes back to the model, at most 3 tries in all; after execution a
// failed Fidelity-Auto check is told to the model once (Session::edit). Every try is recorded for
// the edit report. Available when meo is built with libcurl (MEO_HAVE_LLM).
#pragma once

#include <memory>
#include <vector>

#include "meo/core/session/translator.hpp"
#include "meo/llm/chat_client.hpp"

namespace meo::llm {

class LlmTranslator : public Translator {
 public:
  explicit LlmTranslator(ChatOptions options, int max_tries = 3);
  ~LlmTranslator() override;

  const char* name() const override { return "llm"; }
  Expected<Translation> translate(const TranslationRequest& request) override;
  bool revises() const override { return true; }
  Expected<Translation> revise(const TranslationRequest& request, const Translation& previous,
                               const std::string& feedback) override;

  // The conversation of the last translate/revise call, requests and replies (for tests and logs).
  const std::vector<ChatMessage>& conversation() const { return conversation_; }

 private:
  Expected<Translation> converse(const TranslationRequest& request);

  ChatClient client_;
  int max_tries_;
  std::vector<ChatMessage> conversation_;
};

}  // namespace meo::llm
