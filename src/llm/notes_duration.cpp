// Durations of a state (docs/NATURAL_LANGUAGE.md, "The notes reader").
#include "notes_duration.hpp"

#include <algorithm>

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
    return is_one_of(x, {"stay", "stays", "remain", "remains", "keep", "keeps", "hold", "holds", "spend"});
  });
  if (!longer || verb == w.end() || w.size() > 12) return w;
  if (has_word(w, {"higher", "lower", "further", "faster", "slower", "straighter", "wider", "and", "but", "then"}))
    return w;
  Words out = {"linger"};
  const size_t at = phase_at(w);
  if (at < w.size()) {
    out.insert(out.end(), w.begin() + static_cast<long>(at), w.begin() + static_cast<long>(at + 3));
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

}  // namespace meo::llm::detail
