// Undo said in other words (docs/NATURAL_LANGUAGE.md, "The notes reader", undo).
#include "notes_undo.hpp"

#include <algorithm>

#include "nlp/nlp.hpp"
#include "rule_reader.hpp"
#include "rule_text.hpp"
#include "rule_words.hpp"

namespace meo::llm::detail {
namespace {

bool throws_away(const nlp::Synset& s) {
  return std::any_of(s.words.begin(), s.words.end(), [](const std::string& l) {
    return is_one_of(l, {"discard", "undo", "revert", "abandon", "get_rid_of", "throw_away"});
  });
}

bool lemma_discards(const std::string& lemma) {
  for (const nlp::Synset& s : nlp::synsets(lemma, nlp::Pos::kVerb, 3)) {
    if (throws_away(s)) return true;
    // "ditch": a kind of discarding ("chuck, ditch: throw away" is under discard).
    for (const auto& ptr : s.pointers)
      if (ptr.symbol == "@" && throws_away(nlp::synset_at(ptr.pos, ptr.offset))) return true;
  }
  return false;
}

}  // namespace

bool discards(const std::vector<std::string>& w, size_t i) {
  if (i >= w.size() || w[i].size() < 3 || !nlp::wordnet_ready() || !find_parts({w[i]}).empty()) return false;
  for (const std::string& base : nlp::base_forms(w[i], nlp::Pos::kVerb)) {
    // The particle may follow the object: "throw that away", "chuck it all out".
    for (size_t k = i + 1; k < w.size() && k <= i + 3; ++k)
      if (is_one_of(w[k], {"away", "out"}) && lemma_discards(base + "_" + w[k])) return true;
    if (lemma_discards(base)) return true;
  }
  return false;
}

bool names_no_edit(const std::string& x) {
  if (x == ",") return true;
  // "the earlier take", "the nicer one": a comparative that is no direction or speed picks a version.
  const bool speed = is_one_of(x, {"faster", "slower", "quicker"});
  const auto bases = nlp::base_forms(x, nlp::Pos::kAdj);
  if (!speed && !has_direction({x}) && std::any_of(bases.begin(), bases.end(), [&](const std::string& b) {
        return b != x && x.size() > 4 && x.compare(x.size() - 2, 2, "er") == 0;
      }))
    return true;
  return find_parts({x}).empty() && !has_direction({x}) && action_of(x) == Action::kNone && !is_verb(x) &&
         !grammar_form(x);
}

}  // namespace meo::llm::detail
