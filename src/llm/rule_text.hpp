// The word tests and rewrites the reader's stages share (docs/NATURAL_LANGUAGE.md, "How an instruction
// is read"): defined in rule_text.cpp (the word tests) and rule_rewrites.cpp (descriptions rewritten as
// changes). Private to src/llm.
#pragma once

#include <initializer_list>
#include <string>

#include "rule_reader.hpp"

namespace meo::llm::detail {

Translation not_understood(const std::string& what);
bool is_any(const std::string& x, std::initializer_list<const char*> words);
// Words that say what to do (a verb, a direction or a speed); a clause without one is elliptic.
bool has_predicate(const Words& w);
// Verbs that start a clause of their own ("raise the hand and bend the knee").
bool is_verb(const std::string& x);
// The verb of an -ing form ("raising" -> "raise", "dropping" -> "drop"), "" when it is none.
std::string ing_stem(const std::string& x);
// Words that say which way; "wave with the other hand too" has none and borrows the first hand's.
bool has_direction(const Words& w);
PartRef part_of_joint(const std::string& joint);
bool leg_part(Part p);
bool arm_part(Part p);
// Descriptive notes (note_rewrites()) and states (state_rewrites()): "his knees look too stiff" ->
// "his knees look bend", "the kick is a little low" -> "the kick is a little higher".
Words apply_notes(const Words& raw);

}  // namespace meo::llm::detail
