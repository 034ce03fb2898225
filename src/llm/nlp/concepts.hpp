// The MEO concepts table (docs/NATURAL_LANGUAGE.md, "The language libraries"). Private to src/llm.
#pragma once

#include <string>
#include <vector>

#include "nlp.hpp"

namespace meo::llm::nlp {

struct Concept {
  const char* reads;     // what the grammar reads: "bend", "higher", "hand"
  const char* seeds;     // WordNet lemmas of the concept, space-separated
  const char* opposite;  // what an antonym of a seed reads as ("" none)
  Pos pos;               // the part of speech of the seeds
};
const std::vector<Concept>& concepts();

// What WordNet says an unseen word means here: the concept's reading (or its opposite for an
// antonym) and why ("fold: a sense of bend"); empty when nothing in the table is reached.
struct Meaning {
  std::string reads;
  std::string why;
};
// `nouns_only`: only the body-part and prop concepts (for common words the grammar skips).
Meaning meaning_of(const std::string& word, bool nouns_only = false);
// A verb's, adjective's or adverb's meaning through any of its first `senses` senses, each searched
// on its own in WordNet's order (for a note no other reading reached: notes_fallback.cpp); empty
// when none reaches a concept of change.
Meaning meaning_in_senses(const std::string& word, size_t senses);
// A noun's meaning through a less frequent sense that the context names: a sense with a lemma that
// starts one of the `context` words ("blade" in "a person does swordplay" is the sword, a prop held
// in the hand); empty when no such sense leads to a body part or prop concept.
Meaning meaning_in_context(const std::string& word, const std::vector<std::string>& context);

}  // namespace meo::llm::nlp
