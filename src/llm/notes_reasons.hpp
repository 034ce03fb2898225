// The writer's reasons (docs/NATURAL_LANGUAGE.md, "The notes reader"). Private to src/llm.
#pragma once

#include <string>
#include <vector>

namespace meo::llm::detail {

// "kick higher because the director wants more drama", "nobody goes that high in a real fight, bring
// it down", "punch further since the target is far away": a reason says why, the order what, so
// the reason's words ask nothing ("more" there is no amount). Dropped: a clause from "because" (or
// "since" followed by a subject) to the clause's end, and a clause whose subject is another person
// (an indefinite "nobody", "everyone", or a noun WordNet puts under person: "the director"), each
// only when another part of the note still asks a change. `said` gets one line per reason dropped.
std::vector<std::string> drop_reasons(const std::vector<std::string>& words, std::vector<std::string>* said);

}  // namespace meo::llm::detail
