// The one reader of an LLM's reply (issue 30; docs/NATURAL_LANGUAGE.md, "The LLM translator"): it takes
// the first choice of a chat completion and says what the model answered. In order:
//   - finish_reason "length": a truncated reply (the token limit cut it off);
//   - no text but tool_calls: the model called a tool instead of answering;
//   - <think>...</think> blocks are dropped (also an unclosed <think> to the end, and everything
//     before a </think> whose opening tag the server stripped), so drafts in them are never read;
//   - a program, fenced or bare, in Python (parse_program) or JSON (the schema of
//     meo/llm/program_schema.hpp, or the program JSON of meo/core/program/program_json.hpp, with null
//     for optional fields); a load and a save with no ops is a restore (undo), not an error;
//   - two programs (two fences, two defs, two JSON objects) are refused: the model must pick one;
//   - JSON kind "not_understood" / "question", or prose with no program: a refusal ("I'm sorry, I
//     can't ...", "NOT_UNDERSTOOD: ...") or a question to the user ("QUESTION: ...", or prose ending
//     in "?"); other prose is a reply with no program.
// kInvalid readings carry a message meant for the model (the translator sends it back).
#pragma once

#include <string>

#include "meo/core/program/program.hpp"
#include "meo/llm/chat_client.hpp"

namespace meo::llm {

struct ReplyReading {
  enum class Kind { kProgram, kRestore, kNotUnderstood, kQuestion, kInvalid };
  Kind kind = Kind::kInvalid;
  program::Program program;  // kProgram
  int restore = -1;          // kRestore: the motion to go back to
  std::string restore_save;  // kRestore: the name the reply saves as ("" when not given)
  bool undo_target = false;  // kRestore: a JSON "undo" naming no motion; Session::undo_target() decides
  std::string reasoning;     // the model's comments or "reasoning", one line
  // kNotUnderstood: the model's reason; kQuestion: its question; kInvalid: what is wrong, for the model.
  std::string message;
  bool truncated = false;  // kInvalid because finish_reason was "length"
  bool json = false;       // the program came as JSON
};

ReplyReading read_reply(const ChatReply& reply);
// The text of a reply alone (finish_reason "stop").
ReplyReading read_reply_text(const std::string& text);

// The text without <think> blocks (see above).
std::string strip_think(const std::string& text);

}  // namespace meo::llm
