// How long a movement takes, said of the movement (docs/NATURAL_LANGUAGE.md, "The notes reader",
// durations). Private to src/llm.
#pragma once

#include <string>
#include <vector>

namespace meo::llm::detail {

// Readings of a movement's span, each named in `said`:
// - "draw the kick out", "stretch the whole walk out": a movement made to last longer is slower over
//   it ("make the kick slower"; the whole motion when the words between name no action). Words that
//   name a body part ("stretch the arm out") are a reach, left as they are.
// - "slower getting the hand up", "slower raising the arm", "slower to get the leg up" (the tokens
//   stage reads "take longer" / "take more time" as "slower"): the movement after the speed is when it
//   is slower: on the way up for a movement up (a verb whose WordNet concept is raise, or "up"), on the
//   way down for one down, else the whole motion.
// - "when the wave finishes", "once the kick is over": the end of that movement: the end of the motion
//   when the context says the motion is that movement, else just after it ("after the kick").
// - "at the peak of the jete": a movement the context names but the grammar has no action for peaks
//   where the body is highest ("at the peak").
// - "wave for longer": "for longer" is a time, slower; "tighten it up" is faster.
// - "make the crouch before take off slower": the time after an action noun says which one; the
//   speed change is the action's own.
// `context` is the context's words.
std::vector<std::string> read_spans(const std::vector<std::string>& words, const std::vector<std::string>& context,
                                    std::vector<std::string>* said);

}  // namespace meo::llm::detail
