// A tempo said with an adjective (docs/NATURAL_LANGUAGE.md, "The notes reader").
#include "notes_tempo.hpp"

#include <algorithm>

#include "nlp/nlp.hpp"
#include "notes_tokens.hpp"
#include "rule_reader.hpp"
#include "rule_words.hpp"

namespace meo::llm::detail {
namespace {

// +1 for a synset of haste or agitation, -1 for one of calm or slowness, 0 otherwise.
int tempo_of(const nlp::Synset& s) {
  for (const std::string& l : s.words) {
    if (is_one_of(l, {"agitated", "hurried", "fast", "quick"})) return 1;
    if (is_one_of(l, {"calm", "unagitated", "unhurried", "leisurely", "slow"})) return -1;
  }
  return 0;
}

// The tempo of an adjective's first two senses: the synset itself, or the head it is a satellite of.
int tempo_word(const std::string& x) {
  for (const std::string& base : nlp::base_forms(x, nlp::Pos::kAdj)) {
    for (const nlp::Synset& s : nlp::synsets(base, nlp::Pos::kAdj, 2)) {
      if (const int t = tempo_of(s)) return t;
      const long similar = std::count_if(s.pointers.begin(), s.pointers.end(),
                                         [](const nlp::Synset::Pointer& p) { return p.symbol == "&"; });
      if (similar != 1) continue;  // a head adjective has many; a satellite one, its head
      for (const auto& p : s.pointers)
        if (p.symbol == "&")
          if (const int t = tempo_of(nlp::synset_at(p.pos, p.offset))) return t;
    }
  }
  return 0;
}

}  // namespace

std::optional<Translation> read_tempo_adjective(const TranslationRequest& req) {
  const Words w = without_things_speed(tokenize(req.instruction), nullptr);  // not "a slow dolly in"
  if (w.empty() || w.size() > 24 || !nlp::wordnet_ready() || !find_parts(w).empty()) return std::nullopt;
  const bool of_motion = first_action(w) != Action::kNone ||
                         has_any(w, {"it", "its", "he", "she", "they", "motion", "movement", "everything", "make"});
  if (!of_motion) return std::nullopt;
  for (size_t i = 0; i < w.size(); ++i) {
    const std::string& x = w[i];
    if (x.size() < 4 || is_one_of(x, {"much", "more", "less", "very", "strong", "like", "make", "look", "looks"}))
      continue;
    const int t = tempo_word(x);
    if (t == 0) continue;
    // Asked for: "more calm", "calmer", "make it calm"; a state otherwise ("looks frantic", "not so").
    const std::string before = i > 0 ? w[i - 1] : "";
    const bool comparative = x.size() > 4 && x.compare(x.size() - 2, 2, "er") == 0;
    // The clause the word is in ("make more calm, not so frantic": two clauses, each its own).
    size_t a = i, b = i;
    while (a > 0 && w[a - 1] != ",") --a;
    while (b < w.size() && w[b] != ",") ++b;
    const Words clause(w.begin() + static_cast<long>(a), w.begin() + static_cast<long>(b));
    const bool asked = (before == "more" || comparative || before == "make" || before == "it") &&
                       !has_any(clause, {"too", "not", "so", "less", "looks", "seems", "feels", "is"});
    const int faster = asked ? t : -t;
    TranslationRequest r = req;
    r.instruction = faster > 0 ? "faster" : "slower";
    Reader reader(r);
    auto out = reader.read();
    if (!out.ok() || out->kind != Translation::Kind::kProgram) return std::nullopt;
    const std::string said = "read \"" + x +
                             "\" as a tempo (WordNet: " + (t > 0 ? "hurried or agitated" : "calm or slow") + ")" +
                             (asked ? "" : ", a state to undo");
    out->assumptions.insert(out->assumptions.begin(), said);
    out->message += "; " + said;
    return *out;
  }
  return std::nullopt;
}

}  // namespace meo::llm::detail
