// A tempo said with an adjective (docs/NATURAL_LANGUAGE.md, "The notes reader"). Private to src/llm.
#pragma once

#include <optional>

#include "meo/core/session/translator.hpp"

namespace meo::llm::detail {

// "the waving looks frantic", "make it more calm, not so frantic", "the walk is sluggish": an
// adjective WordNet puts with agitated or hurried (frantic, hectic: too fast) or with calm, unhurried
// or slow (calm, sluggish), said of the motion, is its tempo. Said as its state ("looks frantic",
// "not so frantic", "too calm") it is the problem and the fix is the other way; asked for ("more
// calm", "calmer") it is the way itself. For a note no other stage read and that names no body part;
// std::nullopt when no such adjective is said of the motion.
std::optional<Translation> read_tempo_adjective(const TranslationRequest& req);

}  // namespace meo::llm::detail
