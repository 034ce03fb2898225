// The notes reader's best reading (docs/NATURAL_LANGUAGE.md, "The notes reader", the fallback stage):
// what it reads of a note every other stage refused, with the assumption it made. Private to src/llm.
#pragma once

#include <optional>

#include "meo/core/session/translator.hpp"

namespace meo::llm::detail {

// For a note the reader refused: a best reading from the evidence the note still holds, each said in
// the assumptions ("read \"more hand\" as \"raise the hand higher\" (...)"):
// - a part named first and taken up again by a pronoun ("the arm that waves, make it go up");
// - the floor with a body part or the person and a word of leaving or touching it: the limb away
//   from or towards the ground (on a jump, the jump higher or lower);
// - a part of the motion's limb with only a degree ("more hand", "less arm on the punches"): more or
//   less of what the motion does with that limb at its extreme.
// std::nullopt when none of these fits or its reading refuses too (the refusal then stands: a note
// about the render, the camera or a costume names nothing of the body).
std::optional<Translation> read_best_guess(const TranslationRequest& req);

}  // namespace meo::llm::detail
