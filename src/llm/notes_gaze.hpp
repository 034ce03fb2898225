// Gazes, a verb of looking and the place it rests on, read as the head's direction by each stage
// that meets one (docs/NATURAL_LANGUAGE.md, "The notes reader": the verbs, gaze and describe
// stages). One reading of what a verb of looking is and of what lies above or below the head serves
// all three. Private to src/llm.
#pragma once

#include <string>
#include <vector>

namespace meo::llm::detail {

// The gaze stage (called by the negation stage, notes_negation.cpp): "staring at his feet", "stop
// looking at the floor", "gazes at the sky": a verb of looking with a place below the head (the
// ground, the feet, knees or legs) is the head looking down, one above it (the sky, the ceiling)
// looking up, so a negation before it asks for the other way. The verb keeps its -ing form ("looking
// down"). `said` gets one line per gaze read this way.
std::vector<std::string> read_gaze(const std::vector<std::string>& words, std::vector<std::string>* said);

// The describe stage (the first readings of read_described_posture(), notes_posture.hpp), in this
// order: a gaze resting below the head, described or negated ("his eyes are glued to the floor",
// "stop looking at the ground"): "look up"; a gaze at what is above ("he looks to the sky"): "look
// up". `said` gets one line per rewrite.
void read_described_gaze(std::vector<std::string>* words, std::vector<std::string>* said);

// The verbs stage (read_verbs(), notes_verbs.hpp), at word i: "he looks up", "staring at the floor":
// a gaze said of the person or with a kind of looking is the order "look"; "look to the sky" is
// "look at the sky". True when "to" was read as "at"; `said` gets one line per verb read as "look".
bool gaze_verb(std::vector<std::string>* words, size_t i, std::vector<std::string>* said);

// Whether a place lies surely over a standing body ("sky", "ceiling"): the gaze stages' reading of
// what is above the head, for a limb sent there too (notes_relations.cpp).
bool overhead_place(const std::string& word);

// Whether a word is a verb that names a look outright ("look", "stare", "gaze") or a head word.
bool gaze_word(const std::string& word);

}  // namespace meo::llm::detail
