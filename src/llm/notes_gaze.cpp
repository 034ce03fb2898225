// Gazes read as the head's direction (notes_gaze.hpp; docs/NATURAL_LANGUAGE.md, "The notes reader"):
// what a verb of looking is and where a place lies from the head, read once here for the verbs,
// gaze and describe stages.
#include "notes_gaze.hpp"

#include <algorithm>

#include "nlp/concepts.hpp"
#include "nlp/nlp.hpp"
#include "notes_negation.hpp"
#include "notes_posture.hpp"
#include "rule_words.hpp"

namespace meo::llm::detail {
namespace {

using Words = std::vector<std::string>;

// The verbs stage's determiners (notes_verbs.cpp), before the place "look to" names.
bool determiner(const std::string& x) { return is_one_of(x, {"the", "a", "his", "her", "their", "your", "that"}); }

// How widely a stage reads "a verb of looking". Each stage rewrites a different thing, so a verb
// wrongly taken for a look costs each a different mistake:
enum class Looking {
  // The gaze stage turns "stop staring at X" into the opposite look, so a wrong verb flips an order:
  // only the verbs that name a look outright.
  kNamed,
  // The describe stage reads a gaze only where a head word or a negation also says it: "look" or a
  // verb one of whose first two senses is one step below WordNet's "look" (stare, gaze, peer).
  kNearSense,
  // The verbs stage makes any such verb the order "look" (the stage reads "look" itself as said): a
  // verb whose first sense reaches "look" within two steps, and not a body part's name ("eye" is a
  // verb of looking in WordNet, "eyes up" names the head).
  kFirstSense,
};

bool looking_verb(const std::string& word, Looking how) {
  if (how == Looking::kNamed) {
    // The inflected forms are listed for when WordNet is not loaded (no base forms then).
    if (is_one_of(word, {"look", "looks", "looking", "stare", "stares", "staring", "gaze", "gazes", "gazing"}))
      return true;
    for (const std::string& b : nlp::base_forms(word, nlp::Pos::kVerb))
      if (is_one_of(b, {"look", "stare", "gaze", "glance", "peer", "watch"})) return true;
    return false;
  }
  if (how == Looking::kNearSense) {
    for (const std::string& base : nlp::base_forms(word, nlp::Pos::kVerb))
      if (base == "look" || nlp::reaches_hypernym(base, nlp::Pos::kVerb, "look", 2, 1, 64, 1)) return true;
    return false;
  }
  if (!find_parts({word}).empty() || determiner(word)) return false;
  const std::vector<std::string> bases = nlp::base_forms(word, nlp::Pos::kVerb);
  return !bases.empty() && bases[0] != "look" && nlp::reaches_hypernym(bases[0], nlp::Pos::kVerb, "look", 1, 2, 8);
}

enum class Place { kNone, kAbove, kBelow };

// Where a place a gaze rests on lies from a standing body's head. `wide` is the describe stage's
// reading: it rewrites only where the eyes are said to rest, and any part lower than the head (the
// chest, the waist) or anything overhead (the sun, the roof) shows the head's way. The gaze stage
// rewrites every gaze it meets, orders too ("look at his chest" may look at a hand held there), so it
// takes only the places surely under a standing body (the ground, the feet, the knees) or over it.
Place place_of(const std::string& word, bool wide) {
  if (is_one_of(word, {"sky", "ceiling", "heavens", "clouds"})) return Place::kAbove;
  if (wide && is_one_of(word, {"stars", "sun", "moon", "roof"})) return Place::kAbove;
  const auto parts = find_parts({word});
  if (parts.empty()) return Place::kNone;
  const Part p = parts[0].part;
  if (p == Part::kGround || p == Part::kFoot || p == Part::kKnee) return Place::kBelow;
  const bool trunk = p == Part::kChest || p == Part::kWaist || p == Part::kHip;
  return wide && trunk ? Place::kBelow : Place::kNone;
}

// A word for the head or a part of it (eyes, face, chin: the concepts table through WordNet).
bool head_word(const std::string& word) {
  return is_one_of(word, {"gaze", "eyes", "eye", "eyeline"}) || nlp::meaning_of(word, true).reads == "head";
}

// The end of a place below the head that a gaze rests on ("the floor", "his feet", "her chest"),
// starting at `from`, or 0 when the words there name none.
size_t below_head(const Words& w, size_t from) {
  size_t k = from;
  while (k < w.size() && k < from + 2 && is_one_of(w[k], {"the", "his", "her", "their", "its", "own", "down"})) ++k;
  if (k >= w.size()) return 0;
  return place_of(w[k], true) == Place::kBelow ? k + 1 : 0;
}

// "his eyes are glued to the floor", "she is staring at her feet", "he shouldn't look at the ground":
// the head is down, and the fix (of the description and of the negated order alike) is "look up".
// An order to look there ("look at the floor") keeps its words.
bool gaze_down(Words* w, std::vector<std::string>* said) {
  Words& x = *w;
  // A description beside an order only says why ("his eyes are on the floor, lift his chin"); a
  // clause in the first person ("we lose his face") is the writer's reason, no order.
  for (size_t i = 0; i + 1 < x.size(); ++i)
    if (clause_end(x[i]) &&
        !is_one_of(x[i + 1], {"the", "his", "her", "their", "its", "he", "she", "it", "this", "that", "we", "i"}))
      return false;
  size_t a = 0;
  while (a < x.size()) {
    size_t b = a;
    while (b < x.size() && !clause_end(x[b])) ++b;
    const Words clause(x.begin() + static_cast<long>(a), x.begin() + static_cast<long>(b));
    // An order starts with a verb's base form ("look at the floor", "keep your eyes on the ground");
    // "stop", "quit" and "avoid" negate what follows them.
    const auto bases = clause.empty() ? std::vector<std::string>{} : nlp::base_forms(clause[0], nlp::Pos::kVerb);
    const bool order =
        !bases.empty() && bases[0] == clause[0] && !says_no(clause) && !is_one_of(clause[0], {"stop", "quit", "avoid"});
    for (size_t i = a; i < b && !order; ++i) {
      const bool head = head_word(x[i]),
                 look = !head && looking_verb(x[i], Looking::kNearSense);  // "eyes" is no verb here
      if (!head && !look) continue;
      // A verb of looking is a problem only when negated ("stop looking at the floor"): "he looks at
      // the floor", "looking down at his feet" are as often what a director asks for.
      const bool negated = says_no(clause) || has_any(clause, {"stop", "quit", "avoid"});
      if (look && !negated) continue;
      for (size_t p = i + 1; p < b && p <= i + 5; ++p) {
        if (!is_one_of(x[p], {"to", "on", "at", "towards", "toward", "into"})) continue;
        // A description says it with a predicate ("are glued to", "is fixed on", "stays on"); a bare
        // "eyes to the floor" is a terse order to look there.
        bool predicate = look || says_no(clause);
        for (size_t k = a; k < p; ++k)
          predicate = predicate ||
                      is_one_of(x[k], {"is", "are", "was", "were", "stay", "stays", "remain", "remains"}) ||
                      (k > i && x[k].size() > 4 && x[k].compare(x[k].size() - 2, 2, "ed") == 0);
        if (!predicate) continue;
        const size_t t = below_head(x, p + 1);
        if (t == 0 || t > b) continue;

        if (said) said->push_back("read \"" + join_all(x, a, t) + "\" as the head down: \"look up\"");
        x.erase(x.begin() + static_cast<long>(a), x.begin() + static_cast<long>(t));
        x.insert(x.begin() + static_cast<long>(a), {"look", "up"});
        // A clause in the first person after it ("..., we lose his face") is the writer's reason.
        size_t c = a + 2;
        while (c < x.size() && !clause_end(x[c])) ++c;
        if (c + 1 < x.size() && x[c] == "," && is_one_of(x[c + 1], {"we", "i"})) x.resize(c);
        return true;
      }
    }
    a = b + 1;
  }
  return false;
}

// "he looks to the sky", "eyes up at the ceiling": a gaze at what is above a standing body is the
// head up.
bool gaze_up(Words* w, std::vector<std::string>* said) {
  Words& x = *w;
  for (size_t i = 0; i + 2 < x.size(); ++i) {
    if (!looking_verb(x[i], Looking::kNearSense) && !head_word(x[i])) continue;
    size_t p = i + 1;
    if (p < x.size() && x[p] == "up") ++p;
    if (p >= x.size() || !is_one_of(x[p], {"to", "at", "towards", "toward"})) continue;
    size_t k = p + 1;
    while (k < x.size() && is_one_of(x[k], {"the", "his", "her"})) ++k;
    if (k >= x.size() || place_of(x[k], true) != Place::kAbove) continue;
    if (said) said->push_back("read \"" + join_all(x, i, k + 1) + "\" as \"look up\"");
    x.erase(x.begin() + static_cast<long>(i), x.begin() + static_cast<long>(k + 1));
    x.insert(x.begin() + static_cast<long>(i), {"look", "up"});
    return true;
  }
  return false;
}

}  // namespace

Words read_gaze(const Words& w, std::vector<std::string>* said) {
  Words out = w;
  for (size_t i = 0; i + 2 < out.size(); ++i) {
    if (!looking_verb(out[i], Looking::kNamed)) continue;
    size_t k = i + 1;
    if (k < out.size() && is_one_of(out[k], {"down", "up"})) ++k;  // "looking down at the floor"
    if (k >= out.size() || out[k] != "at") continue;
    ++k;
    if (k < out.size() && is_one_of(out[k], {"the", "his", "her", "their", "your", "its", "my"})) ++k;
    if (k >= out.size()) continue;
    const Place place = place_of(out[k], false);
    if (place == Place::kNone) continue;
    const std::string dir = place == Place::kAbove ? "up" : "down";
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

void read_described_gaze(Words* w, std::vector<std::string>* said) {
  gaze_down(w, said);
  gaze_up(w, said);
}

// "he looks up", "she looks to the sky": a note that says what the person does with the eyes asks
// for that gaze ("look up"); "look to the sky" is "look at the sky".
bool gaze_verb(Words* w, size_t i, std::vector<std::string>* said) {
  Words& x = *w;
  // "staring at his feet", "gazing up at the sky": a kind of looking, with where, is the look; not
  // under a negation the grammar would not see through ("shouldn't be staring at his feet").
  const bool negated = std::any_of(x.begin(), x.end(), [](const std::string& y) {
    return is_one_of(y, {"not", "never", "stop", "no"}) || (y.size() > 3 && y.compare(y.size() - 2, 2, "nt") == 0);
  });
  const auto where = [&](size_t k) {
    return k < x.size() && is_one_of(x[k], {"up", "down", "at", "to", "into", "towards", "upward", "downward"});
  };
  const auto looks = [&](size_t k) {
    return k < x.size() &&
           (is_one_of(x[k], {"looks", "look"}) || (!negated && looking_verb(x[k], Looking::kFirstSense)));
  };
  if (is_one_of(x[i], {"he", "she", "they"}) && looks(i + 1) && where(i + 2)) {
    if (said) said->push_back("read \"" + x[i] + " " + x[i + 1] + "\" as \"look\"");
    x.erase(x.begin() + static_cast<long>(i));
    x[i] = "look";
  } else if (x[i] != "look" && looks(i) && where(i + 1)) {
    if (said) said->push_back("read \"" + x[i] + "\" as \"look\" (WordNet: a kind of looking)");
    x[i] = "look";
  }
  if (is_one_of(x[i], {"look", "eyes"}) && i + 2 < x.size() && x[i + 1] == "to" && determiner(x[i + 2])) {
    x[i + 1] = "at";
    return true;
  }
  return false;
}

bool overhead_place(const std::string& word) { return place_of(word, false) == Place::kAbove; }

bool gaze_word(const std::string& word) { return looking_verb(word, Looking::kNamed) || head_word(word); }

}  // namespace meo::llm::detail
