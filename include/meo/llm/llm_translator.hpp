// LlmTranslator: instructions to programs through an OpenAI-compatible chat model (docs/NATURAL_LANGUAGE.md,
// "The LLM translator"). It sends the prompt of prompt.hpp, by default
// with the JSON schema of program_schema.hpp as response_format (a server that answers HTTP 400
// naming response_format gets plain fenced Python from then on, for this translator's lifetime),
// and reads the reply with reply_reader.hpp. The loop is closed: a reply that is not usable, a
// program that does not validate, names a motion the stack lacks, or fails when run on a copy of
// the session (at_frame(5000) on a 157-frame clip, occurrence=7 of a moment seen twice) goes back to
// the model with its error, at most `max_tries` requests in all; a revision after failed
// Fidelity-Auto checks (Session::edit) gets its own tries. A load and save with no ops is a restore
// (an undo when it goes back to Session::undo_target()). "not_understood" is a refusal quoting the
// model's reason; a question is Translation::Kind::kQuestion holding it (Session::edit returns it as
// StatusCode::kQuestion for the user to answer), and the session is unchanged. Every try is recorded for the edit
// report. Available when meo is built with libcurl (MEO_HAVE_LLM).
#pragma once

#include <memory>
#include <vector>

#include "meo/core/session/translator.hpp"
#include "meo/llm/chat_client.hpp"

namespace meo::llm {

class LlmTranslator : public Translator {
 public:
  // max_tries 0: options.max_tries (3 unless set).
  explicit LlmTranslator(ChatOptions options, int max_tries = 0);
  ~LlmTranslator() override;

  const char* name() const override { return "llm"; }
  Expected<Translation> translate(const TranslationRequest& request) override;
  bool revises() const override { return true; }
  Expected<Translation> revise(const TranslationRequest& request, const Translation& previous,
                               const std::string& feedback) override;

  // The conversation of the last translate/revise call, requests and replies (for tests and logs).
  const std::vector<ChatMessage>& conversation() const { return conversation_; }
  // Whether requests carry the JSON schema or the grammar (false once a server refused it).
  bool structured() const { return structured_; }
  // Whether that is the GBNF grammar (ChatOptions::structured "grammar") rather than the schema.
  bool grammar() const { return grammar_; }
  int max_tries() const { return max_tries_; }

 private:
  Expected<Translation> converse(const TranslationRequest& request, int tries);
  Expected<ChatReply> ask();
  void set_system_note();

  ChatClient client_;
  int max_tries_;
  bool structured_;
  bool grammar_;
  std::string system_base_;
  std::vector<ChatMessage> conversation_;
};

}  // namespace meo::llm
