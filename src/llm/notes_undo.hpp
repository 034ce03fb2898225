// Undo said in other words (docs/NATURAL_LANGUAGE.md, "The notes reader", undo). Private to src/llm.
#pragma once

#include <string>
#include <vector>

namespace meo::llm::detail {

// Whether w[i] is a verb WordNet reads as throwing an edit away: one of its first senses (or, with the
// particle after it, "throw ... away", "chuck it out", that phrasal verb's) holds discard, undo,
// revert or abandon ("ditch", "dump", "trash", "toss").
bool discards(const std::vector<std::string>& w, size_t i);

// Whether a word of an undo says nothing about an edit of its own: no body part, direction, action,
// speed or verb of the grammar, and no word the grammar reads ("the raw mocap", "the untouched take").
bool names_no_edit(const std::string& x);

}  // namespace meo::llm::detail
