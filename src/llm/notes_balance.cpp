// Balance and the leg that bears the weight (docs/NATURAL_LANGUAGE.md, "The notes reader").
#include "notes_balance.hpp"

#include <algorithm>

#include "nlp/nlp.hpp"
#include "rule_words.hpp"

namespace meo::llm::detail {

using Words = std::vector<std::string>;

namespace {

bool falling_synset(const nlp::Synset& s) {
  return std::any_of(s.words.begin(), s.words.end(), [](const std::string& l) {
    return is_one_of(l, {"fall", "topple", "tumble", "tip_over", "keel_over", "fall_over"});
  });
}

// Whether w[i] is a verb of falling (with "over" after it, its phrasal verb's senses too).
bool falls(const Words& w, size_t i) {
  if (w[i].size() < 3 || !find_parts({w[i]}).empty() || !nlp::wordnet_ready()) return false;
  for (const std::string& base : nlp::base_forms(w[i], nlp::Pos::kVerb)) {
    if (i + 1 < w.size() && w[i + 1] == "over")
      for (const nlp::Synset& s : nlp::synsets(base + "_over", nlp::Pos::kVerb, 2))
        if (falling_synset(s)) return true;
    for (const nlp::Synset& s : nlp::synsets(base, nlp::Pos::kVerb, 1))
      if (falling_synset(s)) return true;
  }
  return false;
}

std::string joined(const Words& w) {
  std::string s;
  for (const auto& x : w) s += (s.empty() ? "" : " ") + x;
  return s;
}

// The clause read as a fall to undo, or itself.
Words undo_fall(const Words& c, std::vector<std::string>* said) {
  for (size_t i = 1; i < c.size(); ++i) {
    if (!falls(c, i)) continue;
    int way = 0;  // +1 forward, -1 backward
    for (size_t k = i + 1; k < c.size() && k <= i + 3; ++k) {
      if (is_one_of(c[k], {"forward", "forwards", "over"}) && way == 0) way = c[k] == "over" ? 0 : 1;
      if (is_one_of(c[k], {"backward", "backwards"})) way = -1;
    }
    if (way == 0) return c;
    const Words fix = way > 0 ? Words{"lean", "back"} : Words{"lean", "forward"};
    if (said) said->push_back("read \"" + joined(c) + "\" as \"" + joined(fix) + "\" (a fall to undo)");
    return fix;
  }
  return c;
}

// "the leg he stands on" -> "the standing leg".
bool standing_limb(Words* w, std::vector<std::string>* said) {
  Words& x = *w;
  for (size_t i = 0; i + 3 < x.size(); ++i) {
    if (!is_one_of(x[i], {"leg", "foot", "knee", "hip"})) continue;
    size_t k = i + 1;
    if (is_one_of(x[k], {"that", "which"})) ++k;
    if (k >= x.size() || !is_one_of(x[k], {"he", "she", "they", "hes", "shes", "theyre"})) continue;
    ++k;
    if (k < x.size() && is_one_of(x[k], {"is", "are", "s"})) ++k;
    if (k + 1 >= x.size() || !is_one_of(x[k], {"stand", "stands", "standing", "balances", "balancing", "balance"}) ||
        x[k + 1] != "on")
      continue;
    if (said) said->push_back("read \"" + x[i] + " ... " + x[k] + " on\" as \"the standing " + x[i] + "\"");
    const std::string part = x[i];
    x.erase(x.begin() + static_cast<long>(i), x.begin() + static_cast<long>(k + 2));
    x.insert(x.begin() + static_cast<long>(i), {"standing", part});
    return true;
  }
  return false;
}

// "the standing leg is locked", "his elbows look locked": a joint said to be locked is held straight,
// the problem "too stiff" (an order "keep the knee locked" has no verb of state before it).
bool locked_state(Words* w, std::vector<std::string>* said) {
  Words& x = *w;
  for (size_t i = 1; i < x.size(); ++i) {
    if (!is_one_of(x[i], {"lock", "locked"}) || !is_one_of(x[i - 1], {"is", "are", "looks", "look", "seems", "stays"}))
      continue;
    const auto parts = find_parts(Words(x.begin(), x.begin() + static_cast<long>(i)));
    const bool limb = std::any_of(parts.begin(), parts.end(), [](const PartRef& p) {
      return p.part == Part::kKnee || p.part == Part::kElbow || is_one_of(p.word, {"leg", "legs", "arm", "arms"});
    });
    if (!limb) continue;
    if (said) said->push_back("read \"" + x[i - 1] + " " + x[i] + "\" as \"is too stiff\"");
    x[i - 1] = "is";
    x[i] = "stiff";
    x.insert(x.begin() + static_cast<long>(i), "too");
    return true;
  }
  return false;
}

}  // namespace

Words read_balance(const Words& words, std::vector<std::string>* said) {
  Words w = words;
  while (standing_limb(&w, said)) {
  }
  locked_state(&w, said);
  Words out;
  size_t a = 0;
  for (size_t b = 0; b <= w.size(); ++b) {
    if (b < w.size() && !is_one_of(w[b], {",", "and", "but", "then"})) continue;
    const Words c = undo_fall(Words(w.begin() + static_cast<long>(a), w.begin() + static_cast<long>(b)), said);
    out.insert(out.end(), c.begin(), c.end());
    if (b < w.size()) out.push_back(w[b]);
    a = b + 1;
  }
  return out;
}

}  // namespace meo::llm::detail
