// Durations of a state (docs/NATURAL_LANGUAGE.md, "The notes reader"). Private to src/llm.
#pragma once

#include <string>
#include <vector>

#include "meo/core/program/program.hpp"

namespace meo::llm::detail {

// "stay in the air longer", "remain down a bit longer", "keep the leg up longer", "hold the bow at the
// bottom longer": a state held longer is a pause where the motion is in that state, read as
// "linger in the air", "linger at the bottom", "linger at the top". A note that also asks for a
// direction or a speed ("keep the leg higher for longer"), or has no verb of staying, keeps its
// words. `said` gets one line when the note is read this way.
std::vector<std::string> read_stay_longer(const std::vector<std::string>& words, std::vector<std::string>* said);

// "less speed overall", "reduce the pace", "more tempo": a clause about the speed as a noun, with a
// word that says more or less of it (a comparative, or a verb whose WordNet concept is raise /
// higher or lower / drop), and no body part, is read as "faster" or "slower" in place of those
// words. `said` gets one line per clause read this way.
std::vector<std::string> read_speed_nouns(const std::vector<std::string>& words, std::vector<std::string>* said);

// "hold the end pose for 2 seconds", "freeze for half a second": a pause at one moment whose length
// the note says in seconds gets the amount whose hold is nearest to it (a pause at one frame holds
// 1 s, slightly 0.5 s, a_lot 2 s: docs/MEO_LANGUAGE.md). Returns a line saying so, or "" when the
// note says no length in seconds or has no such pause.
std::string size_pause_by_seconds(const std::string& note, std::vector<program::Op>* ops);

}  // namespace meo::llm::detail
