// The writer's reasons (docs/NATURAL_LANGUAGE.md, "The notes reader").
#include "notes_reasons.hpp"

#include <algorithm>

#include "nlp/nlp.hpp"
#include "rule_text.hpp"
#include "rule_words.hpp"

namespace meo::llm::detail {

using Words = std::vector<std::string>;

namespace {

std::string joined(const Words& w, size_t a, size_t b) {
  std::string s;
  for (size_t i = a; i < b && i < w.size(); ++i) s += (s.empty() ? "" : " ") + w[i];
  return s;
}

// Whether the words ask a change: an order verb of the grammar, a direction or comparative of place,
// an action, or a body part.
bool asks(const Words& w) {
  return std::any_of(w.begin(), w.end(), [](const std::string& x) { return is_verb(x); }) || has_direction(w) ||
         first_action(w) != Action::kNone || !find_parts(w).empty();
}

// A subject that is another person than the one who moves: an indefinite pronoun of persons, or a
// noun whose first WordNet sense is a person ("director", "client", "coach"), after "the" / "my".
bool other_person(const Words& c) {
  if (c.empty()) return false;
  if (is_one_of(c[0], {"nobody", "noone", "everyone", "everybody", "anyone", "anybody", "people"})) return true;
  if (c.size() >= 2 && c[0] == "no" && c[1] == "one") return true;
  if (c.size() < 3 || !is_one_of(c[0], {"the", "my", "our", "your"}) || !find_parts({c[1]}).empty()) return false;
  for (const std::string& base : nlp::base_forms(c[1], nlp::Pos::kNoun))
    if (nlp::reaches_hypernym(base, nlp::Pos::kNoun, "person", 1, 6, 4)) return true;
  return false;
}

// "look like robot", "it reads like a nod": a clause that only compares the motion to something
// says what is wrong, beside an order that says what to do.
bool only_compares(const Words& c) {
  size_t i = 0;
  if (i < c.size() && is_one_of(c[i], {"it", "that", "this", "he", "she", "hes", "shes", "its", "thats"})) ++i;
  if (i + 1 >= c.size() || !is_one_of(c[i], {"looks", "look", "seems", "seem", "feels", "feel", "reads", "read"}) ||
      c[i + 1] != "like")
    return false;
  return find_parts(c).empty() && !has_direction(c);
}

}  // namespace

Words drop_reasons(const Words& w, std::vector<std::string>* said) {
  if (!nlp::wordnet_ready()) return w;
  // The clauses, split at commas (a full stop is one too).
  std::vector<std::pair<size_t, size_t>> clauses;
  for (size_t a = 0, b = 0; b <= w.size(); ++b) {
    if (b < w.size() && w[b] != ",") continue;
    if (b > a) clauses.push_back({a, b});
    a = b + 1;
  }
  std::vector<bool> drop(w.size(), false);
  for (const auto& span : clauses) {
    const size_t a = span.first, b = span.second;  // (no structured binding: a lambda below uses `a`)
    const Words c(w.begin() + static_cast<long>(a), w.begin() + static_cast<long>(b));
    // "because ...", "cuz ...", "since the target is far": from the reason word to the clause's end.
    for (size_t i = 1; i < c.size(); ++i) {
      const bool since = c[i] == "since" && i + 1 < c.size() &&
                         is_one_of(c[i + 1], {"the", "he", "she", "it", "its", "hes", "shes", "they", "we", "i", "this",
                                              "that", "his", "her", "there", "theres"});
      if (!since && !is_one_of(c[i], {"because", "cuz", "coz", "cos"})) continue;
      if (!asks(Words(c.begin(), c.begin() + static_cast<long>(i)))) break;  // the reason holds the change
      if (said) said->push_back("read \"" + joined(c, i, c.size()) + "\" as the writer's reason");
      std::fill(drop.begin() + static_cast<long>(a + i), drop.begin() + static_cast<long>(b), true);
      break;
    }
    if (clauses.size() < 2 || (!other_person(c) && !only_compares(c))) continue;
    // Another clause must still ask a change.
    const bool rest = std::any_of(clauses.begin(), clauses.end(), [&](const std::pair<size_t, size_t>& o) {
      return o.first != a &&
             asks(Words(w.begin() + static_cast<long>(o.first), w.begin() + static_cast<long>(o.second)));
    });
    if (!rest) continue;
    if (said) said->push_back("read \"" + joined(c, 0, c.size()) + "\" as the writer's reason");
    std::fill(drop.begin() + static_cast<long>(a), drop.begin() + static_cast<long>(b), true);
  }
  Words out;
  for (size_t i = 0; i < w.size(); ++i) {
    if (drop[i]) continue;
    if (w[i] == "," && (out.empty() || out.back() == ",")) continue;
    out.push_back(w[i]);
  }
  while (!out.empty() && out.back() == ",") out.pop_back();
  return out.empty() ? w : out;
}

}  // namespace meo::llm::detail
