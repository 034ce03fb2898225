// More or less of a stoop (docs/NATURAL_LANGUAGE.md, "The notes reader"). Private to src/llm.
#pragma once

#include <string>
#include <vector>

namespace meo::llm::detail {

// "less stooped", "he shouldn't be hunched over that much", "he slumps too much", "more slumped": a
// clause with a word WordNet puts in the hunch concept (slump, slouch, stoop, hunch, in any of their
// forms) and a degree is the spine bent more or less: a degree of too much, less or a negation is
// the fix "straighten up"; more is "hunch over more". A clause that names a limb or the head, or
// says no degree, keeps its words. `said` gets one line per clause read this way.
std::vector<std::string> read_stoop_degree(const std::vector<std::string>& words, std::vector<std::string>* said);

}  // namespace meo::llm::detail
