// Conversation notes that step back in the session's history (docs/NATURAL_LANGUAGE.md, "Two
// changes, negation, descriptions, follow-ups"). Private to src/llm.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "meo/core/session/translator.hpp"

namespace meo::llm::detail {

// "go back to the original speed", "back to the normal pace please": an undo of the speed changes
// only. When the latest edits, back to the last one that was not a change of speed, all changed the
// speed, the note restores the motion before the first of them; std::nullopt when the note is not
// such a request or an edit of another kind came after a speed change (the grammar then reads it).
std::optional<Translation> restore_speed(const TranslationRequest& req);

// "go back to the first one and make it slower", "start from the original, kick lower": the change
// after the branch phrase, asked of motion_0 (the motion before any edit) instead of the latest one.
// The request for the rest of the note, from motion_0, and in `note` the assumption; std::nullopt
// when the note starts with no such phrase, has nothing after it, or the session has no edit yet.
std::optional<TranslationRequest> branch_from_original(const TranslationRequest& req, std::string* note);

// "also point the toes", "and flex the foot as well": a follow-up whose words order a change of their
// own (a verb, in WordNet, before a determined object) is that change, no ellipsis of the last edit
// on the named part; "the right hand too" and "left one as well" are ellipses.
bool orders_own_change(const std::vector<std::string>& words);

}  // namespace meo::llm::detail
