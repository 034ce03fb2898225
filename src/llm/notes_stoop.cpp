// More or less of a stoop (docs/NATURAL_LANGUAGE.md, "The notes reader").
#include "notes_stoop.hpp"

#include <algorithm>

#include "nlp/concepts.hpp"
#include "nlp/nlp.hpp"
#include "rule_reader.hpp"
#include "rule_words.hpp"

namespace meo::llm::detail {

using Words = std::vector<std::string>;

namespace {

// Whether `x` (or its verb's base form: "slumped", "slouching") is in WordNet's hunch concept.
bool stoops(const std::string& x) {
  if (x.size() < 4 || !find_parts({x}).empty()) return false;
  if (nlp::meaning_of(x).reads == "hunch") return true;
  // "stooped", "slumped": a verb form whose base is in the hunch concept, or in the bend concept
  // without being "bend" itself (stoop: "bend one's back forward"), is the trunk's.
  const auto verb = nlp::base_forms(x, nlp::Pos::kVerb);
  if (std::any_of(verb.begin(), verb.end(), [](const std::string& b) { return b == "bend"; })) return false;
  for (const std::string& b : verb) {
    if (b == x || action_of(b) != Action::kNone) continue;  // "crouched": the grammar's own squat
    const std::string reads = nlp::meaning_of(b).reads;
    if (reads == "hunch") return true;
    // A bend whose first sense WordNet glosses as the back's or the posture's ("stoop").
    const auto first = nlp::synsets(b, nlp::Pos::kVerb, 1);
    if (reads == "bend" && !first.empty() &&
        (first[0].gloss.find("back") != std::string::npos || first[0].gloss.find("posture") != std::string::npos))
      return true;
  }
  return false;
}

// -1 when the clause wants less of the state (too much of it, less, a negation), +1 for more, 0 for
// no degree. Degree words and negations are closed classes of English, so they are listed.
int degree_of(const Words& c) {
  int sign = 0;
  for (size_t i = 0; i < c.size(); ++i) {
    const std::string& x = c[i];
    if (is_one_of(x, {"less", "not", "no", "shouldnt", "stop", "quit", "too", "dont", "never", "isnt", "wasnt", "arent",
                      "cant", "nor"}))
      return -1;
    if (is_one_of(x, {"more", "further", "deeper", "even"})) sign = 1;
  }
  return sign;
}

}  // namespace

Words read_stoop_degree(const Words& w, std::vector<std::string>* said) {
  return rewrite_each_clause(w, [&](Words& clause) {
    // The trunk's own words may be named ("his back is hunched"); a limb or the head is another reading.
    const auto parts = find_parts(clause);
    const bool trunk = std::all_of(parts.begin(), parts.end(), [](const PartRef& p) {
      return p.part == Part::kWaist || p.part == Part::kChest || p.part == Part::kShoulder;
    });
    const bool stoop = trunk && std::any_of(clause.begin(), clause.end(), stoops);
    const int sign = stoop ? degree_of(clause) : 0;
    if (sign != 0) {
      Words read = sign < 0 ? Words{"straighten", "up"} : Words{"hunch", "over", "more"};
      if (sign < 0 && std::any_of(clause.begin(), clause.end(), [](const std::string& x) {
            return is_one_of(x, {"way", "far", "lot"});
          }))
        read.insert(read.end(), {"a", "lot"});
      if (said) {
        const std::string from = join(clause), to = join(read);
        said->push_back("read \"" + from + "\" as \"" + to + "\" (" + (sign < 0 ? "less" : "more") + " of a stoop)");
      }
      clause = read;
    }
  });
}

}  // namespace meo::llm::detail
