// A part's level (docs/NATURAL_LANGUAGE.md, "The notes reader").
#include "notes_levels.hpp"

#include "rule_text.hpp"
#include "rule_words.hpp"

namespace meo::llm::detail {

using Words = std::vector<std::string>;

Words read_levels(const Words& words, std::vector<std::string>* said) {
  Words w = words;
  for (size_t i = 1; i < w.size(); ++i) {
    if (!is_one_of(w[i], {"level", "height", "high"})) continue;
    const auto level = find_parts({w[i - 1]});
    if (level.empty() || level.front().part == Part::kGround) continue;
    size_t from = i - 1;
    // The preposition before the level ("at", "to", "like"), not the way: "up to head level" keeps "up".
    while (from > 0 && is_one_of(w[from - 1], {"at", "to", "around", "about", "near", "by", "the", "like"})) --from;
    // The clause's other words, to see whether they say the way and name the moved part.
    Words rest(w.begin(), w.begin() + static_cast<long>(from));
    rest.insert(rest.end(), w.begin() + static_cast<long>(i + 1), w.end());
    if (find_parts(rest).empty() && first_action(rest) == Action::kNone) continue;  // nothing moved
    const bool way = has_direction(rest);
    const bool above = level.front().part == Part::kHead || level.front().part == Part::kShoulder;
    if (!way && !above) continue;
    if (said) said->push_back("read \"" + w[i - 1] + " " + w[i] + "\" as how high" + (way ? "" : ": \"higher\""));
    w.erase(w.begin() + static_cast<long>(from), w.begin() + static_cast<long>(i + 1));
    if (!way) w.insert(w.begin() + static_cast<long>(from), "higher");
    i = from;
  }
  return w;
}

}  // namespace meo::llm::detail
