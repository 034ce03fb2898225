// The length of the wind-up (docs/NATURAL_LANGUAGE.md, "The notes reader").
#include "notes_windup.hpp"

#include <algorithm>

#include "nlp/nlp.hpp"
#include "rule_words.hpp"

namespace meo::llm::detail {

using Words = std::vector<std::string>;

namespace {

// The words of animation for the movement that prepares an action (the principle of anticipation);
// "wind up" after a determiner is the noun ("the wind-up" is tokenized "the wind up").
size_t preparation_at(const Words& w) {
  for (size_t i = 0; i < w.size(); ++i) {
    if (is_one_of(w[i], {"windup", "windups", "anticipation", "preparation", "prep", "startup", "setup"})) return i;
    if (w[i] == "wind" && i + 1 < w.size() && w[i + 1] == "up" &&
        (i == 0 || is_one_of(w[i - 1], {"the", "his", "her", "its", "that", "this", "a", "no", "more", "less"})))
      return i;
  }
  return w.size();
}

// Whether a sense of the verb `x` (or of its phrasal verb with the particle after it, "draw out",
// "cut short") is among `to`'s in WordNet: lengthen / prolong, or shorten / abbreviate.
bool verb_means(const Words& w, size_t i, std::initializer_list<const char*> to) {
  const auto hit = [&](const std::string& lemma) {
    for (const nlp::Synset& s : nlp::synsets(lemma, nlp::Pos::kVerb, 3))
      if (std::any_of(s.words.begin(), s.words.end(), [&](const std::string& l) { return is_one_of(l, to); }))
        return true;
    return false;
  };
  for (const std::string& base : nlp::base_forms(w[i], nlp::Pos::kVerb)) {
    for (size_t k = i + 1; k < w.size() && k <= i + 4; ++k)
      if (is_one_of(w[k], {"out", "short", "down", "back"}) && hit(base + "_" + w[k])) return true;
    if (hit(base)) return true;
  }
  return false;
}

// +1 when the clause asks the preparation to take longer, -1 shorter, 0 when it says no length. The
// length and speed adjectives are a closed class; "too long" is the problem, so its fix is shorter.
int longer_or_shorter(const Words& c) {
  for (size_t i = 0; i < c.size(); ++i) {
    const std::string& x = c[i];
    const bool too = i > 0 && c[i - 1] == "too";
    if (is_one_of(x, {"long", "slow", "drawn", "lengthy"}) && too) return -1;
    if (is_one_of(x, {"short", "quick", "fast", "rushed", "abrupt"}) && too) return 1;
    if (is_one_of(x, {"longer", "slower", "more", "bigger", "no", "barely"})) return 1;
    if (is_one_of(x, {"shorter", "quicker", "faster", "snappier", "tighter", "less", "smaller"})) return -1;
    if (x == "short" && i > 0) return -1;  // "cut it short", "keep it short"
    if (x.size() < 3 || !nlp::wordnet_ready()) continue;
    if (verb_means(c, i, {"lengthen", "prolong", "protract"})) return 1;
    if (verb_means(c, i,
                   {"shorten", "abbreviate", "truncate", "curtail", "cut_short", "reduce", "cut_back", "cut_down"}))
      return -1;
  }
  return 0;
}

// The action the preparation leads into, as the grammar names it, or "" when neither says one.
std::string action_word(const Words& note, const Words& context) {
  for (const Words* w : {&note, &context}) {
    switch (first_action(*w)) {
      case Action::kKick:
        return "kick";
      case Action::kPunch:
        return "punch";
      case Action::kJump:
        return "jump";
      case Action::kSquat:
        return "squat";
      case Action::kWave:
        return "wave";
      default:
        break;
    }
  }
  return "";
}

}  // namespace

Words read_windup_length(const Words& w, const Words& context, std::vector<std::string>* said) {
  Words out;
  size_t a = 0;
  for (size_t b = 0; b <= w.size(); ++b) {
    if (b < w.size() && !is_one_of(w[b], {",", "and", "but", "then"})) continue;
    Words clause(w.begin() + static_cast<long>(a), w.begin() + static_cast<long>(b));
    const size_t at = preparation_at(clause);
    const int way = at < clause.size() && find_parts(clause).empty() ? longer_or_shorter(clause) : 0;
    if (way != 0) {
      const std::string action = action_word(clause, context);
      // The degree stays with the speed ("draw out the wind-up a bit": a bit slower).
      Words read;
      for (size_t i = 0; i < clause.size(); ++i) {
        if (!is_one_of(clause[i], {"bit", "tad", "touch", "little", "lot", "slightly", "much", "way"})) continue;
        if (i > 0 && clause[i - 1] == "a") read.push_back("a");
        read.push_back(clause[i]);
      }
      read.push_back(way > 0 ? "slower" : "faster");
      if (action.empty())
        read.insert(read.end(), {"at", "the", "start"});
      else
        read.insert(read.end(), {"before", "the", action});
      if (said) {
        std::string from, to;
        for (const auto& x : clause) from += (from.empty() ? "" : " ") + x;
        for (const auto& x : read) to += (to.empty() ? "" : " ") + x;
        said->push_back("read \"" + from + "\" as \"" + to + "\" (the wind-up is the stretch before the action)");
      }
      clause = read;
    }
    out.insert(out.end(), clause.begin(), clause.end());
    // "cut the wind-up short and kick higher": the time read here is this clause's own, so the next
    // clause is joined by a comma, which shares no time ("and" would give it "before the kick" too).
    if (b < w.size()) out.push_back(way != 0 ? "," : w[b]);
    a = b + 1;
  }
  return out;
}

}  // namespace meo::llm::detail
