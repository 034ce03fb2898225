// A joint's movement said as a noun (docs/NATURAL_LANGUAGE.md, "The notes reader").
#include "notes_nominal.hpp"

#include <algorithm>

#include "nlp/nlp.hpp"
#include "rule_reader.hpp"
#include "rule_text.hpp"
#include "rule_words.hpp"

namespace meo::llm::detail {

using Words = std::vector<std::string>;

namespace {

// "straighten" or "bend" for a noun whose sense about a limb or a joint WordNet derives (its '+'
// pointer) from extend / straighten or flex / bend; "" otherwise. The grammar's own nouns keep theirs.
std::string verb_of_noun(const std::string& x) {
  if (x.size() < 6 || !find_parts({x}).empty() || is_verb(x) || !nlp::wordnet_ready()) return "";
  // A word that is a verb too ("stretch the arms out") is read as the verb it is.
  const auto verbs = nlp::base_forms(x, nlp::Pos::kVerb);
  if (std::find(verbs.begin(), verbs.end(), x) != verbs.end()) return "";
  for (const std::string& base : nlp::base_forms(x, nlp::Pos::kNoun)) {
    for (const nlp::Synset& s : nlp::synsets(base, nlp::Pos::kNoun, 10)) {
      // Only a sense about the body: its gloss names a limb or a joint.
      if (s.gloss.find("limb") == std::string::npos && s.gloss.find("joint") == std::string::npos) continue;
      for (const auto& p : s.pointers) {
        if (p.symbol != "+" || p.pos != nlp::Pos::kVerb) continue;
        const nlp::Synset v = nlp::synset_at(p.pos, p.offset);
        for (const std::string& l : v.words) {
          if (is_one_of(l, {"extend", "straighten"})) return "straighten";
          if (is_one_of(l, {"flex", "bend"})) return "bend";
        }
      }
    }
  }
  return "";
}

}  // namespace

Words read_nominal_joint(const Words& w, std::vector<std::string>* said) {
  return rewrite_each_clause(w, [&](Words& c) {
    const auto parts = find_parts(c);
    const bool limb = !parts.empty() && std::all_of(parts.begin(), parts.end(), [](const PartRef& p) {
      return p.part == Part::kHand || p.part == Part::kElbow || p.part == Part::kFoot || p.part == Part::kKnee;
    });
    std::string verb;
    size_t at = c.size();
    for (size_t i = 0; limb && i < c.size() && verb.empty(); ++i) {
      verb = verb_of_noun(c[i]);
      at = i;
    }
    if (!verb.empty()) {
      // The verb on the part, "more", and the clause's time phrase ("on the punch") kept.
      Words read = {verb, "the", parts.front().word, "more"};
      for (size_t i = 0; i < c.size(); ++i) {
        if (!is_one_of(c[i], {"on", "at", "in", "during", "when", "after", "before"}) || i + 1 >= c.size() ||
            !is_one_of(c[i + 1], {"the", "each", "every", "his", "her"}) ||
            !find_parts({c[i + 2 < c.size() ? i + 2 : i]}).empty())
          continue;
        read.insert(read.end(), c.begin() + static_cast<long>(i), c.end());
        break;
      }
      if (said) {
        const std::string from = join(c), to = join(read);
        said->push_back("read \"" + from + "\" as \"" + to + "\" (WordNet: \"" + c[at] + "\" is to " + verb + ")");
      }
      c = read;
    }
  });
}

}  // namespace meo::llm::detail
