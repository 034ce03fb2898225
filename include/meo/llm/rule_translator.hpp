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

}  // namespace meo::llm
