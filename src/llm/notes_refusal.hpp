// Bad input and refusals of the notes reader (docs/NATURAL_LANGUAGE.md, "Bad input and refusals"). Private to
// src/llm.
#pragma once

#include <optional>
#include <string>

#include "meo/core/session/translator.hpp"

namespace meo::llm::detail {

// A note the reader does not try to read, with the sentence that says why: longer than 2,000
// characters, or holding control characters. std::nullopt for a note to read.
std::optional<Translation> bad_note(const std::string& note);

// For a note that was not understood: the refusal that says it is in another language, when
// hunspell is loaded and fewer than a third of its words of two letters or more are English (fewer
// than half with letters outside a-z). Typos in an English note are read first, so this only
// names the language of a note nothing could be made of.
std::optional<Translation> foreign_note(const std::string& note);

// For a note that names a body part but no change the grammar reads ("fold at the waist", "tuck
// the legs in the air"): the note again with each word WordNet maps onto a change (bend,
// straighten, raise, lower, higher, hunch) read as that change, each named in the assumptions;
// std::nullopt when no word maps or the note still reads as nothing.
std::optional<Translation> read_with_concepts(const TranslationRequest& req);

// A refusal's sentence with a phrasing built from the note's own words: its body part and its
// change ("say for example "raise the sword hand higher""), or the reader's own example when the
// note has neither. Other refusals keep their sentence.
void suggest_phrasing(const std::string& note, Translation* refusal);

// A note that asks for a change but names no body part ("reach higher at the top", "make it go more
// up"), read with the limb of what the context says the motion does, which the assumptions name;
// std::nullopt when the context names no such movement or the note still reads as nothing.
std::optional<Translation> read_with_motion_limb(const TranslationRequest& req);

}  // namespace meo::llm::detail
