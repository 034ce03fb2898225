// A joint's movement said as a noun (docs/NATURAL_LANGUAGE.md, "The notes reader"). Private to src/llm.
#pragma once

#include <string>
#include <vector>

namespace meo::llm::detail {

// "full arm extension", "more extension in the arm", "knee flexion on the landing": a noun WordNet
// derives from extend / straighten or flex / bend, said with a body part, is that verb on the part
// ("straighten the arm more", "bend the knee more"), the clause's time kept. A clause without a part,
// or whose part is the trunk, keeps its words. `said` gets one line per clause read this way.
std::vector<std::string> read_nominal_joint(const std::vector<std::string>& words, std::vector<std::string>* said);

}  // namespace meo::llm::detail
