// Clause by clause reading of a note (docs/NATURAL_LANGUAGE.md, "The notes reader").
#include "notes_clauses.hpp"

#include <algorithm>
#include <set>
#include <string>
#include <vector>

#include "meo/core/program/printer.hpp"
#include "meo/llm/rule_translator.hpp"
#include "nlp/concepts.hpp"
#include "nlp/nlp.hpp"
#include "notes_tokens.hpp"
#include "rule_reader.hpp"
#include "rule_text.hpp"
#include "rule_words.hpp"

namespace meo::llm::detail {
namespace {

// A comparative ("higher", "quicker"): a word in -er that WordNet's morphy also reads as another
// adjective ("high"). Empty when the word is none.
std::string comparative(const std::string& x) {
  // "further", "farther": the comparatives of "far", which WordNet keeps as words of their own.
  if (x == "further" || x == "farther") return x;
  if (x.size() < 5 || x.compare(x.size() - 2, 2, "er") != 0) return "";
  const auto bases = nlp::base_forms(x, nlp::Pos::kAdj);
  return std::any_of(bases.begin(), bases.end(), [&](const std::string& b) { return b != x; }) ? x : "";
}

bool degree_word(const std::string& x) {
  return is_one_of(x, {"a", "bit", "little", "lot", "much", "even", "way", "slightly"});
}

// An elliptic clause that is only a comparative and its degree ("make the kick faster and higher",
// "hands lower, and a bit wider") repeats the clause before it with that clause's comparative
// replaced by it, and its degree too when it says one: "make the kick higher", "hands a bit wider".
// A clause before it without a comparative leaves it as it is, and so does a speed comparative after
// one of place ("arm higher and slower": slower is the motion's speed).
void fill_ellipsis(std::vector<Words>* parts) {
  for (size_t k = 1; k < parts->size(); ++k) {
    if ((*parts)[k].empty() || (*parts)[k].size() > 4) continue;
    const Words cur = read_tokens((*parts)[k], nullptr);  // "highr" -> "higher"
    bool said = false;
    bool only = !cur.empty();
    for (const std::string& x : cur) {
      const bool c = !comparative(x).empty();
      said = said || c;
      only = only && (c || degree_word(x));
    }
    if (!only || !said) continue;
    Words prev = read_tokens((*parts)[k - 1], nullptr);
    // "arm higher and slower": a speed after a change of place is the motion's speed, no ellipsis.
    const auto speed = [](const std::string& x) { return is_one_of(x, {"faster", "slower", "quicker"}); };
    const bool cur_speed = std::any_of(cur.begin(), cur.end(), speed);
    for (size_t i = prev.size(); i-- > 0;) {
      if (comparative(prev[i]).empty()) continue;
      if (cur_speed && !speed(prev[i])) break;
      size_t from = i;  // "a bit faster and much higher": its own degree; "a bit faster and higher": the same
      const bool own_degree = std::any_of(cur.begin(), cur.end(), degree_word);
      while (own_degree && from > 0 && degree_word(prev[from - 1])) --from;
      Words filled(prev.begin(), prev.begin() + static_cast<long>(from));
      filled.insert(filled.end(), cur.begin(), cur.end());
      filled.insert(filled.end(), prev.begin() + static_cast<long>(i + 1), prev.end());
      (*parts)[k] = filled;
      break;
    }
  }
}

// "punches faster kicks higher": a clause that already pairs an action or body part with a comparative
// ends where another action or part is said with its own comparative.
bool run_on_pair(const Words& cur, const Words& w, size_t i) {
  const auto names = [](const std::string& x) { return action_of(x) != Action::kNone || !find_parts({x}).empty(); };
  const auto compares = [](const std::string& x) { return !comparative(x).empty() || is_one_of(x, {"further"}); };
  // "kick higher faster": a speed right after a comparative of place is a change of its own.
  const auto speed = [](const std::string& x) { return is_one_of(x, {"faster", "slower", "quicker"}); };
  if (i > 0 && speed(w[i]) && compares(w[i - 1]) && !speed(w[i - 1]) && std::any_of(cur.begin(), cur.end(), names))
    return true;
  if (i + 1 >= w.size() || !names(w[i]) || !compares(w[i + 1])) return false;
  return std::any_of(cur.begin(), cur.end(), names) && std::any_of(cur.begin(), cur.end(), compares);
}

// The clauses of a note, split at , ; : . and the words "and", "also", "plus"; each without its
// leading joiner and a trailing "too" / "as well" (which here only says "and this as well").
std::vector<std::string> clauses_of(const std::string& note) {
  const Words w = tokenize(note);
  std::vector<Words> parts(1);
  // A run-on note ("raise the arms lower the head"): an order verb after a clause that already has
  // its own verb and body part starts the next clause.
  static const char* const kOrders[] = {"raise", "lower", "lift", "bend", "straighten", "lean", "keep", "move",
                                        "bring", "drop",  "tuck", "push", "pull",       "put",  "hold", "make"};
  const auto order = [](const std::string& x) {
    for (const char* o : kOrders)
      if (x == o) return true;
    return false;
  };
  for (size_t i = 0; i < w.size(); ++i) {
    // "kick hihger adn faster": a short word the spelling stage reads as "and" joins as "and" does.
    const bool short_word =
        w[i].size() >= 3 && w[i].size() <= 4 && w[i] != "and" && !known_word(w[i]) && !nlp::spelled_right(w[i]);
    const std::string x = short_word && read_tokens({w[i]}, nullptr) == Words{"and"} ? "and" : w[i];
    const Words& cur = parts.back();
    const bool run_on = order(x) && !cur.empty() && order(cur.front()) && !find_parts(cur).empty() && i > 0 &&
                        !is_one_of(w[i - 1], {"to", "and", "then", "not", "dont"}) &&
                        (find_parts({w[i - 1]}).empty() || comparative(x).empty());  // "drop the knee lower"
    if (run_on || run_on_pair(cur, w, i)) parts.emplace_back();
    // "bow deeper but come up quicker": "but" joins two changes as "and" does, when the clause before
    // it already asks one (has its own comparative or order verb); "not the knees but the back" stays.
    const bool but = x == "but" && !cur.empty() && !is_one_of(cur.front(), {"not", "no", "dont"}) &&
                     std::any_of(cur.begin(), cur.end(), [&](const std::string& y) {
                       return !comparative(y).empty() || order(y) || action_of(y) != Action::kNone;
                     });
    if (x == "," || x == "and" || x == "also" || x == "plus" || but) {
      if (!parts.back().empty()) parts.emplace_back();
      continue;
    }
    parts.back().push_back(x);
  }
  fill_ellipsis(&parts);
  std::vector<std::string> out;
  for (Words& p : parts) {
    if (!p.empty() && p.back() == "too") p.pop_back();
    if (p.size() >= 2 && p[p.size() - 2] == "as" && p.back() == "well") p.resize(p.size() - 2);
    if (!p.empty() && (p.front() == "then" || p.front() == "but")) p.erase(p.begin());
    if (p.empty()) continue;
    out.push_back(join(p));
  }
  return out;
}

bool refers_back(const std::string& clause) {
  const Words w = tokenize(clause);
  for (size_t i = 0; i < w.size(); ++i) {
    // "get that hand up": a demonstrative before a body part names the part, it refers to nothing before.
    if (is_one_of(w[i], {"this", "that", "those", "these"}) && i + 1 < w.size() && !find_parts({w[i + 1]}).empty())
      continue;
    // "keep that chin down": a word WordNet puts in a body part is a part as well.
    const std::string next = i + 1 < w.size() ? w[i + 1] : "";
    const bool demonstrative = is_one_of(w[i], {"this", "that"}) && !next.empty();
    if (demonstrative && !nlp::meaning_of(next, true).reads.empty() && find_parts({next}).empty() &&
        action_of(next) == Action::kNone)
      continue;
    // "not that much lean", "that high": a demonstrative before a degree is an adverb, no pronoun.
    if (demonstrative && !is_one_of(next, {"one", "ones", "same", "other", "again"}) &&
        (is_one_of(next, {"much", "many"}) || !nlp::base_forms(next, nlp::Pos::kAdj).empty() ||
         !nlp::base_forms(next, nlp::Pos::kAdv).empty()))
      continue;
    if (is_one_of(w[i], {"it", "them", "this", "that", "those", "one", "ones", "other", "same", "again"})) return true;
  }
  return false;
}

// A clause that states a problem instead of an order ("the dancer's too upright", "the guard is
// sloppy"): it starts with a determiner or a name, not a verb.
bool describes(const std::string& clause) {
  const Words w = tokenize(clause);
  return !w.empty() && has_any({w[0]}, {"the", "his", "her", "their", "its", "he", "she", "it", "this", "that"}) &&
         has_any(w, {"is", "are", "was", "were", "looks", "look", "seems", "feels", "too", "dancers", "hes", "shes",
                     "its", "isnt", "arent"});
}

bool speed_only(const Translation& t) {
  for (const auto& op : t.program.ops)
    if (op.kind != program::OpKind::kChangeSpeed) return false;
  return !t.program.ops.empty();
}

// What a program changes: each op's kind, joint and way ("jump higher and further" moves the waist
// two ways: two changes, where one way alone is one).
std::set<std::string> changes(const Translation& t) {
  std::set<std::string> out;
  if (t.kind != Translation::Kind::kProgram) return out;
  for (const auto& op : t.program.ops)
    out.insert(std::to_string(static_cast<int>(op.kind)) + op.joint + " " + op.direction);
  return out;
}

}  // namespace

std::optional<Translation> read_by_clauses(const TranslationRequest& req, const Translation& whole) {
  if (whole.kind == Translation::Kind::kRestore || req.instruction.size() > 400) return std::nullopt;
  const auto clauses = clauses_of(req.instruction);
  if (clauses.size() < 2 || clauses.size() > 6) return std::nullopt;
  // "not the knees, the back": the whole note read as the last edit on another part
  // (rule_followups.cpp); its first clause only says what the note does not mean.
  const bool corrected = std::any_of(whole.assumptions.begin(), whole.assumptions.end(), [](const std::string& a) {
    return a.find("takes the place of the part the last edit changed") != std::string::npos;
  });
  if (corrected && tokenize(clauses[0])[0] == "not") return std::nullopt;
  Translation out;
  std::vector<std::string> left_out;
  // A description beside an order says why, the order says what (as in a whole sentence: rule_translator.cpp,
  // apply_notes()).
  const bool orders = std::any_of(clauses.begin(), clauses.end(), [](const std::string& c) { return !describes(c); });
  for (const std::string& c : clauses) {
    if (orders && describes(c)) {
      left_out.push_back(c);
      continue;
    }
    TranslationRequest r = req;
    r.instruction = c;
    Reader reader(r);
    auto t = reader.read();
    // An order to a part that the grammar alone refuses gets the later stages' reading too (WordNet's
    // concepts, the motion's limb, the best guess), as the clause said alone would.
    // Only a clause that orders a part ("keep that chin down"): a time clause is read with its order.
    const Words cw = tokenize(c);
    // "chop lower and faster": a movement's verb (in WordNet) with a comparative orders its degree
    // too; a lone comparative ("lower" split from "drop the hand a little lower") is no such order.
    const bool degree = cw.size() >= 2 && cw.size() <= 4 && comparative(cw[0]).empty() &&
                        !comparative(cw.back()).empty() && !nlp::base_forms(cw[0], nlp::Pos::kVerb).empty();
    const bool orders_part =
        !cw.empty() && (degree || (is_verb(cw[0]) && std::any_of(cw.begin(), cw.end(), [](const std::string& x) {
                                     return !find_parts({x}).empty() ||
                                            (action_of(x) == Action::kNone && !nlp::meaning_of(x, true).reads.empty());
                                   })));
    if (t.ok() && t->kind == Translation::Kind::kNotUnderstood && orders_part) {
      RuleTranslator alone;
      if (auto a = alone.translate(r); a.ok() && a->kind == Translation::Kind::kProgram) t = std::move(a);
    }
    if (!t.ok() || t->kind == Translation::Kind::kRestore) return std::nullopt;
    if (t->kind == Translation::Kind::kNotUnderstood) {
      // A clause that names the body is left out only when the note as a whole was not understood.
      if (!find_parts(tokenize(c)).empty() && whole.kind != Translation::Kind::kNotUnderstood) return std::nullopt;
      left_out.push_back(c);
      continue;
    }
    // A clause that refers back keeps the note whole, unless the whole note was refused: then its own
    // reading of the pronoun (named in its assumptions) is the best reading there is.
    if (refers_back(c) && !speed_only(*t) && whole.kind != Translation::Kind::kNotUnderstood) return std::nullopt;
    if (out.program.ops.empty())
      out.program = t->program;
    else
      out.program.ops.insert(out.program.ops.end(), t->program.ops.begin(), t->program.ops.end());
    out.message += (out.message.empty() ? "" : "; ") + t->message;
    for (const auto& a : t->assumptions) out.assumptions.push_back(a);
  }
  if (out.program.ops.empty()) return std::nullopt;
  drop_repeated_ops(&out.program.ops);
  const auto said = changes(out), read_whole = changes(whole);
  // More: the whole note was refused; or the clauses say all the whole reading says and more; or,
  // every clause read and none left out, they name more changes than the whole reading does.
  const bool more =
      whole.kind == Translation::Kind::kNotUnderstood ||
      (said.size() > read_whole.size() &&
       (std::includes(said.begin(), said.end(), read_whole.begin(), read_whole.end()) || left_out.empty()));
  if (!more) return std::nullopt;
  for (const std::string& c : left_out) {
    out.assumptions.push_back("left out \"" + c + "\": nothing in it maps to a body part, a change or a time");
    out.message += "; left out \"" + c + "\"";
  }
  out.kind = Translation::Kind::kProgram;
  return out;
}

void drop_repeated_ops(std::vector<program::Op>* ops) {
  std::vector<std::string> seen;
  std::vector<program::Op> kept;
  // "tuck that chin, eyes up": a joint turned both ways at the same time cannot do both, so the way
  // said first stands (the eyes look up from under the tucked head); so does a joint moved both ways
  // ("kick lower, nobody kicks that high": the reason's "high" is no second change).
  const auto undone = [&](const program::Op& op) {
    if (op.kind != program::OpKind::kRotate && op.kind != program::OpKind::kTranslate) return false;
    static const std::pair<const char*, const char*> kWays[] = {
        {"flex", "extend"}, {"up", "down"}, {"forward", "backward"}, {"left", "right"}, {"inward", "outward"}};
    return std::any_of(kept.begin(), kept.end(), [&](const program::Op& k) {
      bool opposite = false;
      for (const auto& [a, b] : kWays)
        opposite = opposite || (k.direction == a && op.direction == b) || (k.direction == b && op.direction == a);
      return k.kind == op.kind && k.joint == op.joint && opposite &&
             program::print_time(k.time) == program::print_time(op.time);
    });
  };
  for (const program::Op& op : *ops) {
    const std::string said = program::print_op(op);
    if (std::find(seen.begin(), seen.end(), said) != seen.end() || undone(op)) continue;
    seen.push_back(said);
    kept.push_back(op);
  }
  *ops = std::move(kept);
}

bool hold_at_last_moment(const std::vector<std::string>& words, const std::vector<program::Op>& before,
                         std::vector<program::Op>* ops) {
  if (!has_any(words, {"hold", "freeze", "pause"})) return false;
  for (const std::string& x : words) {
    if (!is_one_of(x, {"hold", "freeze", "pause", "it",     "there", "that", "this",   "the", "pose", "position",
                       "then", "for",    "a",     "moment", "beat",  "bit",  "second", "and", "just", "briefly"}))
      return false;
  }
  for (auto op = before.rbegin(); op != before.rend(); ++op) {
    if (op->time.fn != program::TimeFn::kWhenJoint || op->kind == program::OpKind::kChangeSpeed ||
        op->time.occurrence == "all")
      continue;
    program::Op pause;
    pause.kind = program::OpKind::kChangeSpeed;
    pause.speed = "pause";
    pause.time = op->time;
    *ops = {pause};
    return true;
  }
  return false;
}

}  // namespace meo::llm::detail
