// Gazes read as the head's direction (docs/NATURAL_LANGUAGE.md, "Two changes, negation,
// descriptions, follow-ups"). Private to src/llm.
#pragma once

#include <string>
#include <vector>

namespace meo::llm::detail {

// "staring at his feet", "stop looking at the floor", "gazes at the sky": a verb of looking with a
// place below the head (the ground, the feet, knees or legs) is the head looking down, one above it
// (the sky, the ceiling) looking up, so a negation before it asks for the other way. The verb keeps
// its -ing form ("looking down"). `said` gets one line per gaze read this way.
std::vector<std::string> read_gaze(const std::vector<std::string>& words, std::vector<std::string>* said);

}  // namespace meo::llm::detail
