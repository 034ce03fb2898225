// The props and body-words stage of the notes reader (docs/NATURAL_LANGUAGE.md, "The notes
// reader"). Private to src/llm.
#pragma once

#include <string>
#include <vector>

namespace meo::llm::detail {

// Held things and what a note says with them, as the grammar's words: "dribble the ball lower" ->
// the hand that holds it ("the ball" -> "the hand"; "the ball hand" keeps its limb word); "closer to
// the ground" beside a body part -> "lower"; a lean with no direction -> "lean forward"; "the dash
// has no lean" -> "lean more" (the missing movement, asked for); "the hand never gets above his
// head" -> "the hand higher when the hand is highest"; "stretch the legs" -> "straighten the legs",
// "stretch up" -> "stand taller". `said` gets one line per reading.
std::vector<std::string> read_props(const std::vector<std::string>& words, std::vector<std::string>* said);

}  // namespace meo::llm::detail
