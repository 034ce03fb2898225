// Durations of a state (docs/NATURAL_LANGUAGE.md, "The notes reader").
#include "notes_duration.hpp"

#include <algorithm>
#include <cstdio>

#include "nlp/concepts.hpp"
#include "nlp/nlp.hpp"
#include "rule_reader.hpp"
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
  return rewrite_each_clause(w, [&](Words& clause) {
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
        const std::string from = join(clause), to = join(read);
        said->push_back("read \"" + from + "\" as \"" + to + "\"");
      }
      clause = read;
    }
  });
}

}  // namespace meo::llm::detail

namespace meo::llm::detail {

namespace {

// The number of seconds said right before "second(s)" / "sec(s)" at tokens[i]: "2", "0.5" (the
// tokenizer keeps "0 , 5"), "two", "a couple of", "half a", "a" / "one"; 0 when none is said.
double seconds_before(const Words& t, size_t i) {
  static const std::pair<const char*, double> kNumbers[] = {{"one", 1},    {"a", 1},      {"an", 1},     {"two", 2},
                                                            {"three", 3},  {"four", 4},   {"five", 5},   {"few", 3},
                                                            {"half", 0.5}, {"couple", 2}, {"several", 3}};
  size_t j = i;
  while (j > 0 && is_one_of(t[j - 1], {"of", "like", "about", "around", "maybe", "good", "full", "whole"})) --j;
  if (j == 0) return 0;
  const std::string& x = t[j - 1];
  const auto digits = [](const std::string& s) {
    return !s.empty() && std::all_of(s.begin(), s.end(), [](char c) { return c >= '0' && c <= '9'; });
  };
  if (digits(x)) {
    // "0.5 seconds": the tokens "0" "," "5".
    if (j >= 3 && t[j - 2] == "," && digits(t[j - 3])) return std::stod(t[j - 3] + "." + x);
    return std::stod(x);
  }
  // "half a second": the "a" is the second's own article.
  if (is_one_of(x, {"a", "an"}) && j >= 2 && t[j - 2] == "half") return 0.5;
  for (const auto& [word, n] : kNumbers)
    if (x == word) return n;
  return 0;
}

}  // namespace

std::string size_pause_by_seconds(const std::string& note, std::vector<program::Op>* ops) {
  const Words t = tokenize(note);
  double seconds = 0;
  for (size_t i = 0; i < t.size() && seconds == 0; ++i)
    if (is_one_of(t[i], {"second", "seconds", "sec", "secs"})) seconds = seconds_before(t, i);
  if (seconds <= 0) return "";
  // The amount whose hold is nearest (0.5 s, 1 s, 2 s), measured as a ratio: 0.7 s is slightly, 1.5 s a_lot.
  const std::string amount = seconds < 0.71 ? "slightly" : seconds < 1.42 ? "normal" : "a_lot";
  bool sized = false;
  for (program::Op& op : *ops) {
    if (op.kind != program::OpKind::kChangeSpeed || op.speed != "pause" || op.end) continue;
    op.amount = amount;
    sized = true;
  }
  if (!sized) return "";
  char said[96];
  std::snprintf(said, sizeof said, "a pause of %.1f s is held as the %s pause (0.5 s, 1 s or 2 s)", seconds,
                amount == "slightly" ? "short"
                : amount == "a_lot"  ? "long"
                                     : "usual");
  return said;
}

}  // namespace meo::llm::detail
