// Two changes in one note (docs/NATURAL_LANGUAGE.md, "The notes reader"). Private to src/llm.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "meo/core/session/translator.hpp"

namespace meo::llm::detail {

// The note read clause by clause, when it joins changes with commas, semicolons, colons, "and",
// "also", "plus" or a full stop ("hands lower, knees bent", "head up and faster"): each clause is read
// on its own against the same motion, and the edits are put together. Returned only when this says
// more than `whole` (the note read at once) does: when `whole` was refused, or its edits miss a body
// part or a kind of change that a clause asks for. A clause in which nothing maps is left out and
// named in the assumptions; a clause that refers back ("it", "them") keeps the note whole, unless it
// only changes the speed.
std::optional<Translation> read_by_clauses(const TranslationRequest& req, const Translation& whole);

// "kick higher and hold it there", "bow deeper, then hold": a clause that only holds (`words` with no
// time of its own) pauses at the moment of the change before it, the last op in `before` timed at a
// joint's moment. `ops` (what the clause read as) becomes that pause; false, and `ops` as it was,
// when the clause is no bare hold or nothing before it has a moment.
bool hold_at_last_moment(const std::vector<std::string>& words, const std::vector<program::Op>& before,
                         std::vector<program::Op>* ops);

// "eyes up, don't look at your feet": two clauses that ask for the same change are one edit, so an op
// equal to one before it (kind, joint, target, direction, amount, speed and times) is dropped.
void drop_repeated_ops(std::vector<program::Op>* ops);

}  // namespace meo::llm::detail
