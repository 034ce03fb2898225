// Descriptions of what the motion does, read as the change that fixes them (docs/NATURAL_LANGUAGE.md,
// "The notes reader", the describe stage). Private to src/llm.
#pragma once

#include <string>
#include <vector>

namespace meo::llm::detail {

// The describe stage, before the negation stage, one rewrite per kind of description: first the
// body's state (read_described_posture(), notes_posture.hpp), then
//   - "at the finish", "at the outset": a noun sharing a WordNet sense with the end or the beginning;
//   - "..., but not too much": a limit on the change's amount, "slightly";
//   - a phase of the clip as the subject ("beginning feels rushed"): "the beginning", a time;
//   - "in this dance", "in the arabesque": the whole motion, not the direction "in";
//   - on a raise, a noun whose verb is the context's own movement ("after the shot"): the release;
//   - a state kept for a short time ("let it stay there a moment"): a pause there ("linger");
//   - "when the wave finishes", where the wave is what the context says the clip is: its end.
// `context` is the request's context string. `said` gets one line per rewrite.
std::vector<std::string> read_described_motion(const std::vector<std::string>& words, std::vector<std::string>* said,
                                               const std::string& context);

// "the bow is a bit shallow", "his kicks look puny": a description of a movement whose state, at the
// end of its clause after a linking verb, is an adjective the grammar does not hold and WordNet reads as a
// direction ("shallow": the opposite of deep, "higher") says the problem; the fix is that
// direction's opposite ("lower"). Read before the tokens stage, which would turn the adjective into
// its concept as if it were asked for. A note with "too", "enough" or a negation is left to the
// stages that read those.
std::vector<std::string> read_described_state(const std::vector<std::string>& words, std::vector<std::string>* said);

// Whether `word` names a short stretch of time ("moment", "second", "instant", "while"): one of its
// first WordNet noun senses is, within three hypernym steps, a unit of time, a point in time or time.
bool short_time_noun(const std::string& word);

}  // namespace meo::llm::detail
