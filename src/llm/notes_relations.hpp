// The relations stage of the notes reader (docs/NATURAL_LANGUAGE.md, "The notes reader"): a hand or
// foot placed at a body part with any preposition of place. Private to src/llm.
#pragma once

#include <string>
#include <vector>

namespace meo::llm::detail {

// "right hand at the ear", "cup the hands round his mouth", "the hand goes in the pocket" -> the
// relation word the grammar reads ("to the ear": contact); "both hands to the face" -> "hands to
// the face" (the plural already says both sides). `said` gets one line per reading.
std::vector<std::string> read_relations(const std::vector<std::string>& words, std::vector<std::string>* said);

}  // namespace meo::llm::detail
