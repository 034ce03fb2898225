// The lessening reading of the notes reader's negation stage (docs/NATURAL_LANGUAGE.md, "The notes
// reader"). Private to src/llm.
#pragma once

#include <string>
#include <vector>

namespace meo::llm::detail {

// "ease off on how high the hand comes up" -> "less high the hand comes up", "tone down the knee
// bend" -> "less knee bend": a verb of lessening (WordNet: a kind of decrease, lessen or soften)
// that starts its clause, before a degree ("how" high) or a change said as a noun, is "less".
// `said` gets one line per verb read this way.
std::vector<std::string> lessen_words(const std::vector<std::string>& words, std::vector<std::string>* said);

}  // namespace meo::llm::detail
