#include "meo/llm/llm_translator.hpp"

#include "meo/core/log.hpp"
#include "meo/core/program/printer.hpp"
#include "meo/core/session/session.hpp"
#include "meo/llm/program_grammar.hpp"
#include "meo/llm/program_schema.hpp"
#include "meo/llm/prompt.hpp"
#include "meo/llm/reply_reader.hpp"

namespace meo::llm {
namespace {

std::string lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

// An HTTP 400 that refuses the structured-output field (OpenAI-compatible servers word it
// differently: "response_format", "json_schema", "Unsupported parameter", "grammar").
bool refuses_schema(const ChatFailure& f) {
  if (f.http_status != 400) return false;
  const std::string d = lower(f.detail);
  return d.find("response_format") != std::string::npos || d.find("json_schema") != std::string::npos ||
         d.find("response format") != std::string::npos || d.find("schema") != std::string::npos ||
         d.find("grammar") != std::string::npos;
}

std::string tries_text(int n) { return std::to_string(n) + (n == 1 ? " try" : " tries"); }

// Runs the program on a copy of the session (the stack shares its frames, so the copy is cheap): the
// errors found only while the edit runs (a frame past the clip, an occurrence the clip lacks) then
// go back to the model like validation errors. Session::edit runs the accepted program again.
Status dry_run(const Session& session, const program::Program& p, const std::string& instruction) {
  Session copy = session;
  copy.set_memory_budget(0);   // the budget is not the model's to fix: Session::edit checks it
  copy.set_infiller(nullptr);  // the spline: the errors sought come from resolving times, not the infill
  auto r = copy.run(p, instruction);
  return r.ok() ? Status::Ok() : r.status();
}

// The restore a reply asks for, checked against the session's stack (a target below motion_0 is
// handled by the caller): a problem found here goes back to the model.
Status check_restore(const Session& session, const ReplyReading& r, int target) {
  if (target >= session.motion_count()) {
    return OutOfRange("load_motion(\"motion_" + std::to_string(target) + "\"): the session has motion_0 to motion_" +
                      std::to_string(session.motion_count() - 1));
  }
  if (!r.restore_save.empty() && r.restore_save != session.next_name()) {
    return InvalidArgument("save_motion(\"" + r.restore_save +
                           "\"): the result is always saved as the next motion, \"" + session.next_name() + "\"");
  }
  return Status::Ok();
}

// The error when every try failed: truncation in each try gets its own advice.
Status no_program_error(int truncated, int tries, const std::string& last_error) {
  if (truncated == tries) {
    return OutOfRange("the model's reply was truncated at its token limit (finish_reason \"length\") in each of " +
                      tries_text(tries) +
                      "; raise max_tokens (--llm-max-tokens, MEO_LLM_MAX_TOKENS) or use a model "
                      "that answers more briefly");
  }
  return InvalidArgument("the model gave no valid program in " + tries_text(tries) +
                         "; the last problem: " + last_error);
}

}  // namespace

LlmTranslator::LlmTranslator(ChatOptions options, int max_tries)
    : client_(std::move(options)),
      max_tries_(std::max(1, max_tries > 0 ? max_tries : client_.options().max_tries)),
      structured_(client_.options().structured != "none"),
      grammar_(client_.options().structured == "grammar") {}
LlmTranslator::~LlmTranslator() = default;

void LlmTranslator::set_system_note() {
  if (conversation_.empty() || conversation_[0].role != "system") return;
  conversation_[0].content = system_base_ + (structured_ ? "\n" + program_schema_notes() : "");
}

Expected<ChatReply> LlmTranslator::ask() {
  auto reply = !structured_ ? client_.complete_reply(conversation_)
               : grammar_   ? client_.complete_reply(conversation_, "", program_grammar_gbnf())
                            : client_.complete_reply(conversation_, program_response_format_json());
  if (!reply.ok() && structured_ && refuses_schema(client_.last_failure())) {
    // Remembered for this translator's lifetime: every later request is plain fenced Python.
    log(LogLevel::kWarning, std::string("LLM: the server refused ") + (grammar_ ? "the grammar" : "response_format") +
                                " (" + client_.last_failure().detail.substr(0, 160) +
                                "); asking for fenced Python from now on");
    structured_ = false;
    set_system_note();
    reply = client_.complete_reply(conversation_);
  }
  return reply;
}

Expected<Translation> LlmTranslator::converse(const TranslationRequest& req, int tries) {
  Translation t;
  std::string last_error;
  int truncated = 0;  // replies cut off at the token limit
  const Session& session = *req.session;
  for (int attempt = 1; attempt <= tries; ++attempt) {
    const std::string of = " (try " + std::to_string(attempt) + " of " + std::to_string(tries) + ")";
    log(LogLevel::kInfo, "asking " + client_.options().model + " for a program" + of);
    auto reply = ask();
    if (!reply.ok()) return Status(reply.status().code(), reply.status().message() + of);
    conversation_.push_back({"assistant", reply->has_content ? reply->content : reply->tool_call_text});
    const ReplyReading r = read_reply(*reply);
    const std::string line = "try " + std::to_string(attempt) + ": ";
    Status s = Status::Ok();
    truncated += r.truncated ? 1 : 0;
    switch (r.kind) {
      case ReplyReading::Kind::kNotUnderstood:
        t.kind = Translation::Kind::kNotUnderstood;
        t.message = "the model did not understand \"" + req.instruction + "\"" +
                    (r.message.empty() ? std::string(" (it gave no reason)") : ": " + r.message);
        t.tries.push_back(line + "not understood");
        return t;
      case ReplyReading::Kind::kQuestion:
        // Session::edit hands the question to the user (StatusCode::kQuestion); nothing is run.
        t.kind = Translation::Kind::kQuestion;
        t.message = r.message;
        t.tries.push_back(line + "a question");
        return t;
      case ReplyReading::Kind::kRestore: {
        const int target = r.undo_target ? session.undo_target(req.from) : r.restore;
        if (target < 0) {
          // Not the model's to fix: the stack has nothing to undo.
          return InvalidArgument("undo: there is nothing left to undo (the session is back at motion_0)");
        }
        s = check_restore(session, r, target);
        if (s.ok()) {
          t.kind = Translation::Kind::kRestore;
          t.restore = target;
          t.undo = target == session.undo_target(req.from);
          t.message = "back to motion_" + std::to_string(target) + (r.reasoning.empty() ? "" : ": " + r.reasoning) +
                      " (the model, in " + tries_text(attempt) + ")";
          t.tries.push_back(line + "a restore of motion_" + std::to_string(target));
          return t;
        }
        break;
      }
      case ReplyReading::Kind::kProgram:
        s = session.check_names(r.program);
        if (s.ok() && req.from >= 0 &&
            !session.made_from(req.from, program::motion_index(r.program.load).value_or(-1))) {
          s = InvalidArgument("load_motion(\"" + r.program.load + "\"): this edit starts from motion_" +
                              std::to_string(req.from) + "; load it");
        }
        if (s.ok()) s = dry_run(session, r.program, req.instruction);
        if (s.ok()) {
          t.kind = Translation::Kind::kProgram;
          t.program = r.program;
          t.tries.push_back(line + "a valid program");
          t.message = (r.reasoning.empty() ? std::string() : r.reasoning + " ") + "(written by the model in " +
                      tries_text(attempt) + ")";
          return t;
        }
        break;
      case ReplyReading::Kind::kInvalid:
        s = InvalidArgument(r.message);
        break;
    }
    last_error = s.message();
    log(LogLevel::kWarning, "the model's reply is not usable: " + last_error);
    t.tries.push_back(line + last_error);
    const std::string how = structured_ ? "Reply with the corrected JSON object of the schema."
                                        : "Write the corrected function, in a ```python block.";
    conversation_.push_back({"user", (r.kind == ReplyReading::Kind::kProgram ? "That program is not valid: "
                                                                             : "That reply is not usable: ") +
                                         last_error + "\n" + how});
  }
  return no_program_error(truncated, tries, last_error);
}

Expected<Translation> LlmTranslator::translate(const TranslationRequest& req) {
  if (!req.session) return InvalidArgument("LlmTranslator: the request has no session");
  conversation_ = build_prompt(*req.session, req.instruction, req.context, req.from);
  system_base_ = conversation_.empty() ? "" : conversation_[0].content;
  set_system_note();
  return converse(req, max_tries_);
}

Expected<Translation> LlmTranslator::revise(const TranslationRequest& req, const Translation& previous,
                                            const std::string& feedback) {
  (void)previous;
  if (conversation_.empty()) return InvalidArgument("LlmTranslator: revise() before translate()");
  if (!req.session) return InvalidArgument("LlmTranslator: the request has no session");
  conversation_.push_back(
      {"user", "The program ran, but " + feedback +
                   ".\nWrite a corrected program that makes the "
                   "intended change" +
                   (structured_ ? " (the JSON object of the schema)." : ", in a ```python block.")});
  // A revision gets its own tries: an invalid revision goes back to the model like a first answer.
  auto t = converse(req, max_tries_);
  if (t.ok()) {
    for (auto& line : t->tries) line = "revision " + line;
  }
  return t;
}

}  // namespace meo::llm
