// Negation and softening (docs/NATURAL_LANGUAGE.md, "The notes reader"): the scope of "don't",
// "not" and "less" is its clause; the degree word ("so", "too", "as much") marks an ask for less of
// what the motion does, which is the opposite change.
#include "notes_negation.hpp"

#include <algorithm>
#include <optional>

#include "nlp/concepts.hpp"
#include "nlp/nlp.hpp"
#include "notes_excess.hpp"
#include "notes_gaze.hpp"
#include "notes_lessen.hpp"
#include "rule_words.hpp"

namespace meo::llm::detail {
namespace {

using Words = std::vector<std::string>;

// Two-word changes and their opposites, tried before single words.
const std::pair<const char*, const char*> kPhrases[] = {
    {"crouch low", "stand taller"},
    {"crouch deep", "stand taller"},
    {"squat deep", "stand taller"},
    {"crouch down", "stand taller"},
    {"squat down", "stand taller"},
    {"squat low", "stand taller"},
    {"hunch over", "straighten up"},
    {"go higher", "higher"},
    {"go lower", "lower"},
    {"go high", "lower"},
    {"go low", "higher"},
    {"go far", "closer"},
    {"go fast", "slower"},
    {"be fast", "slower"},
    {"be high", "lower"},
    {"be faster", "slower"},
    {"be slower", "faster"},
    {"bend over", "straighten up"},
    {"fold over", "straighten up"},
    {"hunch over", "straighten up"},
    {"bend forward", "lean back"},
    {"lean forward", "lean back"},
    {"forward lean", "lean back"},
    {"lean back", "lean forward"},
    {"back lean", "lean forward"},
    {"lean in", "lean back"},
    {"knee bend", "straighten the knees"},
    {"bend in", "straighten"},
    {"speed up", "slow down"},
    {"slow down", "speed up"},
};

const std::pair<const char*, const char*> kWords[] = {
    {"high", "lower"},       {"higher", "lower"},        {"low", "higher"},      {"lower", "higher"},
    {"deep", "shallower"},   {"deeper", "shallower"},    {"far", "closer"},      {"further", "closer"},
    {"fast", "slower"},      {"quick", "slower"},        {"quickly", "slower"},  {"faster", "slower"},
    {"slow", "faster"},      {"slowly", "faster"},       {"slower", "faster"},   {"wide", "narrower"},
    {"big", "smaller"},      {"bent", "straight"},       {"bend", "straighten"}, {"bending", "straighten"},
    {"straight", "bent"},    {"stiff", "bent"},          {"lift", "lower"},      {"raise", "lower"},
    {"forward", "back"},     {"back", "forward"},        {"up", "down"},         {"down", "up"},
    {"hunched", "straight"}, {"hunch", "straighten up"},
};

std::string join_words(const Words& w) {
  std::string out;
  for (const auto& x : w) out += (out.empty() ? "" : " ") + x;
  return out;
}

bool ends_clause(const std::string& x) { return is_one_of(x, {",", "and", "but", "then"}); }

bool ing_form(const std::string& x) { return x.size() > 4 && x.compare(x.size() - 3, 3, "ing") == 0; }

// "stop leaning forward", "quit staring at the floor", "no more looking down": an end to what the
// motion does, said before its -ing form.
bool stops_doing(const Words& w, size_t i) {
  if (is_one_of(w[i], {"stop", "quit"}) && i + 1 < w.size()) return ing_form(w[i + 1]);
  return w[i] == "no" && i + 2 < w.size() && w[i + 1] == "more" && ing_form(w[i + 2]);
}

// A verb the word table below does not hold, turned through its WordNet concept's opposite: the
// negated change is undone by the opposite change ("don't drop the hand": drop is a kind of lower,
// so raise; "no rush": rush is a kind of hurry, so slow down); "" for a body word or no concept.
std::string concept_opposite(const std::string& x) {
  if (x.size() < 3 || !find_parts({x}).empty() || nlp::base_forms(x, nlp::Pos::kVerb).empty()) return "";
  const nlp::Meaning m = nlp::meaning_of(x);
  for (const auto& c : nlp::concepts())
    if (!m.reads.empty() && m.reads == c.reads && c.pos == nlp::Pos::kVerb && *c.opposite) return c.opposite;
  return "";
}

// "no knee bend", "no lean", "no rush": "no" before a body part or a change said as a noun asks for
// none of it.
bool no_change(const Words& w, size_t i) {
  return w[i] == "no" && i + 1 < w.size() &&
         (!find_parts({w[i + 1]}).empty() || is_one_of(w[i + 1], {"bend", "lean", "bounce", "arch", "hunch"}) ||
          !concept_opposite(w[i + 1]).empty());
}

// "its a jog, not a sprint": "not" before a noun of change says what the motion must not be; its
// opposite is the ask, with no degree word (after the tokens stage a sprint reads "speed up").
bool not_a_change(const Words& w, size_t i, size_t b) {
  if (w[i] != "not" || i + 2 >= b || !is_one_of(w[i + 1], {"a", "an"})) return false;
  return !concept_opposite(w[i + 2]).empty() || (i + 3 < b && w[i + 2] == "speed" && w[i + 3] == "up") ||
         (i + 3 < b && w[i + 2] == "slow" && w[i + 3] == "down");
}

// A subject said before an order's negation: a pronoun or a part with its determiner and side
// ("he shouldn't", "her head shouldnt be looking down", "the left arm shouldn't").
bool subject_word(const std::string& x) {
  return is_one_of(
             x, {"he", "she", "they", "you", "i", "we", "it", "the", "his", "her", "their", "your", "left", "right"}) ||
         !find_parts({x}).empty();
}

bool negator(const Words& w, size_t i) {
  if (is_one_of(w[i], {"dont", "never", "less", "doesnt", "shouldnt", "isnt"})) return true;
  if (w[i] == "no" && i + 1 < w.size() && w[i + 1] == "need") return true;  // "no need to bend so much"
  if (no_change(w, i)) return true;
  if (stops_doing(w, i)) return true;
  if (w[i] == "not") return true;
  return w[i] == "do" && i + 1 < w.size() && w[i + 1] == "not";
}

// The words of the clause [a, b) without those of its negation and its degree.
Words without_negation(const Words& w, size_t a, size_t b) {
  Words kept;
  for (size_t i = a; i < b; ++i) {
    // "when he scoops": the subject of a time clause stays.
    if (is_one_of(w[i], {"he", "she", "they"}) && i > a &&
        is_one_of(w[i - 1], {"when", "as", "while", "before", "after"})) {
      kept.push_back(w[i]);
      continue;
    }
    if (is_one_of(w[i], {"dont",   "never",    "not",  "less", "so", "too", "as",   "that", "much", "such",
                         "doesnt", "shouldnt", "isnt", "let",  "he", "she", "they", "need", "no",   "stop"}) ||
        (w[i] == "to" && i > a && w[i - 1] == "need") || (w[i] == "do" && i + 1 < b && w[i + 1] == "not"))
      continue;
    // "quit staring", "no more looking", "shouldn't be leaning": the words of the negation itself.
    if ((w[i] == "quit" || (w[i] == "more" && i > a && w[i - 1] == "no")) && i + 1 < b && ing_form(w[i + 1])) continue;
    if (w[i] == "be" && i > a && is_one_of(w[i - 1], {"shouldnt", "dont", "never", "not"})) continue;
    if (w[i] == "should" && i + 1 < b && w[i + 1] == "not") continue;
    // "i don't want it bent", "we don't want him leaning": what is not wanted is the change to undo;
    // the one who wants and the person it is about are no part of it.
    const bool wanter = i + 1 < b && is_one_of(w[i + 1], {"dont", "never"}) && is_one_of(w[i], {"i", "we", "you"});
    const bool want = is_one_of(w[i], {"want", "like", "need"}) && i > a && is_one_of(w[i - 1], {"dont", "never"});
    const bool person = is_one_of(w[i], {"him", "her", "them"}) && i > a && is_one_of(w[i - 1], {"want", "like"});
    if (wanter || want || person) continue;
    kept.push_back(w[i]);
  }
  return kept;
}

// Which of the kept words of the clause [a, b) may turn through their WordNet concept: the order's
// verb (the first word after its subject) and a change said after "no" / "not a" ("no rush"), and
// none when the clause has a direction or a degree word of its own, which turns instead ("dont pull
// the knee up so high": the knee lower, the pull kept).
std::vector<bool> turnable_verbs(const Words& w, size_t a, size_t b, const Words& kept) {
  std::vector<bool> out(kept.size(), false);
  const bool has_own = std::any_of(kept.begin(), kept.end(), [](const std::string& k) {
    return std::any_of(std::begin(kWords), std::end(kWords), [&](const auto& p) { return k == p.first; });
  });
  if (has_own) return out;
  size_t verb = 0;
  while (verb < kept.size() && subject_word(kept[verb])) ++verb;
  if (verb < kept.size()) out[verb] = true;
  for (size_t i = a; i + 1 < b; ++i) {
    if (!(w[i] == "no" || (w[i] == "not" && is_one_of(w[i + 1], {"a", "an"}) && i + 2 < b))) continue;
    const std::string& noun = w[i] == "no" ? w[i + 1] : w[i + 2];
    for (size_t k = 0; k < kept.size(); ++k) out[k] = out[k] || kept[k] == noun;
  }
  return out;
}

// The clause [a, b) read as its opposite; false when it holds no degree word or nothing to invert.
// A clause that starts with its negation ("don't lean forward", "stop leaning forward") needs no
// degree word.
bool invert_clause(const Words& w, size_t a, size_t b, Words* out) {
  const bool less = std::find(w.begin() + static_cast<long>(a), w.begin() + static_cast<long>(b), "less") !=
                    w.begin() + static_cast<long>(b);
  // An order's negation leads its clause, after the subject it addresses ("he shouldn't be staring").
  size_t s = a;
  while (s < b && subject_word(w[s])) ++s;
  const bool leading = s < b && (is_one_of(w[s], {"dont", "never", "shouldnt"}) || stops_doing(w, s) ||
                                 no_change(w, s) || (w[s] == "should" && s + 1 < b && w[s + 1] == "not"));
  bool degree = less || leading;
  for (size_t i = a; i < b; ++i)
    degree = degree || is_one_of(w[i], {"so", "too", "as", "that", "much", "such"}) || no_change(w, i) ||
             not_a_change(w, i, b);
  if (!degree) return false;
  Words kept = without_negation(w, a, b);
  bool changed = false, verb_turned = false;
  Words res;
  const std::vector<bool> turnable = turnable_verbs(w, a, b, kept);
  for (size_t i = 0; i < kept.size(); ++i) {
    // "don't bend so far": once the verb is turned ("straighten"), "far" is only its degree.
    if (verb_turned && is_one_of(kept[i], {"far", "much"})) continue;
    std::string y = kept[i];
    if (i == 0 && y.size() > 5 && y.compare(y.size() - 3, 3, "ing") == 0) {  // "leaning" -> "lean"
      y = y.substr(0, y.size() - 3);
      if (y.size() > 3 && y[y.size() - 1] == y[y.size() - 2]) y.pop_back();  // "swinging" keeps, "dipping" -> "dip"
      kept[i] = y;
    }
    bool done = false;
    for (const auto& [from, to] : kPhrases) {
      const std::string f = from;
      const size_t sp = f.find(' ');
      if (i + 1 < kept.size() && kept[i] == f.substr(0, sp) && kept[i + 1] == f.substr(sp + 1)) {
        std::string t = to;
        for (size_t p = 0; p != std::string::npos;) {
          const size_t q = t.find(' ', p);
          res.push_back(t.substr(p, q == std::string::npos ? q : q - p));
          p = q == std::string::npos ? q : q + 1;
        }
        ++i;
        done = changed = verb_turned = true;
        // "don't bend over the ball": what the body bends over is not the part that bends.
        if (f.substr(sp + 1) == "over" && i + 2 < kept.size() && is_one_of(kept[i + 1], {"the", "a", "his", "her"}))
          i += 2;
        break;
      }
    }
    if (done) continue;
    // "the back", "his back": the body part, not the direction.
    const bool body_back =
        kept[i] == "back" && i > 0 && is_one_of(kept[i - 1], {"the", "his", "her", "your", "their", "lower", "upper"});
    bool in_table = false;
    for (const auto& [from, to] : kWords) {
      if (kept[i] == from && !body_back) {
        y = to;
        changed = in_table = true;
        verb_turned = verb_turned || is_one_of(from, {"bend", "bending", "lift", "raise", "hunch"});
        break;
      }
    }
    if (const std::string opp = in_table || !turnable[i] ? "" : concept_opposite(kept[i]); !opp.empty()) {
      y = opp;
      changed = verb_turned = true;
    }
    for (size_t p = 0; p != std::string::npos;) {  // "straighten up": two words
      const size_t q = y.find(' ', p);
      res.push_back(y.substr(p, q == std::string::npos ? q : q - p));
      p = q == std::string::npos ? q : q + 1;
    }
  }
  if (!changed) return false;
  *out = res;
  return true;
}

// What a clause that starts with "not" says instead of an ask, or "" when it asks something:
// "every punch, not just the one" (after an ask: what the note does not ask); "wave over your head,
// not in front of your face" (a place: where the note does not want the limb, no change).
std::string not_asked(const Words& clause, bool after_ask) {
  if (clause.size() < 2 || clause[0] != "not") return "";
  if (after_ask && is_one_of(clause[1], {"just", "only", "merely"})) return "what the note does not ask";
  if (clause.size() >= 3 &&
      is_one_of(clause[1], {"in", "at", "by", "near", "over", "above", "below", "under", "behind", "on", "to"}))
    return "where the note does not want it";
  return "";
}

}  // namespace

bool says_no(const Words& w) {
  return std::any_of(w.begin(), w.end(), [](const std::string& x) {
    return is_one_of(x, {"dont", "never", "not", "less", "doesnt", "shouldnt", "isnt", "no"});
  });
}

Words read_negation(const Words& w_in, std::vector<std::string>* said) {
  const Words w = lessen_words(w_in, said);
  Words out;
  bool any = false;
  std::string refused;  // "no knee bend": the change the clause before asked none of
  size_t a = 0;
  while (a < w.size()) {
    size_t b = a;
    while (b < w.size() && !ends_clause(w[b])) ++b;
    // "no knee bend ..., only the back": the change refused on one part is asked of the part after "only".
    if (!refused.empty() && b - a >= 2 && w[a] == "only" && (!find_parts({w[b - 1]}).empty() || w[b - 1] == "back")) {
      Words moved = {refused};
      moved.insert(moved.end(), w.begin() + static_cast<long>(a + 1), w.begin() + static_cast<long>(b));
      if (said)
        said->push_back("read \"" +
                        join_words(Words(w.begin() + static_cast<long>(a), w.begin() + static_cast<long>(b))) +
                        "\" as \"" + join_words(moved) + "\"");
      out.insert(out.end(), moved.begin(), moved.end());
      if (b < w.size()) out.push_back(w[b]);
      refused.clear();
      a = b + 1;
      continue;
    }
    refused = no_change(w, a) && a + 2 < b && is_one_of(w[a + 2], {"bend", "lean", "arch"}) ? w[a + 2] : "";
    bool neg = false;
    for (size_t i = a; i < b; ++i) neg = neg || negator(w, i);
    Words clause(w.begin() + static_cast<long>(a), w.begin() + static_cast<long>(b));
    Words inverted;
    if (Words more; not_enough(clause, &more)) {
      any = true;
      if (said) said->push_back("read \"" + join_words(clause) + "\" as \"" + join_words(more) + "\"");
      out.insert(out.end(), more.begin(), more.end());
      if (b < w.size()) out.push_back(w[b]);
      a = b + 1;
      continue;
    }
    if (const std::string why = not_asked(clause, !out.empty()); !why.empty()) {
      any = true;
      if (said) said->push_back("left out \"" + join_words(clause) + "\": it says " + why);
      a = b + 1;
      continue;
    }
    // "not the right arm, the left one ...": a correction; the clause after it is the ask.
    if (b < w.size() && w[b] == "," && clause.size() >= 2 && clause.size() <= 4 && clause[0] == "not" &&
        is_one_of(clause[1], {"the", "that", "this", "his", "her", "your"})) {
      any = true;
      if (said)
        said->push_back("read \"" + clause[0] + " " + clause[1] + " ...\" as a correction: the rest is the ask");
      a = b + 1;
      continue;
    }
    if (neg && invert_clause(w, a, b, &inverted)) {
      any = true;
      // "hop lower, not so high": the clause before already asks for it.
      const bool repeats = !out.empty() && inverted.size() <= 2 &&
                           std::all_of(inverted.begin(), inverted.end(), [&](const std::string& x) {
                             return std::find(out.begin(), out.end(), x) != out.end();
                           });
      if (said) {
        std::string from, to;
        for (const auto& x : clause) from += (from.empty() ? "" : " ") + x;
        for (const auto& x : inverted) to += (to.empty() ? "" : " ") + x;
        said->push_back("read \"" + from + "\" as \"" + (repeats ? std::string("(already said)") : to) + "\"");
      }
      if (repeats) {
        while (!out.empty() && ends_clause(out.back())) out.pop_back();
      } else {
        clause = inverted;
      }
      if (repeats) clause.clear();
    }
    out.insert(out.end(), clause.begin(), clause.end());
    if (b < w.size() && !clause.empty()) out.push_back(w[b]);
    a = b + 1;
  }
  if (!any) return w;  // nothing negated: the words as they were
  while (!out.empty() && ends_clause(out.back())) out.pop_back();
  return out;
}

namespace {

// The fix for a problem said with a verb of each concept.
const std::pair<const char*, const char*> kFix[] = {
    {"lower", "higher"},    {"drop", "higher"},     {"raise", "lower"},   {"hunch", "lean back"},
    {"bend", "straighten"}, {"straighten", "bend"}, {"faster", "slower"}, {"slower", "faster"}};

// "he drops the other hand every time he punches, don't": what he does, then "don't" on its own:
// the order not to do it, which is the fix of the verb (its WordNet concept's opposite, or the
// opposite of a word the grammar reads); std::nullopt when the note is not of that shape.
std::optional<Words> trailing_dont(const Words& w, std::vector<std::string>* said) {
  if (w.size() < 4 || w.back() != "dont" || w[w.size() - 2] != "," || !is_one_of(w[0], {"he", "she", "they"}))
    return std::nullopt;
  Words out(w.begin() + 1, w.end() - 2);
  std::string fix;
  for (const auto& [from, to] : kWords)
    if (out[0] == from) fix = to;
  const auto bases = nlp::base_forms(out[0], nlp::Pos::kVerb);
  const std::string concept_read = fix.empty() && !bases.empty() ? nlp::meaning_of(bases[0]).reads : "";
  for (const auto& [concept_word, to] : kFix)
    if (fix.empty() && concept_read == concept_word) fix = to;
  if (fix.empty()) return std::nullopt;
  if (said)
    said->push_back("read \"" + join_words(w) + "\" as \"" + fix + " " + join_words(Words(out.begin() + 1, out.end())) +
                    "\"");
  out[0] = fix;
  return out;
}

}  // namespace

namespace {

// "zero knee bend", "more elbow bend": a hinge named as the first noun of a compound with its bend
// ("knee bend") names the kind of joint, not one of them (a noun used as a modifier takes no number),
// so both are meant unless a side or a determiner of one is said before it.
Words hinges_of_compounds(const Words& w, std::vector<std::string>* said) {
  Words out = w;
  for (size_t i = 0; i + 1 < w.size(); ++i) {
    if (!is_one_of(w[i], {"knee", "elbow"}) || !is_one_of(w[i + 1], {"bend", "flex", "flexion", "extension"})) continue;
    if (i > 0 && is_one_of(w[i - 1], {"left", "right", "the", "his", "her", "a", "that", "this", "one", "its", "front",
                                      "back", "lead", "rear", "standing", "kicking", "other"}))
      continue;
    out[i] = w[i] + "s";
    if (said) said->push_back("read \"" + w[i] + " " + w[i + 1] + "\" as the bend of both " + out[i]);
  }
  return out;
}

}  // namespace

Words read_description(const Words& said_words, std::vector<std::string>* said) {
  const Words w = read_gaze(hinges_of_compounds(said_words, said), said);
  if (auto order = trailing_dont(w, said)) return *order;
  Words out = w;
  // A description beside an order only says why ("the knee bends too much, straighten it out").
  for (size_t i = 0; i + 1 < w.size(); ++i)
    if (ends_clause(w[i]) &&
        !is_one_of(w[i + 1], {"the", "his", "her", "their", "its", "he", "she", "it", "this", "that"}))
      return w;
  if (auto early = read_early(w, said)) return *early;
  bool subject = false;  // the clause so far is a subject: "his guard", "the left arm"
  // "the bow is too shallow": the depth words the grammar's own states do not hold.
  static const std::pair<const char*, const char*> kTooFix[] = {{"shallow", "deeper"}, {"deep", "shallower"}};
  read_excess(&out, said);
  // "not squatting so deep": the negation stage reads the degree with its verb.
  for (size_t i = 0; i + 1 < out.size() && !says_no(out); ++i) {
    for (const auto& [adj, fix] : kTooFix) {
      if (is_one_of(out[i], {"too", "so"}) && out[i + 1] == adj) {
        if (said) said->push_back("read \"too " + out[i + 1] + "\" as \"" + fix + "\"");
        out.erase(out.begin() + static_cast<long>(i));
        out[i] = fix;
        break;
      }
    }
  }
  for (size_t i = 0; i < out.size(); ++i) {
    const std::string& x = out[i];
    if (ends_clause(x)) {
      subject = false;
      continue;
    }
    if (i == 0 || ends_clause(out[i - 1])) {
      subject = is_one_of(x, {"the", "his", "her", "their", "its", "he", "she", "it", "this", "that"});
      continue;
    }
    if (!subject) continue;
    const bool after_plural = i > 0 && is_one_of(out[i - 1], {"hands", "arms", "feet", "knees", "legs", "elbows",
                                                              "fists", "shoulders", "hips"});
    // "the feet slide": the grammar's note for a sliding foot ("sliding").
    if (after_plural && is_one_of(x, {"slide", "skate", "slip", "drift"})) {
      out[i] = (x.back() == 'e' ? x.substr(0, x.size() - 1) : x + std::string(1, x.back())) +
               "ing";  // "sliding", "slipping"
      subject = false;
      continue;
    }
    // "the punches are short", "his head is down": a state after a copula, and its fix.
    static const std::pair<const char*, const char*> kStates[] = {{"short", "further"}, {"down", "up"}};
    if (i > 1 && is_one_of(out[i - 1], {"is", "are", "stays", "stay", "looks", "look"})) {
      bool fixed = false;
      for (const auto& [state, fix] : kStates) {
        if (x != state) continue;
        if (said) said->push_back("read \"" + out[i - 1] + " " + x + "\" as a problem: \"" + fix + "\"");
        out[i] = fix;
        fixed = true;
      }
      if (fixed) {
        subject = false;
        continue;
      }
    }
    if (x.size() < 4 || (x.back() != 's' && !after_plural) ||
        is_one_of(x, {"is",        "was",   "looks",  "seems", "feels", "goes",    "gets",  "does",
                      "has",       "arms",  "hands",  "legs",  "knees", "feet",    "hips",  "elbows",
                      "shoulders", "fists", "wrists", "steps", "kicks", "punches", "jumps", "this"}))
      continue;
    const auto bases = nlp::base_forms(x, nlp::Pos::kVerb);
    if (bases.empty() || (bases[0] == x && !after_plural)) continue;
    const nlp::Meaning m = nlp::meaning_of(bases[0]);
    for (const auto& [concept, fix] : kFix) {
      if (m.reads != concept) continue;
      if (said) said->push_back("read \"" + x + "\" as a problem: \"" + fix + "\" (" + m.why + ")");
      out[i] = fix;
      drop_degree(&out, i);
      subject = false;
      break;
    }
  }
  return out;
}

bool degree_after_too(const std::string& next) {
  if (next.size() < 3 || is_one_of(next, {"then", "now", "here", "there", "please", "again", "once"})) return false;
  if (!nlp::meaning_of(next, true).reads.empty()) return false;  // "too" before a body word or a prop
  if (!nlp::base_forms(next, nlp::Pos::kAdj).empty()) return true;
  return next.size() > 4 && next.compare(next.size() - 2, 2, "ly") == 0 &&
         !nlp::base_forms(next, nlp::Pos::kAdv).empty();
}

}  // namespace meo::llm::detail
