// A part's level (docs/NATURAL_LANGUAGE.md, "The notes reader"). Private to src/llm.
#pragma once

#include <string>
#include <vector>

namespace meo::llm::detail {

// "i want that foot up at head level", "kick up to shoulder height", "hands at head height": a body
// part before "level", "height" or "high" names how high the moved part goes, not a part to move. The
// phrase (from its preposition) is dropped when the clause says its direction ("up"); without one, a
// level of the head or the shoulders is "higher", and the phrase stays otherwise. `said` gets one
// line per phrase read this way.
std::vector<std::string> read_levels(const std::vector<std::string>& words, std::vector<std::string>* said);

}  // namespace meo::llm::detail
