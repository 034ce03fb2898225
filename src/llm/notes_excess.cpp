// Too much and too little (docs/NATURAL_LANGUAGE.md, "The notes reader"): the fix for a degree the
// grammar does not read itself, through the word's WordNet concept.
#include "notes_excess.hpp"

#include <algorithm>

#include "nlp/concepts.hpp"
#include "nlp/nlp.hpp"
#include "notes_negation.hpp"
#include "rule_words.hpp"

namespace meo::llm::detail {

using Words = std::vector<std::string>;

// The fix for "too <word>" where the grammar does not read the degree itself ("too extended" ->
// "bent", "too raised" -> "lower", "too hurried" -> "slower"): the opposite of the word's WordNet
// concept; "" when it has none, or when the grammar reads "too <word>" on its own.
static std::string fix_for_excess(const std::string& x) {
  if (is_one_of(x, {"much",  "far",   "bouncy", "springy", "jerky",   "floaty",  "cartoony", "loose",
                    "tight", "heavy", "big",    "small",   "stiff",   "rigid",   "straight", "bent",
                    "high",  "low",   "wide",   "narrow",  "hunched", "upright", "deep",     "shallow",
                    "fast",  "slow",  "quick",  "quickly", "slowly",  "short",   "long"}))
    return "";
  if (!degree_after_too(x) && !is_one_of(x, {"higher", "lower", "faster", "slower", "wider", "further", "closer"}))
    return "";
  const nlp::Meaning m = nlp::meaning_of(x);
  if (m.reads.empty()) return "";
  // One word the grammar reads: a verb concept's opposite ("slow down") as its comparative.
  for (const nlp::Concept& c : nlp::concepts()) {
    if (c.reads != m.reads || *c.opposite == '\0' || c.pos == nlp::Pos::kNoun) continue;
    const std::string opposite = c.opposite;
    if (opposite == "slow down") return "slower";
    if (opposite == "speed up") return "faster";
    if (opposite.find(' ') == std::string::npos) return opposite;
  }
  return "";
}

// "the knee doesn't bend enough", "the arms barely swing": too little of a change asks for more of
// it, not for its opposite. The clause without its negation and "enough", with "more"; false when the
// clause says neither.
bool not_enough(const Words& clause, Words* out) {
  // "barely" describes what the motion does ("the knee barely bends", "the arms barely swing"): a
  // subject before it, or a verb after it that is not its base form; "barely bend the knee" is an
  // order for a small bend, not a complaint.
  bool scant = false;
  for (size_t i = 0; i < clause.size() && !scant; ++i) {
    if (!is_one_of(clause[i], {"barely", "hardly", "scarcely"})) continue;
    const bool subject = std::any_of(clause.begin(), clause.begin() + static_cast<long>(i), [](const std::string& x) {
      return is_one_of(x, {"the", "he", "she", "they", "it", "his", "her", "its", "their", "my", "your"});
    });
    const auto bases =
        i + 1 < clause.size() ? nlp::base_forms(clause[i + 1], nlp::Pos::kVerb) : std::vector<std::string>{};
    scant = subject || (!bases.empty() && bases[0] != clause[i + 1]);
  }
  const bool enough = std::find(clause.begin(), clause.end(), "enough") != clause.end() &&
                      std::any_of(clause.begin(), clause.end(), [](const std::string& x) {
                        return is_one_of(x, {"dont", "doesnt", "didnt", "not", "isnt", "arent", "never"});
                      });
  if (!scant && !enough) return false;
  out->clear();
  for (size_t i = 0; i < clause.size(); ++i) {
    const std::string& x = clause[i];
    if (is_one_of(x, {"dont", "doesnt", "didnt", "not", "isnt", "arent", "never", "do", "does", "enough", "barely",
                      "hardly", "scarcely"}))
      continue;
    // "barely bends": the verb's base form, as an order ("bend ... more").
    const bool after_scant = i > 0 && is_one_of(clause[i - 1], {"barely", "hardly", "scarcely"});
    const auto bases = after_scant ? nlp::base_forms(x, nlp::Pos::kVerb) : std::vector<std::string>{};
    out->push_back(bases.empty() ? x : bases[0]);
  }
  if (std::find(out->begin(), out->end(), "more") == out->end()) out->push_back("more");
  return true;
}

// "he leans too far forward", "the body tilts back too much": a lean that goes too far in a direction
// asks for a lean the other way. False when `w` has no such lean.
static bool lean_too_far(Words* w, std::vector<std::string>* said) {
  Words& x = *w;
  if (x.empty() || !is_one_of(x[0], {"he", "she", "they", "the", "his", "her", "its"})) return false;
  for (size_t i = 1; i < x.size(); ++i) {
    if (!is_one_of(x[i], {"leans", "tilts", "tips", "leaning", "tilting"})) continue;
    size_t dir = x.size(), degree = x.size();
    for (size_t k = i + 1; k < x.size() && k <= i + 4; ++k) {
      if (is_one_of(x[k], {"forward", "forwards", "back", "backward", "backwards"})) dir = k;
      if (is_one_of(x[k], {"too", "so"}) && k + 1 < x.size() && is_one_of(x[k + 1], {"much", "far"})) degree = k;
    }
    if (dir == x.size() || degree == x.size()) return false;
    const bool forward = x[dir].rfind("forward", 0) == 0;
    if (said)
      said->push_back("read \"" + x[i] + " too far " + x[dir] + "\" as \"lean " + (forward ? "back" : "forward") +
                      "\"");
    Words out(x.begin(), x.begin() + static_cast<long>(i));
    out.push_back("lean");
    out.push_back(forward ? "back" : "forward");
    for (size_t k = i + 1; k < x.size(); ++k)
      if (k != dir && k != degree && k != degree + 1) out.push_back(x[k]);
    x = out;
    return true;
  }
  return false;
}

// "too much slow" -> "too slow"; then "too <word>" as the opposite of the word's concept where the
// grammar has no reading of its own (fix_for_excess), unless the note is negated.
void read_excess(Words* words, std::vector<std::string>* said) {
  Words& out = *words;
  const bool negated = says_no(out);
  for (size_t i = 0; i + 2 < out.size(); ++i)
    if (out[i] == "too" && out[i + 1] == "much" && degree_after_too(out[i + 2]) && out[i + 2] != "more")
      out.erase(out.begin() + static_cast<long>(i + 1));
  for (size_t i = 0; i + 1 < out.size() && !negated; ++i) {
    if (!is_one_of(out[i], {"too", "so"})) continue;
    const std::string fix = fix_for_excess(out[i + 1]);
    if (fix.empty()) continue;
    if (said) said->push_back("read \"" + out[i] + " " + out[i + 1] + "\" as \"" + fix + "\"");
    out.erase(out.begin() + static_cast<long>(i));
    out[i] = fix;
  }
}

// Notes the description stage leaves to others or reads on its own: too little ("the knee barely
// bends", read by read_negation() as more of it) as said, and a lean too far (lean_too_far).
std::optional<Words> read_early(const Words& w, std::vector<std::string>* said) {
  if (has_any(w, {"barely", "hardly", "scarcely", "enough"})) return w;
  if (Words lean = w; lean_too_far(&lean, said)) return lean;
  return std::nullopt;
}

// "the head drops too much": the degree after a problem's verb at `i` says how much of the problem
// there is, and the fix put there already answers it.
void drop_degree(Words* out, size_t i) {
  if (i + 2 < out->size() && is_one_of((*out)[i + 1], {"too", "so"}) &&
      is_one_of((*out)[i + 2], {"much", "far", "often"}))
    out->erase(out->begin() + static_cast<long>(i + 1), out->begin() + static_cast<long>(i + 3));
}

}  // namespace meo::llm::detail
