// Verbs of lessening (docs/NATURAL_LANGUAGE.md, "The notes reader", the negation stage): "ease off
// on how high", "tone down the knee bend" ask for less, which the negation stage then reads.
#include "notes_lessen.hpp"

#include "nlp/nlp.hpp"
#include "rule_words.hpp"

namespace meo::llm::detail {
namespace {

using Words = std::vector<std::string>;

bool ends_clause(const std::string& x) { return is_one_of(x, {",", "and", "but", "then"}); }

// Whether a verb, with the particle after it ("ease off", "tone down", "cut back"), is a kind of
// lessening in WordNet: its first two senses reach decrease, lessen or soften within two steps.
bool lessening(const std::string& verb, const std::string& particle) {
  if (verb.size() < 3 || !find_parts({verb}).empty()) return false;
  const auto bases = nlp::base_forms(verb, nlp::Pos::kVerb);
  if (bases.empty()) return false;
  const std::string phrasal = bases[0] + "_" + particle;
  const std::string lemma =
      !particle.empty() && !nlp::synsets(phrasal, nlp::Pos::kVerb, 1).empty() ? phrasal : bases[0];
  if (lemma == bases[0] && !particle.empty() && is_one_of(particle, {"off", "down", "back", "up"})) return false;
  for (const char* kind : {"decrease", "lessen", "soften"})
    if (nlp::reaches_hypernym(lemma, nlp::Pos::kVerb, kind, 2, 2, 8)) return true;
  return false;
}

// "ease off on how high the hand comes up" -> "less high the hand comes up", "tone down the knee
// bend" -> "less knee bend": a verb of lessening before a degree ("how" high) or a change said as
// a noun ("the knee bend") asks for less of it, which the negation below reads.
}  // namespace

Words lessen_words(const Words& w, std::vector<std::string>* said) {
  Words out = w;
  for (size_t i = 0; i < out.size(); ++i) {
    if (i > 0 && !ends_clause(out[i - 1])) continue;  // the order's verb starts its clause
    size_t k = i + 1;
    const std::string particle = k < out.size() && is_one_of(out[k], {"off", "down", "back", "up"}) ? out[k++] : "";
    if (k < out.size() && is_one_of(out[k], {"on", "of"})) ++k;
    if (k + 1 >= out.size() || !is_one_of(out[k], {"how", "the"})) continue;
    const bool noun = out[k] == "the" && (!find_parts({out[k + 1]}).empty() || out[k + 1] == "bend");
    if (!(out[k] == "how" || noun) || !lessening(out[i], particle)) continue;
    if (said)
      said->push_back("read \"" + out[i] + (particle.empty() ? "" : " " + particle) +
                      "\" as \"less\" (WordNet: a kind of lessening)");
    out.erase(out.begin() + static_cast<long>(i), out.begin() + static_cast<long>(k + 1));
    out.insert(out.begin() + static_cast<long>(i), "less");
  }
  return out;
}

}  // namespace meo::llm::detail
