// The describe stage's readings of the body's state (docs/NATURAL_LANGUAGE.md, "The notes reader"):
// where the gaze rests (read in notes_gaze.cpp, with the other stages' gazes), a part fastened to the trunk, a
// comparison to a made thing, a sag said in the progressive, a limb's share of an action, and leaving the ground on a
// jump.
#include "notes_posture.hpp"

#include "nlp/concepts.hpp"
#include "nlp/nlp.hpp"
#include "notes_gaze.hpp"
#include "rule_reader.hpp"
#include "rule_words.hpp"

namespace meo::llm::detail {

using Words = std::vector<std::string>;

bool clause_end(const std::string& x) { return is_one_of(x, {",", "and", "but", "then", "."}); }

std::string join_all(const Words& w, size_t a, size_t b) {
  std::string out;
  for (size_t i = a; i < b && i < w.size(); ++i) out += (out.empty() ? "" : " ") + w[i];
  return out;
}

namespace {

// Whether a noun's first sense is a made thing (WordNet: a hypernym "artifact" within eight steps):
// "post", "board", "robot", but not "soldier" or "kangaroo".
bool artifact(const std::string& word) {
  for (const std::string& base : nlp::base_forms(word, nlp::Pos::kNoun))
    if (nlp::reaches_hypernym(base, nlp::Pos::kNoun, "artifact", 1, 7, 8)) return true;
  return false;
}

bool adjective(const std::string& word) {
  return word.size() >= 3 && !is_one_of(word, {"more", "less", "much", "very", "too", "so", "just"}) &&
         !nlp::base_forms(word, nlp::Pos::kAdj).empty() && nlp::meaning_of(word, true).reads.empty();
}

// "running upright like a fence post", "stiff as a board": a person's state compared to a made
// thing is the problem said strongly, read as "too" that state (an order to move "like a ninja"
// keeps its words: it starts with its verb, and a ninja is no artifact). A later clause that only
// compares ("reads like a nod", "looks like a robot") is the writer's reason and is dropped.
bool simile(Words* w, std::vector<std::string>* said) {
  Words& x = *w;
  const auto vb = x.empty() ? std::vector<std::string>{} : nlp::base_forms(x[0], nlp::Pos::kVerb);
  const bool order = !vb.empty() && vb[0] == x[0];
  for (size_t i = 1; i + 2 < x.size(); ++i) {
    const bool like = x[i] == "like" && is_one_of(x[i + 1], {"a", "an", "the"});
    const bool as = x[i] == "as" && i + 3 < x.size() && x[i + 2] == "as" && is_one_of(x[i + 3], {"a", "an", "the"});
    if (!like && !as) continue;
    size_t a = i, b = i + 1;
    while (a > 0 && !clause_end(x[a - 1])) --a;
    while (b < x.size() && !clause_end(x[b])) ++b;
    const size_t noun = like ? i + 2 : i + 4;
    bool thing = false;
    for (size_t k = noun; k < b && k < noun + 3; ++k) thing = thing || artifact(x[k]);
    const std::string adj = like ? x[i - 1] : x[i + 1];
    if (!order && thing && adjective(adj) && (i < 2 || x[i - 2] != "too")) {
      if (said) said->push_back("read \"" + join_all(x, like ? i - 1 : i, b) + "\" as \"too " + adj + "\"");
      const size_t from = like ? i - 1 : i;
      x.erase(x.begin() + static_cast<long>(from), x.begin() + static_cast<long>(b));
      x.insert(x.begin() + static_cast<long>(from), {"too", adj});
      return true;
    }
    const bool seems = is_one_of(x[i - 1], {"reads", "looks", "feels", "seems", "is"});
    const bool compares =
        like && a > 0 && seems && (a == i - 1 || (a == i - 2 && is_one_of(x[a], {"it", "that", "this"})));
    if (compares && find_parts(Words(x.begin() + static_cast<long>(a), x.begin() + static_cast<long>(b))).empty()) {
      if (said) said->push_back("read \"" + join_all(x, a, b) + "\" as the writer's reason");
      x.erase(x.begin() + static_cast<long>(a - 1), x.begin() + static_cast<long>(b));
      return true;
    }
  }
  return false;
}

// "his head is hanging", "he is slouching": the progressive of a verb whose WordNet concept is a
// sag or a hunch says the same problem as its present tense ("hangs", "slouches"), which the
// description stage reads as its fix.
bool progressive(Words* w) {
  Words& x = *w;
  for (size_t i = 1; i < x.size(); ++i) {
    const std::string& v = x[i];
    if (!is_one_of(x[i - 1], {"is", "are", "keeps", "keep"}) || v.size() < 6 || v.compare(v.size() - 3, 3, "ing") != 0)
      continue;
    const auto bases = nlp::base_forms(v, nlp::Pos::kVerb);
    if (bases.empty() || bases[0] == v) continue;
    // A progressive the grammar's notes read as said ("sliding": keep planted) stays.
    bool noted = false;
    for (const PhraseRewrite& n : note_rewrites()) noted = noted || n.phrase == v;
    const std::string reads = nlp::meaning_of(bases[0]).reads;
    if (noted || !is_one_of(reads, {"drop", "hunch"})) continue;
    const std::string& b = bases[0];
    const bool es = b.back() == 's' || b.back() == 'x' || b.back() == 'z' ||
                    (b.size() > 1 && (b.compare(b.size() - 2, 2, "sh") == 0 || b.compare(b.size() - 2, 2, "ch") == 0));
    x[i] = b + (es ? "es" : "s");
    x.erase(x.begin() + static_cast<long>(i - 1));
    return true;
  }
  return false;
}

// "a bit less arm on the punches", "more leg in the kicks": a limb's share of an action is how far
// the action takes it, its reach ("less reach on the punches": the hand less far at the punch).
bool limb_share(Words* w, std::vector<std::string>* said) {
  Words& x = *w;
  for (size_t i = 0; i + 4 < x.size(); ++i) {
    if (!is_one_of(x[i], {"less", "more"}) || !is_one_of(x[i + 1], {"arm", "arms", "leg", "legs"})) continue;
    if (!is_one_of(x[i + 2], {"on", "in", "with"}) || !is_one_of(x[i + 3], {"the", "his", "her", "each", "every"}))
      continue;
    if (action_of(x[i + 4]) == Action::kNone) continue;
    if (said) said->push_back("read \"" + x[i + 1] + "\" on the " + x[i + 4] + " as its reach");
    x[i + 1] = "reach";
    return true;
  }
  return false;
}

// "he hardly leaves the floor" on a jump: the body leaving the ground is the jump itself (a time
// clause, "when he leaves the ground", keeps its moment).
bool leaves_ground(Words* w, const std::string& context) {
  Words& x = *w;
  if (main_move(context) != Move::kJump) return false;
  for (size_t i = 1; i + 2 < x.size(); ++i) {
    if (!is_one_of(x[i], {"leaves", "leave"}) || x[i + 1] != "the" || !is_one_of(x[i + 2], {"floor", "ground"}))
      continue;
    size_t a = i;
    while (a > 0 && !clause_end(x[a - 1])) --a;
    bool timed = false;
    for (size_t k = a; k < i; ++k)
      timed = timed || is_one_of(x[k], {"when", "as", "once", "after", "before", "until", "while", "till"});
    if (timed || !is_one_of(x[a], {"he", "she", "they", "it", "the", "his", "her"})) continue;
    x[i] = x[i] == "leaves" ? "jumps" : "jump";
    x.erase(x.begin() + static_cast<long>(i + 1), x.begin() + static_cast<long>(i + 3));
    return true;
  }
  return false;
}

// A verb of fastening (glue, stick, lock, nail, pin: WordNet's "attach", "fasten", "join" or
// "immobilize" as the verb's sense or its hypernym).
bool fastening_verb(const std::string& word) {
  for (const std::string& base : nlp::base_forms(word, nlp::Pos::kVerb))
    for (const char* sense : {"attach", "fasten", "join", "immobilize"})
      if (nlp::reaches_hypernym(base, nlp::Pos::kVerb, sense, 2, 1, 64)) return true;
  return false;
}

// "his hands are glued to his sides", "the arms are stuck to the body": a part held fast against the
// trunk stays too close to it; the fix is away from it, out.
bool held_to_trunk(Words* w, std::vector<std::string>* said) {
  Words& x = *w;
  for (size_t i = 1; i + 2 < x.size(); ++i) {
    if (!is_one_of(x[i], {"is", "are", "stay", "stays", "seem", "seems", "look", "looks"})) continue;
    const std::string& v = x[i + 1];
    // A participle: an inflected form that is neither "-ing" nor "-s" ("glued", "stuck").
    const auto vb = nlp::base_forms(v, nlp::Pos::kVerb);
    const bool participle =
        !vb.empty() && vb[0] != v && v.back() != 's' && (v.size() < 4 || v.compare(v.size() - 3, 3, "ing") != 0);
    if (!participle || !fastening_verb(v) || x[i + 2] != "to") continue;
    size_t k = i + 3;
    while (k < x.size() && is_one_of(x[k], {"the", "his", "her", "their", "its"})) ++k;
    if (k >= x.size()) continue;
    const auto parts = find_parts(Words{x[k]});
    const bool trunk = is_one_of(x[k], {"side", "sides", "body", "torso", "trunk"}) ||
                       (!parts.empty() && (parts[0].part == Part::kChest || parts[0].part == Part::kWaist));
    const auto held = find_parts(Words(x.begin(), x.begin() + static_cast<long>(i)));
    if (!trunk || held.empty()) continue;
    if (said) said->push_back("read \"" + join_all(x, i, k + 1) + "\" as held against the trunk: \"out\"");
    x.erase(x.begin() + static_cast<long>(i), x.begin() + static_cast<long>(k + 1));
    x.insert(x.begin() + static_cast<long>(i), "out");
    return true;
  }
  return false;
}

}  // namespace

Words read_described_posture(const Words& words, std::vector<std::string>* said, const std::string& context) {
  Words w = words;
  read_described_gaze(&w, said);
  held_to_trunk(&w, said);
  simile(&w, said);
  progressive(&w);
  limb_share(&w, said);
  leaves_ground(&w, context);
  return w;
}

}  // namespace meo::llm::detail
