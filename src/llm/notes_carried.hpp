// A middle joint moved as a whole (docs/NATURAL_LANGUAGE.md, "The notes reader"). Private to src/llm.
#pragma once

#include "rule_reader.hpp"

namespace meo::llm::detail {

// "bring the knee down a bit", "the knee shouldn't come up so high", "knee out wider": a knee moved
// to a place (not bent or straightened) is carried there by the hip, so down or back is the hip's
// "extend", out "abduct" and in "adduct" (up is the hip's "flex", read by the grammar itself).
// nullptr when the frame does not name the knee so, or also bends, straightens or names a hand or
// a foot.
const char* knee_by_hip(const Frame& f);

}  // namespace meo::llm::detail
