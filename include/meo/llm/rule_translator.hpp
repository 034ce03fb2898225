// RuleTranslator: the offline, deterministic translator (docs/NATURAL_LANGUAGE.md, "How an instruction is read"). A
// small grammar over the instruction and the context string for the common cases: body parts and sides ("kick",
// "punch", "step" name the limb from the context, or from the motion when the context does not say),
// directions, intensities, timing phrases, speed, undo, again / even higher, and "no, the other
// hand". When it cannot read an instruction it says so in one sentence naming what it did not
// understand, instead of guessing. docs/NATURAL_LANGUAGE.md lists what it understands.
#pragma once

#include "meo/core/session/translator.hpp"

namespace meo::llm {

class RuleTranslator : public Translator {
 public:
  const char* name() const override { return "rules"; }
  Expected<Translation> translate(const TranslationRequest& request) override;
};

// Which of the notes reader's language libraries load in this process (docs/NATURAL_LANGUAGE.md,
// "The language libraries"): each is opened as a note would open it. Without one, the reader
// still works but leaves that piece out (misspellings, inflections, words outside its lists).
struct LanguageLibraries {
  bool hunspell = false;  // libhunspell-1.7.so.0 and the en_US dictionary
  bool snowball = false;  // libstemmer.so.0d
  bool wordnet = false;   // WordNet 3.0's database files in /usr/share/wordnet
};
LanguageLibraries probe_language_libraries();

}  // namespace meo::llm
