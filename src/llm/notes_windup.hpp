// The length of the wind-up (docs/NATURAL_LANGUAGE.md, "The notes reader"). Private to src/llm.
#pragma once

#include <string>
#include <vector>

namespace meo::llm::detail {

// "cut the wind-up short", "draw out the wind-up", "the anticipation is too long", "make the startup
// quicker": the movement that prepares an action (its wind-up, anticipation, preparation, startup,
// setup) is the stretch before the action's extreme, so its length is the speed there: shorter is
// "faster before the kick", longer "slower before the kick". The action is the note's own action word,
// else the context's, else the preparation is the start of the motion ("at the start"). A clause
// that names the preparation but no length or speed keeps its words. `said` gets one line per clause.
std::vector<std::string> read_windup_length(const std::vector<std::string>& words,
                                            const std::vector<std::string>& context, std::vector<std::string>* said);

}  // namespace meo::llm::detail
