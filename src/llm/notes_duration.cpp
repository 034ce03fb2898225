// Durations of a state (docs/NATURAL_LANGUAGE.md, "The notes reader").
#include "notes_duration.hpp"

#include <algorithm>

#include "nlp/concepts.hpp"
#include "nlp/nlp.hpp"
#include "rule_words.hpp"

namespace meo::llm::detail {

using Words = std::vector<std::string>;

namespace {

bool has_word(const Words& w, std::initializer_list<const char*> xs) {
  return std::any_of(w.begin(), w.end(), [&](const std::string& x) { return is_one_of(x, xs); });
}

// The phase phrase the note already says ("in the air", "at the bottom"), from its preposition on.
size_t phase_at(const Words& w) {
  for (size_t i = 0; i + 2 < w.size(); ++i) {
    if (is_one_of(w[i], {"in", "at", "on"}) && w[i + 1] == "the" &&
        is_one_of(w[i + 2], {"air", "bottom", "top", "crouch", "peak", "apex", "squat"}))
      return i;
  }
  return w.size();
}

}  // namespace

Words read_stay_longer(const Words& w, std::vector<std::string>* said) {
  const bool longer = has_word(w, {"longer"}) || (has_word(w, {"more"}) && has_word(w, {"time"}));
  const auto verb = std::find_if(w.begin(), w.end(), [](const std::string& x) {
    return is_one_of(x, {"stay", "stays", "remain", "remains", "keep", "keeps", "hold", "holds", "spend", "hang",
                         "hangs", "float", "floats"});
  });
  if (!longer || verb == w.end() || w.size() > 12) return w;
  // "and hang up there longer": a leading "and" only joins the note to the last one.
  if (has_word(Words(w.begin() + 1, w.end()),
               {"higher", "lower", "further", "faster", "slower", "straighter", "wider", "and", "but", "then"}))
    return w;
  Words out = {"linger"};
  const size_t at = phase_at(w);
  if (at < w.size()) {
    out.insert(out.end(), w.begin() + static_cast<long>(at), w.begin() + static_cast<long>(at + 3));
  } else if (is_one_of(*verb, {"hang", "hangs", "float", "floats"})) {
    out.insert(out.end(), {"in", "the", "air"});  // a body that hangs or floats is in the air
  } else if (has_word(w, {"up", "high", "raised", "aloft"})) {
    out.insert(out.end(), {"at", "the", "top"});
  } else if (has_word(w, {"down", "low", "bent", "crouched"})) {
    out.insert(out.end(), {"at", "the", "bottom"});
  } else {
    return w;
  }
  if (said) {
    std::string from;
    for (const auto& x : w) from += (from.empty() ? "" : " ") + x;
    said->push_back("read \"" + from + "\" as a pause: \"" + out[0] + " " + out[1] + " " + out[2] + " " + out[3] +
                    "\"");
  }
  return out;
}

namespace {

// +1 for a word that asks for more of a quantity, -1 for less, 0 for neither.
int more_or_less(const std::string& x) {
  if (is_one_of(x, {"more", "increase", "higher", "up", "greater"})) return 1;
  if (is_one_of(x, {"less", "reduce", "decrease", "lower", "cut", "drop", "down", "lessen"})) return -1;
  if (x.size() < 4) return 0;
  const std::string c = nlp::meaning_of(x).reads;
  if (c == "raise" || c == "higher") return 1;
  if (c == "lower" || c == "drop") return -1;
  return 0;
}

}  // namespace

Words read_speed_nouns(const Words& w, std::vector<std::string>* said) {
  Words out;
  size_t a = 0;
  for (size_t b = 0; b <= w.size(); ++b) {
    if (b < w.size() && !is_one_of(w[b], {",", "and", "but", "then"})) continue;
    Words clause(w.begin() + static_cast<long>(a), w.begin() + static_cast<long>(b));
    // The noun, not the verb "speed up" (which the grammar reads itself).
    bool noun = false;
    for (size_t i = 0; i < clause.size(); ++i)
      noun = noun || (is_one_of(clause[i], {"speed", "pace", "tempo"}) &&
                      !(i + 1 < clause.size() && is_one_of(clause[i + 1], {"up", "it", "things"})));
    int dir = 0;
    size_t at = clause.size();
    // Only a clause with the noun is read for its change word (WordNet opens on first use: not for
    // every note).
    for (size_t i = 0; noun && i < clause.size() && dir == 0; ++i) {
      dir = more_or_less(clause[i]);
      at = i;
    }
    if (noun && dir != 0 && find_parts(clause).empty()) {
      // The comparative takes the place of the change word and the noun; the rest ("at the end") stays.
      Words read = {dir > 0 ? "faster" : "slower"};
      for (size_t i = 0; i < clause.size(); ++i) {
        const bool det = i + 1 < clause.size() && is_one_of(clause[i], {"the", "his", "her", "its", "their"}) &&
                         is_one_of(clause[i + 1], {"speed", "pace", "tempo"});
        if (i != at && !det && !is_one_of(clause[i], {"speed", "pace", "tempo"})) read.push_back(clause[i]);
      }
      if (said) {
        std::string from, to;
        for (const auto& x : clause) from += (from.empty() ? "" : " ") + x;
        for (const auto& x : read) to += (to.empty() ? "" : " ") + x;
        said->push_back("read \"" + from + "\" as \"" + to + "\"");
      }
      clause = read;
    }
    out.insert(out.end(), clause.begin(), clause.end());
    if (b < w.size()) out.push_back(w[b]);
    a = b + 1;
  }
  return out;
}

}  // namespace meo::llm::detail
