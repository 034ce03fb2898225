// The parse stage of the notes reader (docs/NATURAL_LANGUAGE.md, "The notes reader"): each clause
// of a note parsed by link-grammar, and what the parse says about it. Private to src/llm.
#pragma once

#include <string>
#include <vector>

namespace meo::llm::detail {

// Descriptions read through their parse, clause by clause (a clause ends at a comma, "and", "but"
// or "then"). A pronoun subject's linking verb before a state is left out with the subject ("he
// looks too stiff" -> "too stiff", "he's hunched over too much" -> "hunched over too much"), before
// what the body does only the verb ("she is leaning back too far" -> "she leaning back too far": the
// subject marks a description); a body part's linking verb ("his arms look stiff") becomes "are".
// Only where link-grammar links the verb to a predicate (Pa, Pv; Pg for a progressive): "he looks
// down too much" has none and keeps its words. `said` gets one line per clause changed. Without
// link-grammar the words come back unchanged.
std::vector<std::string> read_parse(const std::vector<std::string>& words, std::vector<std::string>* said);

}  // namespace meo::llm::detail
