// The Translator interface (docs/ARCHITECTURE.md, "Layers and where they live"): turns an instruction in plain
// language, with the session so far, into a program. RuleTranslator (offline, deterministic) and, later, an LLM
// translator implement it in src/llm; Session::edit runs what they produce.
#pragma once

#include <string>
#include <vector>

#include "meo/core/program/program.hpp"
#include "meo/core/status.hpp"

namespace meo {

class Session;

struct TranslationRequest {
  std::string instruction;  // "kick higher"
  std::string context;      // "a person kicks with the right leg" (may be empty)
  const Session* session = nullptr;
  // The motion the edit starts from (Session::edit's `from`): the translator reads the clip, its
  // phases and the history from it, and its program loads it. -1: the latest motion.
  int from = -1;
};

struct Translation {
  enum class Kind {
    kProgram,        // run `program`
    kRestore,        // undo: the next motion is a copy of motion `restore`
    kNotUnderstood,  // `message` says, in one sentence, what was not understood
    kQuestion,       // `message` is a question to the user; nothing is run (Session::edit: kQuestion)
  };
  Kind kind = Kind::kProgram;
  program::Program program;
  int restore = 0;
  // kRestore: the restore is an undo; Session::edit marks the new motion so, as with Session::undo(),
  // the next undo steps back past it (Session::undo_target()).
  bool undo = false;
  std::string message;                   // how the instruction was read, what was not understood, or the question
  std::vector<std::string> tries;        // one line per attempt (LLM translators), for the edit report
  std::vector<std::string> assumptions;  // what the translator assumed (a side from the motion, what "it" is)
};

class Translator {
 public:
  virtual ~Translator() = default;
  virtual const char* name() const = 0;
  virtual Expected<Translation> translate(const TranslationRequest& request) = 0;

  // Translators that can correct themselves get the failed Fidelity-Auto checks of their program
  // once (Session::edit keeps the better of the two edits).
  virtual bool revises() const { return false; }
  virtual Expected<Translation> revise(const TranslationRequest& request, const Translation& previous,
                                       const std::string& feedback) {
    (void)request;
    (void)previous;
    (void)feedback;
    return Unsupported("this translator does not revise");
  }
};

}  // namespace meo
