// The negation stage of the notes reader (docs/NATURAL_LANGUAGE.md, "The notes reader"). Private
// to src/llm.
#pragma once

#include <string>
#include <vector>

namespace meo::llm::detail {

// Negated and softened asks as the opposite change, clause by clause (a clause ends at a comma,
// "and", "but" or "then"): "don't lift it so high" -> "lift it lower", "not so fast" -> "slower",
// "dont bow so deep" -> "bow higher", "don't bend forward so much" -> "lean back", "less lean back"
// -> "lean forward", "not so much bend in the knees" -> "straighten in the knees". A negated clause
// that only repeats what the clause before it asks ("hop lower, not so high") is dropped. A clause
// without a degree word ("so", "too", "as", "that", "much", "less") keeps its words. `said` gets
// one line per clause read this way.
std::vector<std::string> read_negation(const std::vector<std::string>& words, std::vector<std::string>* said);

// Descriptive notes that state a problem with a verb ("his guard drops between techniques", "the
// arm sinks at the end", "the head pops up"): in a clause that starts with its subject (the, his,
// her, ...), a present-tense verb whose WordNet concept is a direction reads as the fix, the
// opposite direction ("drops" -> "higher", "rises" -> "lower", "hunches" -> "lean back"). `said` gets
// one line per verb read this way.
std::vector<std::string> read_description(const std::vector<std::string>& words, std::vector<std::string>* said);

// Whether "too" before `next` is a degree ("too floppy", "too tense", "too loosely") rather than
// "also": `next` is an adjective in WordNet, or an adverb made from one ("-ly"), and not a body word.
bool degree_after_too(const std::string& next);

// The note holds a word that negates or softens it ("don't", "never", "less", "no"): read_negation()
// turns such a note, and the stages after it leave it alone.
bool says_no(const std::vector<std::string>& words);

}  // namespace meo::llm::detail
