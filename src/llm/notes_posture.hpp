// The describe stage's readings of the body's state (docs/NATURAL_LANGUAGE.md, "The notes reader").
// Private to src/llm.
#pragma once

#include <string>
#include <vector>

namespace meo::llm::detail {

// A word that ends a clause, and the words [a, b) joined by spaces (shared with notes_describe.cpp).
bool clause_end(const std::string& x);
std::string join_all(const std::vector<std::string>& w, size_t a, size_t b);

// Part of read_described_motion() (notes_describe.hpp), in this order:
//   - a gaze resting below the head or at what is above it: read_described_gaze() (notes_gaze.hpp);
//   - a part fastened to the trunk ("his hands are glued to his sides"): "out";
//   - a state compared to a made thing ("upright like a fence post"): "too upright"; a later clause
//     that only compares ("reads like a nod") is dropped;
//   - the progressive of a sag or a hunch ("his head is hanging"): its present tense ("hangs");
//   - "less arm on the punches": the limb's reach in that action;
//   - "he hardly leaves the floor" on a jump (no time clause): "he hardly jumps".
// `said` gets one line per rewrite.
std::vector<std::string> read_described_posture(const std::vector<std::string>& words, std::vector<std::string>* said,
                                                const std::string& context);

}  // namespace meo::llm::detail
