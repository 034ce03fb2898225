// The verbs and limbs stage of the notes reader (docs/NATURAL_LANGUAGE.md, "The notes reader"):
// a limb named by what it does, a movement named only to be replaced, and pointing. Private to
// src/llm.
#pragma once

#include <string>
#include <vector>

#include "rule_words.hpp"

namespace meo::llm::detail {

// "the arm that's not waving" -> "the other arm", "the leg that kicks" -> "the kicking leg", "the
// non kicking knee" -> "the other knee"; "squat instead of bending over" -> "squat" (what it
// replaces is not asked for); "point up" with no part -> "move the hand up" (a hand points), "point
// the toes" stays for ankle_turn(). `said` gets one line per reading.
std::vector<std::string> read_verbs(const std::vector<std::string>& words, std::vector<std::string>* said);

// The ankle's own turn a clause asks for: "point the toes" / "pointed feet" -> "extend", "flex the
// ankles" -> "flex"; a direction said ("point the toe down") is left to the grammar; nullptr when the clause asks none.
const char* ankle_turn(const std::vector<std::string>& words, const std::vector<PartRef>& parts);

}  // namespace meo::llm::detail
