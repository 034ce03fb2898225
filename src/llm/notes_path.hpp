// The path-speed reading of the notes reader (docs/NATURAL_LANGUAGE.md, "The notes reader"). Private
// to src/llm.
#pragma once

#include <string>
#include <vector>

namespace meo::llm::detail {

// A speed said of a limb's path is the speed of that movement: "snap the foot back quicker" ->
// "faster after the kick" (the way back follows the action's extreme, which the context names),
// "snap the leg out faster" -> "kick faster"; a clause with a time of its own keeps it ("on the way
// back down snap that foot home faster" -> "on the way back down faster"). A clause that also asks
// a change of place ("higher and faster") is left as said. `said` gets one line per clause read so.
std::vector<std::string> read_path_speed(const std::vector<std::string>& words, const std::vector<std::string>& context,
                                         std::vector<std::string>* said);

}  // namespace meo::llm::detail
