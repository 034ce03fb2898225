// The parse stage (docs/NATURAL_LANGUAGE.md, "The notes reader"): link-grammar's linkage of each
// clause, mapped back onto the reader's tokens.
#include "notes_parse.hpp"

#include <algorithm>
#include <optional>

#include "nlp/nlp.hpp"
#include "rule_words.hpp"

namespace meo::llm::detail {
namespace {

using Words = std::vector<std::string>;

// The reader's tokens lose apostrophes ("dont", "hes"); the parser reads the contraction.
std::string for_parser(const std::string& x) {
  static const std::pair<const char*, const char*> kContractions[] = {
      {"dont", "don't"},   {"doesnt", "doesn't"}, {"didnt", "didn't"},     {"isnt", "isn't"},
      {"arent", "aren't"}, {"wont", "won't"},     {"cant", "can't"},       {"shouldnt", "shouldn't"},
      {"hes", "he's"},     {"shes", "she's"},     {"theyre", "they're"},   {"thats", "that's"},
      {"wasnt", "wasn't"}, {"werent", "weren't"}, {"couldnt", "couldn't"}, {"its", "it's"},
  };
  for (const auto& [from, to] : kContractions)
    if (x == from) return to;
  return x;
}

// A clause's parse with, for each parsed word, the token it came from (-1 for the walls).
struct ClauseParse {
  nlp::Parse parse;
  std::vector<int> token;
};

// Parses tokens [a, b) and maps each parsed word back onto its token ("he's" is "he" + "'s");
// nothing when the parser is missing, the clause is long or the words do not line up.
std::optional<ClauseParse> parse_clause(const Words& w, size_t a, size_t b) {
  std::string text;
  for (size_t i = a; i < b; ++i) text += (text.empty() ? "" : " ") + for_parser(w[i]);
  auto p = nlp::parse_sentence(text);
  if (!p) return std::nullopt;
  ClauseParse cp{*p, {}};
  size_t t = a;
  std::string got;
  for (const nlp::ParsedWord& pw : p->words) {
    if (pw.word == "LEFT-WALL" || pw.word == "RIGHT-WALL") {
      cp.token.push_back(-1);
      continue;
    }
    if (t >= b) return std::nullopt;
    cp.token.push_back(static_cast<int>(t));
    got += pw.word;
    const std::string want = for_parser(w[t]);
    if (got == want) {
      ++t;
      got.clear();
    } else if (want.compare(0, got.size(), got) != 0) {
      return std::nullopt;
    }
  }
  if (t != b) return std::nullopt;
  return cp;
}

bool starts_with(const std::string& s, const char* p) { return s.rfind(p, 0) == 0; }

bool linking_verb(const std::string& v) {
  return is_one_of(v, {"is", "are", "'s", "'re", "was", "were", "looks", "look", "seems", "seem", "feels", "feel",
                       "appears", "appear"});
}

// The subject and linking verb (their tokens) of a clause whose verb the parse links to a
// predicate; a pronoun subject's verb is left out, a noun subject's verb reads as "are".
struct Predicate {
  int subject = -1, verb = -1;
  bool pronoun = false;
  bool progressive = false;  // "is leaning": a Pg link, what the body does
};

std::optional<Predicate> find_predicate(const ClauseParse& cp) {
  const auto& L = cp.parse.links;
  for (const nlp::ParsedLink& s : L) {
    if (!starts_with(s.label, "S") || s.label == "SI") continue;
    const int v = s.right;
    if (!linking_verb(cp.parse.words[static_cast<size_t>(v)].word)) continue;
    bool pred = false, progressive = false;
    for (const nlp::ParsedLink& p : L) {
      if (p.left != v || p.right <= v) continue;
      pred = pred || starts_with(p.label, "Pa") || starts_with(p.label, "Pv") || starts_with(p.label, "Pg");
      progressive = progressive || starts_with(p.label, "Pg");
    }
    if (!pred) continue;
    Predicate out;
    out.progressive = progressive;
    out.subject = cp.token[static_cast<size_t>(s.left)];
    out.verb = cp.token[static_cast<size_t>(v)];
    if (out.subject < 0 || out.verb < 0) continue;
    out.pronoun = is_one_of(cp.parse.words[static_cast<size_t>(s.left)].word,
                            {"he", "she", "it", "they", "this", "that", "everything", "everyone", "someone"});
    return out;
  }
  return std::nullopt;
}

std::string join_range(const Words& w, size_t a, size_t b) {
  std::string out;
  for (size_t i = a; i < b; ++i) out += (out.empty() ? "" : " ") + w[i];
  return out;
}

// Whether clause [a, b) holds a word that can be a linking verb: only such a clause is parsed.
bool may_link(const Words& w, size_t a, size_t b) {
  for (size_t i = a; i < b; ++i)
    if (linking_verb(w[i]) || is_one_of(w[i], {"hes", "shes", "its", "thats", "theyre"})) return true;
  return false;
}

// One clause [a, b) read through its parse, appended to `out`.
void read_clause(const Words& w, size_t a, size_t b, Words* out, std::vector<std::string>* said) {
  const auto cp = b - a >= 2 && may_link(w, a, b) ? parse_clause(w, a, b) : std::nullopt;
  const auto pred = cp ? find_predicate(*cp) : std::nullopt;
  if (!pred || static_cast<size_t>(pred->verb) + 1 >= b) {
    out->insert(out->end(), w.begin() + static_cast<long>(a), w.begin() + static_cast<long>(b));
    return;
  }
  const size_t s = static_cast<size_t>(pred->subject), v = static_cast<size_t>(pred->verb);
  Words clause(w.begin() + static_cast<long>(a), w.begin() + static_cast<long>(s));
  // A state ("too stiff", "hunched over") stands alone; before what the body does ("leaning back
  // too far") the subject stays, the mark of a description. "hes" is the pronoun and its verb.
  if (!pred->pronoun || pred->progressive) {
    for (size_t i = s; i < v; ++i) clause.push_back(w[i]);
    if (s == v) clause.push_back(w[s].substr(0, w[s].size() - 1));
  }
  if (!pred->pronoun) clause.push_back(w[v] == "is" || w[v] == "are" ? w[v] : "are");
  for (size_t i = v + 1; i < b; ++i) clause.push_back(w[i]);
  if (said != nullptr && (clause.size() != b - a || w[v] != clause[v - a])) {
    said->push_back("read \"" + join_range(w, a, b) + "\" as \"" + join_range(clause, 0, clause.size()) +
                    "\" (link-grammar: \"" + w[v] + "\" links the subject to what it says)");
  }
  out->insert(out->end(), clause.begin(), clause.end());
}

// "arm higher, also slower": "also" that starts a clause of its own change (no body part or side
// right after it) joins the clauses, as "and" does; "also the left hand" repeats the change.
bool joining_also(const Words& w, size_t a, size_t b) {
  if (b - a < 2 || !is_one_of(w[a], {"also", "plus"}) || a == 0) return false;
  const std::string& next = w[a + 1];
  return !is_one_of(next, {"left", "right", "other", "both", "the", "his", "her", "your", "do", "same"}) &&
         find_parts({next}).empty();
}

// "crouch lower on the kick", "squat deeper on the landing": after a posture verb, "on" / "at" the
// moment of another action is the time of the posture, read as "during" it.
void posture_time(Words* clause) {
  Words& c = *clause;
  if (c.empty() || action_of(c[0]) != Action::kSquat) return;
  for (size_t i = 1; i + 2 < c.size(); ++i) {
    const Action a = action_of(c[i + 2]);
    if (is_one_of(c[i], {"on", "at"}) && c[i + 1] == "the" && a != Action::kNone && a != Action::kSquat)
      c[i] = "during";
  }
}

// "bend deeper at the waist", "fold further": a comparative right after a verb that bends the body
// is the bend's degree ("bend at the waist more"), not a direction of the part after it; "bend
// further forward" keeps its words; "from the hips" after such a verb is at the waist.
void bend_degree(Words* clause) {
  Words& c = *clause;
  // "bend from the hips": where the trunk bends, the waist (a hip of its own flexes the leg).
  const bool bends = !c.empty() && is_one_of(c[0], {"bend", "fold", "hinge"});
  for (size_t i = 1; bends && i + 2 < c.size(); ++i)
    if (is_one_of(c[i], {"from", "at"}) && c[i + 1] == "the" && is_one_of(c[i + 2], {"hips", "waist"})) {
      c[i] = "at";
      c[i + 2] = "waist";
    }
  for (size_t i = 0; i + 1 < c.size(); ++i) {
    if (!is_one_of(c[i], {"bend", "fold", "straighten", "arch", "curl", "hunch", "tuck"})) continue;
    if (!is_one_of(c[i + 1], {"deeper", "further", "farther", "lower", "harder"})) continue;
    const bool direction = i + 2 < c.size() && is_one_of(c[i + 2], {"forward", "forwards", "back", "backward",
                                                                    "backwards", "down", "up", "over", "in", "out"});
    if (direction) continue;
    c.erase(c.begin() + static_cast<long>(i + 1));  // the degree goes last: "bend at the waist more"
    c.push_back("more");
    return;
  }
}

}  // namespace

Words read_parse(const Words& words, std::vector<std::string>* said) {
  if (words.size() > 64) return words;
  Words out;
  size_t a = 0;
  for (size_t i = 0; i <= words.size(); ++i) {
    if (i < words.size() && !is_one_of(words[i], {",", "and", "but", "then"})) continue;
    if (joining_also(words, a, i)) ++a;
    const size_t from = out.size();
    read_clause(words, a, i, &out, said);
    Words clause(out.begin() + static_cast<long>(from), out.end());
    posture_time(&clause);
    bend_degree(&clause);
    std::copy(clause.begin(), clause.end(), out.begin() + static_cast<long>(from));
    if (i < words.size()) out.push_back(words[i]);
    a = i + 1;
  }
  return out;
}

}  // namespace meo::llm::detail
