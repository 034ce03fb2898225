// The reader and the session's history (rule_reader.hpp; docs/NATURAL_LANGUAGE.md, "How an instruction is
// read"): undo, "less", meta instructions, "no, the other hand", "again", and the last program.
#include <algorithm>

#include "notes_undo.hpp"
#include "rule_text.hpp"

namespace meo::llm::detail {
using program::Op;
using program::OpKind;

// ---- the session's history -------------------------------------------------------------------

std::optional<program::Program> Reader::last_program(const std::string* limb) const {
  auto has_side = [](const program::Program& p, const std::string& l) {
    for (const Op& op : p.ops) {
      for (const std::string* j : {&op.joint, &op.target, &op.time.joint}) {
        if ((j->rfind("left_", 0) == 0 || j->rfind("right_", 0) == 0) && of_limb(*j, l)) return true;
      }
    }
    return false;
  };
  int i = latest_;
  while (i >= 1) {
    const SessionEntry& e = s_.entry(i);
    if (e.ir && (!limb || has_side(*e.ir, *limb))) return *e.ir;  // the typed history, not its text
    i = e.loaded_from;
  }
  return std::nullopt;
}

// "undo", "undo the last two changes", "scrap that", "go back to the original", "start over": a
// sentence made only of undo words. Undo after undo keeps stepping back, as Session::undo() does
// (Session::undo_target()); "two" / "twice" steps back that many edits, "the original" to motion_0.
std::optional<Translation> Reader::read_undo() {
  static const std::initializer_list<const char*> kVerb = {
      "undo",    "revert", "scrap",  "cancel", "discard", "forget",    "scratch", "rollback", "reset",
      "restart", "remove", "delete", "erase",  "reverse", "nevermind", "restore", "rewind",   "ignore"};
  static const std::initializer_list<const char*> kFiller = {
      "that",    "it",       "this",   "the",       "last",    "latest",     "previous", "change",  "changes", "edit",
      "edits",   "step",     "steps",  "one",       "ones",    "my",         "those",    "them",    "these",   "please",
      "just",    "actually", "oops",   "no",        "wait",    "hmm",        "ugh",      "sorry",   "go",      "back",
      "to",      "how",      "was",    "before",    "all",     "everything", "original", "version", "two",     "three",
      "twice",   "thrice",   "2",      "3",         "again",   "mind",       "never",    "out",     "take",    "put",
      "start",   "over",     "roll",   "beginning", "scratch", "from",       "of",       "way",     "what",    "i",
      "did",     "had",      "made",   "first",     "motion",  "clip",       "and",      "let",     "lets",    "s",
      "nope",    "worse",    "better", "liked",     "prefer",  "preferred",  "was",      "is",      "looked",  "thats",
      "changed", "mind",     "looks",  "wrong",     "bad",     "both",       "ctrl",     "z",       "cmd"};
  const bool said = has_any(w_, kVerb) || has_phrase(w_, "go back") || has_phrase(w_, "take that back") ||
                    has_phrase(w_, "take it back") || has_phrase(w_, "start over") || has_phrase(w_, "roll back") ||
                    has_phrase(w_, "never mind") || has_phrase(w_, "put it back") || has(w_, "back") ||
                    has_phrase(w_, "ctrl z") || has_phrase(w_, "take that out") || has_phrase(w_, "take it out") ||
                    (has(w_, "before") && has_any(w_, {"better", "liked", "prefer", "preferred"}));
  // "ditch both of those", "throw that away and start again", "return to it": a verb WordNet reads as
  // discarding, or going back to or starting again, is an undo as well (notes_undo.hpp).
  bool discarded = has_phrase(w_, "start again") || has_phrase(w_, "return to");
  for (size_t i = 0; i < w_.size() && !discarded; ++i) discarded = discards(w_, i);
  if (!said && !discarded) return std::nullopt;
  // "undo the kick change", "revert the arm": a sentence that starts with undo is one, whatever it names.
  const bool leads = is_any(w_[0], {"undo", "revert"});
  for (const auto& x : w_) {
    // "the raw mocap": a word that names nothing of an edit says which version, it asks no change.
    // "i liked it more": a degree of liking, not of a change.
    const bool liking = is_any(x, {"more", "less"}) && has_any(w_, {"liked", "like", "prefer", "preferred"});
    const bool neutral = (said || discarded) && (names_no_edit(x) || liking);
    if (!leads && x != "," && !is_any(x, kVerb) && !is_any(x, kFiller) && x.rfind("motion_", 0) != 0 && !neutral &&
        !discards(w_, static_cast<size_t>(&x - w_.data())) && !(discarded && is_any(x, {"away", "out"})))
      return std::nullopt;
  }
  if (latest_ == 0) return not_understood("There is nothing to undo: no edit has been made yet.");
  // "go back to motion_1": that motion.
  for (const auto& x : w_) {
    const auto n = x.rfind("motion_", 0) == 0 ? program::motion_index(x) : std::nullopt;
    if (!n) continue;
    if (*n < 0 || *n > latest_) {
      return not_understood("There is no " + x + " to go back to: the session has motion_0 to motion_" +
                            std::to_string(latest_) + ".");
    }
    Translation t;
    t.kind = Translation::Kind::kRestore;
    t.restore = *n;
    t.undo = true;
    t.message = "undo: back to " + x;
    return t;
  }
  const bool original = has_any(w_, {"original", "everything", "beginning", "reset", "restart"}) ||
                        has_phrase(w_, "start over") || has_phrase(w_, "start again") ||
                        has_phrase(w_, "from scratch") || has_phrase(w_, "all the");
  const int steps = original                                     ? 1 << 20
                    : has_any(w_, {"three", "thrice", "3"})      ? 3
                    : has_any(w_, {"two", "twice", "2", "both"}) ? 2
                                                                 : 1;
  int target = s_.undo_target(latest_);
  if (target < 0) return not_understood("There is nothing left to undo: the session is back at motion_0.");
  for (int k = 1; k < steps && target > 0; ++k) {
    int i = target;
    while (i > 0 && s_.entry(i).undo) i = s_.entry(i).loaded_from;
    target = i > 0 ? std::max(0, s_.entry(i).loaded_from) : 0;
  }
  Translation t;
  t.kind = Translation::Kind::kRestore;
  t.restore = target;
  t.undo = true;
  t.message = "undo: back to motion_" + std::to_string(t.restore);
  return t;
}

// "less", "tone it down", "not so much", "make it smaller": the last edit again, from the motion it was
// applied to, one amount smaller (a_lot -> normal -> slightly).
std::optional<Translation> Reader::read_less(const std::optional<program::Program>& last) {
  static const std::initializer_list<const char*> kWords = {
      "less",   "smaller", "a",    "bit",    "little", "slightly", "it",   "that", "thats",
      "please", "now",     "just", "much",   "so",     "not",      "make", "way",  "lot",
      "tad",    "the",     "edit", "change", "bit",    "do",       "a",    "and",  ","};
  static const std::initializer_list<const char*> kThan = {"no", "than", "before", "last",
                                                           "time"};  // "nah, less than that"
  if (!has_any(w_, {"less", "smaller"})) return std::nullopt;
  for (const auto& x : w_) {
    if (!is_any(x, kWords) && !is_any(x, kThan)) return std::nullopt;
  }
  if (!last) return std::nullopt;
  program::Program p = *last;
  for (Op& op : p.ops) {
    if (op.kind == OpKind::kFixJoint) continue;
    op.amount = op.amount == "a_lot" ? "normal" : "slightly";
  }
  const auto load = program::motion_index(p.load);
  if (!load) return std::nullopt;
  return make(p.ops, *load, "the last edit, smaller, applied to " + p.load);
}

// undo, "no, the other hand", again / "and higher".
std::optional<Translation> Reader::read_meta() {
  const std::string all = join(w_);
  if (auto u = read_undo()) return u;
  auto last = last_program();
  if (auto f = read_followup(last)) return f;
  if (auto c = read_side_swap(last)) return c;
  if (auto l = read_less(last)) return l;
  // "do it again but with the other hand": the last edit once more, mirrored, on top of it.
  if (has(w_, "again") && has_any(w_, {"other", "opposite"}) && !has_direction(w_) && last) {
    program::Program p = *last;
    for (Op& op : p.ops) mirror(&op, "");
    return make(p.ops, latest_, "the last edit again on the other side, on motion_" + std::to_string(latest_));
  }
  return read_repeat(last, all);
}

// "no, the other hand", "wrong side", "swap sides", "mirror it": the last edit on the other side, in
// place of it.
std::optional<Translation> Reader::read_side_swap(const std::optional<program::Program>& last) {
  const bool also = has_any(w_, {"too", "also", "both"});
  const bool swap = has_any(w_, {"swap", "switch", "flip", "mirror", "mirrored"}) && !has_direction(w_) &&
                    (w_.size() <= 5 || has_any(w_, {"side", "sides", "hands", "legs", "arms", "feet"}));
  const bool wrong = has(w_, "wrong") && !has_predicate(w_) &&
                     has_any(w_, {"side", "hand", "arm", "leg", "foot", "one", "knee", "elbow"});
  const bool correction =
      !also && (swap || wrong ||
                (has_any(w_, {"other", "opposite"}) &&
                 (has_any(w_, {"no", "not", "wrong", "instead"}) || (w_.size() <= 5 && !has_predicate(w_)))));
  if (correction) {
    // "the other leg" switches the legs only; "the other side" everything.
    std::string limb;
    for (const PartRef& part : find_parts(w_)) {
      if (leg_part(part.part)) limb = "leg";
      if (arm_part(part.part)) limb = "arm";
    }
    auto sided = last_program(&limb);
    // "try bringing the other hand up instead" with no sided edit before it: a change of its own,
    // whose "other" is the limb the motion does not move (rule_sides.cpp).
    if (!sided && has_predicate(w_)) return std::nullopt;
    if (!sided) {
      return not_understood(last ? "No earlier edit has a left or right " +
                                       (limb.empty() ? std::string("side") : limb) + " to switch."
                                 : "There is no earlier edit to switch to the other side.");
    }
    program::Program p = *sided;
    bool changed = false;
    for (Op& op : p.ops) {
      // "bend the knee more on the kick" then "no, the other one": the time is the kick's (another
      // joint's event), which the correction of the part does not move; a joint's own moment moves with it.
      // A part with no side ("the waist on the landing") has only its time to switch.
      const std::string at = op.time.joint, end = op.end ? op.end->joint : "", joint = op.joint;
      changed = mirror(&op, limb) || changed;
      const bool own = at.empty() || at == joint || op.joint == joint;
      if (!own) op.time.joint = at;
      if (!own && op.end) op.end->joint = end;
    }
    if (!changed) return not_understood("The last edit has no left or right side to switch.");
    // The correction replaces the last edit: start again from the motion it was applied to.
    const int load = *program::motion_index(p.load);
    return make(p.ops, load, "the other side of the last edit, applied to " + p.load);
  }
  return std::nullopt;
}

// "again", "higher", "even higher", "a bit more": the last edit once more on the latest motion, with
// the new amount or direction. `all` is the note's words joined.
std::optional<Translation> Reader::read_repeat(const std::optional<program::Program>& last, const std::string& all) {
  const bool again = all == "again" || has_phrase(w_, "do it again") || has_phrase(w_, "do that again") ||
                     has_phrase(w_, "once more") || all == "repeat" || all == "more" || all == "even more" ||
                     has_phrase(w_, "one more time") || has_phrase(w_, "same again") || all == "repeat that" ||
                     all == "again please";
  // "higher", "and higher", "even higher", "higher still", "a bit more": only comparatives and intensity words.
  static const char* kComparative[] = {
      "higher",   "lower", "further", "farther", "more", "wider", "even", "a",  "bit",  "little",  "lot", "much", "way",
      "slightly", "still", "again",   ",",       "and",  "now",   "yet",  "up", "down", "forward", "out", "back"};
  // Words that make a follow-up only when there is an edit to follow: "make it bigger", "push it further please".
  static const char* kFollowUp[] = {"make", "it", "that", "please", "just", "bigger", "stronger", "do", "go",
                                    "push", "of", "good", "is",     "its",  "thats",  "now",      "but"};
  const bool and_then = !raw_.empty() && raw_[0] == "and";  // "and up": the same part, a new direction
  bool comparative_only =
      !w_.empty() && (has_any(w_, {"higher", "lower", "further", "farther", "more", "wider", "bigger", "stronger"}) ||
                      (and_then && has_any(w_, {"up", "down", "forward", "out", "back"})));
  bool follow_up = false;
  for (const auto& x : w_) {
    bool ok = false, extra = false;
    for (const char* c : kComparative) ok = ok || x == c;
    for (const char* c : kFollowUp) extra = extra || x == c;
    follow_up = follow_up || (!ok && extra);
    comparative_only = comparative_only && (ok || extra);
  }
  if (follow_up && !last) comparative_only = false;
  if ((again || comparative_only) && !has_any(w_, {"faster", "slower", "quicker"})) {
    if (!last) return not_understood("There is no earlier edit to repeat.");
    program::Program p = *last;
    const std::string amount = amount_of(w_);
    // "and higher" after "punch further": the same joint and time, the new direction.
    static const std::pair<const char*, const char*> kDir[] = {
        {"higher", "up"}, {"lower", "down"}, {"further", "forward"}, {"farther", "forward"}, {"wider", "outward"},
        {"up", "up"},     {"down", "down"},  {"forward", "forward"}, {"out", "outward"},     {"back", "backward"}};
    std::string dir;
    for (const auto& [word, d] : kDir) {
      if (has(w_, word)) dir = d;
    }
    if (!dir.empty()) p = last_moving_program(p);
    for (Op& op : p.ops) {
      if (amount != "normal") op.amount = amount;
      if (has(w_, "even")) op.amount = "a_lot";
      if (!dir.empty() && op.kind == OpKind::kTranslate && (op.joint != "waist" || dir == "up" || dir == "down")) {
        if (op.direction != dir) op.amount = amount;
        op.direction = dir;
      }
    }
    return make(p.ops, latest_, "the last edit again, on motion_" + std::to_string(latest_));
  }
  return std::nullopt;
}

}  // namespace meo::llm::detail
