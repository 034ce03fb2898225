// The prompt an LLM translator sends (docs/NATURAL_LANGUAGE.md, "The LLM translator"; the paper's section 4.2): the MEO
// API as Python stubs with the allowed words, in-context examples written for this project (single edits,
// refining, correcting by loading an earlier motion, undoing, branching, every operator and time
// function, each reasoned in one template), the session's history (summarised when long)
// (each instruction, its program, which motion it loaded and saved), the context string, and the
// new instruction as a comment to complete with short reasoning comments. A summary of the latest
// motion's extrema and foot contacts comes with the context string.
#pragma once

#include <string>
#include <vector>

#include "meo/core/session/session.hpp"

namespace meo::llm {

struct ChatMessage {
  std::string role;  // "system", "user", "assistant"
  std::string content;
};

// The API stubs and the allowed words, generated from the vocabulary the validator checks against.
std::string api_stubs();

// What people's words mean in MEO terms ("as soon as", "out to the side" = abduct, "hop" = the waist
// up, ...): printed from the rule translator's vocabulary table, so both translators share it.
std::string phrase_notes();

// The in-context examples.
std::string examples();

// What a motion does, as comment lines: when each hand, foot and the waist is highest and lowest,
// and when each foot is on the ground. It grounds "kick higher" when the context string is missing.
std::string motion_summary(const Motion& motion, double body_height);

// How much of a long session the prompt carries (the paper summarises long histories rather than
// letting the prompt grow with the session): the latest `full_programs` edits with their programs,
// the `summary_lines` before them one line each (instruction, loaded and saved motions, reading),
// and every older edit in one line of at most about 400 characters.
struct HistoryLimits {
  int full_programs = 6;
  int summary_lines = 12;
};

// The session's history as prompt comment lines, within `limits`.
std::string session_history(const Session& session, const HistoryLimits& limits = {});

// The full conversation for one instruction, editing motion `from` (-1: the latest).
std::vector<ChatMessage> build_prompt(const Session& session, const std::string& instruction,
                                      const std::string& context, int from = -1);

}  // namespace meo::llm
