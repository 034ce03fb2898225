// Gazes read as the head's direction (notes_gaze.hpp; docs/NATURAL_LANGUAGE.md, "Two changes,
// negation, descriptions, follow-ups").
#include "notes_gaze.hpp"

#include <algorithm>

#include "nlp/nlp.hpp"
#include "rule_words.hpp"

namespace meo::llm::detail {
namespace {

using Words = std::vector<std::string>;

// A verb of looking, by its base form ("stares", "staring" -> "stare").
bool gaze_verb(const std::string& x) {
  if (is_one_of(x, {"look", "looks", "looking", "stare", "stares", "staring", "gaze", "gazes", "gazing"})) return true;
  for (const std::string& b : nlp::base_forms(x, nlp::Pos::kVerb))
    if (is_one_of(b, {"look", "stare", "gaze", "glance", "peer", "watch"})) return true;
  return false;
}

// "down" for a place below the head, "up" for one above it, "" for neither.
std::string place_direction(const std::string& x) {
  if (is_one_of(x, {"sky", "ceiling", "heavens", "clouds"})) return "up";
  const auto parts = find_parts({x});
  if (parts.size() != 1) return "";
  const Part p = parts[0].part;
  return p == Part::kGround || p == Part::kFoot || p == Part::kKnee ? "down" : "";
}

}  // namespace

Words read_gaze(const Words& w, std::vector<std::string>* said) {
  Words out = w;
  for (size_t i = 0; i + 2 < out.size(); ++i) {
    if (!gaze_verb(out[i])) continue;
    size_t k = i + 1;
    if (k < out.size() && is_one_of(out[k], {"down", "up"})) ++k;  // "looking down at the floor"
    if (k >= out.size() || out[k] != "at") continue;
    ++k;
    if (k < out.size() && is_one_of(out[k], {"the", "his", "her", "their", "your", "its", "my"})) ++k;
    if (k >= out.size()) continue;
    const std::string dir = place_direction(out[k]);
    if (dir.empty()) continue;
    // "quit staring": the -ing form after "stop" / "quit" / "no more" / "be" stays one (an earlier
    // stage may have taken "staring" back to "stare").
    const bool ing = (out[i].size() > 4 && out[i].compare(out[i].size() - 3, 3, "ing") == 0) ||
                     (i > 0 && is_one_of(out[i - 1], {"stop", "quit", "more", "be"}));
    // (an -ing form after "should not be" too)
    // "he stares at the ground": what the motion does, said of its subject, is left to the stages
    // that read descriptions; "when he looks at his feet, ..." names a moment, no change.
    bool described = false, timed = false, negated = false;
    for (size_t j = i; j-- > 0 && !is_one_of(out[j], {",", "and", "but", "then"});) {
      described = described || is_one_of(out[j], {"he", "she", "they", "hes", "shes"}) ||
                  (j + 1 < i && is_one_of(out[j], {"his", "her", "their"}) && is_one_of(out[j + 1], {"eyes", "head"}));
      timed = timed || is_one_of(out[j], {"when", "as", "while", "after", "before", "once", "until", "whenever"});
      negated = negated || is_one_of(out[j], {"dont", "never", "shouldnt", "not", "stop", "quit", "no"});
    }
    if ((described && !negated) || timed) continue;
    const std::string verb = ing ? "looking" : "look";
    std::string said_words;
    for (size_t j = i; j <= k; ++j) said_words += (j == i ? "" : " ") + out[j];
    if (said) said->push_back("read \"" + said_words + "\" as \"" + verb + " " + dir + "\"");
    out.erase(out.begin() + static_cast<long>(i), out.begin() + static_cast<long>(k + 1));
    out.insert(out.begin() + static_cast<long>(i), {verb, dir});
  }
  return out;
}

}  // namespace meo::llm::detail
