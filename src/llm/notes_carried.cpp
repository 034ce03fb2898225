// A middle joint moved as a whole (docs/NATURAL_LANGUAGE.md, "The notes reader").
#include "notes_carried.hpp"

#include <algorithm>

#include "rule_text.hpp"

namespace meo::llm::detail {

const char* knee_by_hip(const Frame& f) {
  const Words& w = f.words;
  // "like knee height", "down to the knee": a knee that is a level or a place is not the part moved.
  const bool knee = std::any_of(f.parts.begin(), f.parts.end(), [&](const PartRef& p) {
    if (p.part != Part::kKnee || p.index < 0) return false;
    const auto i = static_cast<size_t>(p.index);
    const bool level = i + 1 < w.size() && is_any(w[i + 1], {"height", "level", "high", "length"});
    const bool place = i > 0 && is_any(w[i - 1], {"to", "at", "like", "below", "above", "under", "past", "near", "by"});
    return !level && !place;
  });
  const bool other = std::any_of(f.parts.begin(), f.parts.end(),
                                 [](const PartRef& p) { return p.part != Part::kKnee && p.part != Part::kGround; });
  const Words& m = w;
  // Bending or straightening the knee turns the knee itself (the grammar's own reading).
  if (!knee || other ||
      has_any(m, {"bend", "bent", "bending", "straighten", "straight", "straighter", "flex", "extend", "lock", "locked",
                  "soft", "softer", "stiff", "tuck", "up", "higher", "raise", "lift", "chest"}))
    return nullptr;
  if (has_any(m, {"down", "lower", "back", "backward", "backwards"})) return "extend";
  if (has_any(m, {"out", "outward", "outwards", "wider", "apart"})) return "abduct";
  if (has_any(m, {"in", "inward", "inwards", "together", "narrower"})) return "adduct";
  return nullptr;
}

}  // namespace meo::llm::detail
