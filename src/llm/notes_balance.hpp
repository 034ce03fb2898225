// Balance and the leg that bears the weight (docs/NATURAL_LANGUAGE.md, "The notes reader").
// Private to src/llm.
#pragma once

#include <string>
#include <vector>

namespace meo::llm::detail {

// "he looks like he will fall over backwards", "she's toppling forward": a body said to fall one way
// (a verb WordNet puts with fall, topple or tumble, and forward or backward) is the problem, and the
// fix is to lean the other way ("lean forward", "lean back"). An order to fall ("fall forward into
// the lunge", the verb first) keeps its words.
//
// "the leg he stands on", "the foot she's standing on": a limb named by what the body does on it is
// the standing limb ("the standing leg"), which the sides stage finds from the motion.
//
// `said` gets one line per rewrite.
std::vector<std::string> read_balance(const std::vector<std::string>& words, std::vector<std::string>* said);

}  // namespace meo::llm::detail
