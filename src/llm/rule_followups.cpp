// Follow-ups that change one thing of the last edit (docs/NATURAL_LANGUAGE.md, "Two changes, negation, descriptions,
// follow-ups"): "the second one only", "just the first kick", "every time" pick its occurrence; "no, forward",
// "back instead" its direction. The history is read as typed programs; the follow-up replaces the
// last edit, starting again from the motion it was applied to.
#include <algorithm>

#include "meo/core/program/parser.hpp"
#include "rule_reader.hpp"

namespace meo::llm::detail {

using program::Op;
using program::OpKind;

namespace {

// "first" .. "fifth", "1st" .. "5th": the number; "every" / "each" / "all": "all"; else "".
std::string occurrence_word(const Words& w) {
  static const char* const kOrdinals[][2] = {{"first", "1"}, {"1st", "1"}, {"second", "2"}, {"2nd", "2"},
                                             {"third", "3"}, {"3rd", "3"}, {"fourth", "4"}, {"4th", "4"},
                                             {"fifth", "5"}, {"5th", "5"}};
  for (const auto& x : w) {
    for (const auto& o : kOrdinals)
      if (x == o[0]) return o[1];
    if (is_one_of(x, {"every", "each", "all"})) return "all";
  }
  return "";
}

// The rotation direction a direction word gives a joint of the last edit ("" when none fits).
std::string rotation_for(const std::string& joint, const std::string& word) {
  const bool spine = joint == "waist" || joint == "head";
  if (spine && is_one_of(word, {"forward", "forwards", "down"})) return "flex";
  if (spine && is_one_of(word, {"back", "backward", "backwards", "up"})) return "extend";
  return "";
}

std::string translation_for(const std::string& word) {
  static const char* const kDirs[][2] = {{"up", "up"},         {"higher", "up"},         {"down", "down"},
                                         {"lower", "down"},    {"forward", "forward"},   {"forwards", "forward"},
                                         {"back", "backward"}, {"backward", "backward"}, {"out", "outward"},
                                         {"in", "inward"}};
  for (const auto& d : kDirs)
    if (word == d[0]) return d[1];
  return "";
}

}  // namespace

// "way too high now", "a bit lower" after a rotation of a shoulder or hip: the rotation back, on top
// of the last edit (the comparative follow-up of read_meta() changes only translations).
std::optional<Translation> Reader::read_rotation_back(const std::optional<program::Program>& last) {
  const bool words_ok = std::all_of(w_.begin(), w_.end(), [](const std::string& x) {
    return is_one_of(x, {"too", "way", "a", "bit", "little", "now", "lower", "higher", "much", "slightly", "even",
                         "just", "ok", "okay", "hmm", ",", "still", "then"});
  });
  const bool lower = has(w_, "lower"), higher = has(w_, "higher");
  if (!words_ok || lower == higher) return std::nullopt;
  program::Program p = *last;
  for (Op& op : p.ops) {
    const bool limb = op.joint.find("shoulder") != std::string::npos || op.joint.find("hip") != std::string::npos;
    if (op.kind != OpKind::kRotate || !limb) return std::nullopt;
    const bool up = op.direction == "flex" || op.direction == "abduct";
    if (up != lower) return std::nullopt;  // the same way: read_meta() repeats it
    op.direction = op.direction == "flex"     ? "extend"
                   : op.direction == "abduct" ? "adduct"
                   : op.direction == "extend" ? "flex"
                                              : "abduct";
    op.amount = amount_of(w_);
  }
  return make(p.ops, latest_, "the last edit back the other way, on motion_" + std::to_string(latest_));
}

namespace {

// The last edit's ops moved onto part `q` (both sides of a paired part unless `q` has one), the same
// change at the same time; empty when the change does not fit the part (a translation needs a hand
// or foot, a knee or elbow only bends or straightens).
std::vector<Op> ops_on_part(const program::Program& last, const PartRef& q) {
  const bool paired = q.part != Part::kHead && q.part != Part::kChest && q.part != Part::kWaist;
  const bool mover = q.part == Part::kHand || q.part == Part::kFoot;
  std::vector<Side> sides = {Side::kLeft, Side::kRight};
  if (q.side == Side::kLeft || q.side == Side::kRight) sides = {q.side};
  if (!paired) sides = {Side::kLeft};
  std::vector<Op> out;
  for (const Op& op : last.ops) {
    if ((op.kind == OpKind::kTranslate) != mover || (op.kind != OpKind::kTranslate && op.kind != OpKind::kRotate))
      return {};
    const bool hinge = q.part == Part::kKnee || q.part == Part::kElbow;
    if (op.kind == OpKind::kRotate && hinge && op.direction != "flex" && op.direction != "extend") return {};
    for (Side s : sides) {
      Op o = op;
      o.joint = joint_name(q.part, s);
      if (std::none_of(out.begin(), out.end(), [&](const Op& x) { return x.joint == o.joint; })) out.push_back(o);
    }
  }
  return out;
}

// The one part a follow-up names, when every other word is one of `allowed` (or a side).
std::optional<PartRef> only_part(const Words& w, std::initializer_list<const char*> allowed) {
  const auto parts = find_parts(w);
  if (parts.size() != 1) return std::nullopt;
  for (const auto& x : w)
    if (x != parts[0].word && !is_one_of(x, allowed) &&
        !is_one_of(x, {"the", "his", "her", "their", "left", "right", "both"}))
      return std::nullopt;
  return parts[0];
}

}  // namespace

namespace {

// "not the knees, the back", "no, not the arms, the knees": the note as typed starts by naming what it
// does not mean (read_negation() leaves that clause out), so the part after it takes its place.
bool typed_correction(const std::string& instruction) {
  const Words t = tokenize(instruction);
  size_t i = 0;
  while (i < t.size() && is_one_of(t[i], {"no", "nah", "nope", ",", "i", "mean"})) ++i;
  if (i + 2 >= t.size() || t[i] != "not") return false;
  const auto comma = std::find(t.begin() + static_cast<long>(i), t.end(), ",");
  return comma != t.end() && !find_parts(Words(t.begin() + static_cast<long>(i), comma)).empty();
}

}  // namespace

// "use the knees instead", "with the hips instead", "not the knees, the back": the last edit on another
// part, the same change at the same time, applied to the motion the last edit was applied to.
std::optional<Translation> Reader::read_part_instead(const std::optional<program::Program>& last) {
  if (!has_any(w_, {"instead", "rather"}) && !typed_correction(req_.instruction)) return std::nullopt;
  auto q = only_part(
      w_, {"use", "with", "do", "it", "instead", "rather", "no", ",", "try", "bend", "from", "of", "that", "please"});
  // "the back", "his spine": the body's back, which bends at the waist (not the direction "back").
  for (size_t i = 0; !q && i + 1 < w_.size() && w_.size() <= 4; ++i) {
    if (is_one_of(w_[i], {"the", "his", "her", "their", "your"}) && is_one_of(w_[i + 1], {"back", "spine"})) {
      q = PartRef{};
      q->part = Part::kWaist;
      q->word = w_[i + 1];
    }
  }
  if (!q) return std::nullopt;
  const std::vector<Op> out = ops_on_part(*last, *q);
  const auto load = program::motion_index(last->load);
  if (out.empty() || !load) return std::nullopt;
  notes_.push_back("\"" + q->word + "\" takes the place of the part the last edit changed");
  return make(out, *load, "the last edit on the " + q->word + " instead, applied to " + last->load);
}

// "now the elbows too", "and the shoulders as well": the last edit on another kind of part as well,
// on the latest motion. A part of the kind the last edit changed ("the right hand too") is the
// other side, read by resolve_also().
std::optional<Translation> Reader::read_part_too(const std::optional<program::Program>& last) {
  if (!has_any(w_, {"too", "also", "well"}) && (w_.empty() || w_[0] != "and")) return std::nullopt;
  const auto q = only_part(w_, {"too", "also", "as", "well", "and", "now", "do", "same", "the", "with", "for", ","});
  if (!q) return std::nullopt;
  for (const Op& op : last->ops)
    if (op.joint == joint_name(q->part, Side::kLeft) || op.joint == joint_name(q->part, Side::kRight))
      return std::nullopt;
  const std::vector<Op> out = ops_on_part(*last, *q);
  if (out.empty()) return std::nullopt;
  notes_.push_back("\"" + q->word + " too\": the change of the last edit (" + last->load + " -> " + last->save +
                   ") on the " + q->word + " as well");
  return make(out, latest_, "the last edit on the " + q->word + " too, on motion_" + std::to_string(latest_));
}

// "do both", "more on both", "both sides": the last edit on both sides of the body. With "more" it is
// asked again on top of the latest motion; without, it replaces the last edit, from the motion that
// edit was applied to.
std::optional<Translation> Reader::read_both_sides(const std::optional<program::Program>& last) {
  if (!has(w_, "both")) return std::nullopt;
  // "both knees" after "bend the left knee": the part of the last edit, named with "both".
  const auto of_last_edit = [&](const std::string& x) {
    const auto parts = find_parts({x});
    if (parts.size() != 1) return false;
    const std::string left = joint_name(parts[0].part, Side::kLeft), right = joint_name(parts[0].part, Side::kRight);
    return std::any_of(last->ops.begin(), last->ops.end(),
                       [&](const Op& o) { return o.joint == left || o.joint == right; });
  };
  const bool only_words = std::all_of(w_.begin(), w_.end(), [&](const std::string& x) {
    return of_last_edit(x) ||
           is_one_of(x, {"more", "on",  "both", "do",  "sides", "side", "please", "now",  "the", "for",  "with", "a",
                         "bit",  "lot", "even", "and", "it",    "them", "to",     "same", "way", "just", "ok",   ","});
  });
  if (!only_words) return std::nullopt;
  std::vector<Op> ops = last->ops;
  for (const Op& op : last->ops) {
    Op m = op;
    if (!mirror(&m, "")) continue;
    if (std::none_of(ops.begin(), ops.end(), [&](const Op& x) { return x.joint == m.joint && x.kind == m.kind; }))
      ops.push_back(m);
  }
  const bool more = has(w_, "more");
  if (ops.size() == last->ops.size() && !more) return std::nullopt;
  const auto load = program::motion_index(last->load);
  if (!load) return std::nullopt;
  if (more) {
    const std::string amount = amount_of(w_);
    for (Op& op : ops)
      if (amount != "normal") op.amount = amount;
    notes_.push_back("\"both\": the last edit (" + last->load + " -> " + last->save + ") on both sides, once more");
    return make(ops, latest_, "the last edit again on both sides, on motion_" + std::to_string(latest_));
  }
  notes_.push_back("\"both\": the last edit on both sides, in place of it");
  return make(ops, *load, "the last edit on both sides, applied to " + last->load);
}

std::optional<Translation> Reader::read_followup(const std::optional<program::Program>& last) {
  // At most eight words: "every kick, not just the one" is a follow-up, a new order is longer.
  if (!last || last->ops.empty() || w_.size() > 8) return std::nullopt;
  if (auto both = read_both_sides(last)) return both;
  if (auto back = read_rotation_back(last)) return back;
  if (auto part = read_part_instead(last)) return part;
  if (auto part = read_part_too(last)) return part;
  const bool only_words = std::all_of(w_.begin(), w_.end(), [](const std::string& x) {
    return is_one_of(x, {"the",    "one", "only", "just", "time", "times",  "no",   ",",     "instead",
                         "please", "do",  "it",   "on",   "at",   "for",    "kick", "punch", "jump",
                         "step",   "hop", "of",   "them", "then", "rather", "ones", "not"}) ||
           !occurrence_word({x}).empty() || !translation_for(x).empty() || x == "backwards" || x == "forwards";
  });
  if (!only_words) return std::nullopt;
  program::Program p = *last;
  const std::string occ = occurrence_word(w_);
  const int load = *program::motion_index(p.load);
  if (!occ.empty() &&
      has_any(w_, {"one", "only", "just", "time", "ones", "them", "kick", "punch", "jump", "step", "hop"})) {
    bool changed = false;
    for (Op& op : p.ops) {
      if (op.time.fn != program::TimeFn::kWhenJoint && op.time.fn != program::TimeFn::kAsJoint &&
          op.time.fn != program::TimeFn::kBeforeJoint && op.time.fn != program::TimeFn::kAfterJoint)
        continue;
      // An interval at every occurrence has both ends there, or no end (docs/MEO_LANGUAGE.md, "Repeated
      // moments"): one that runs to a moment of the clip stays as it is.
      const bool joint_end =
          op.end && op.end->fn >= program::TimeFn::kWhenJoint && op.end->fn <= program::TimeFn::kAfterJoint;
      if (occ == "all" && program::is_interval_op(op.kind) && op.end && !joint_end) continue;
      op.time.occurrence = occ;
      if (joint_end) op.end->occurrence = occ;
      changed = true;
    }
    if (!changed) return std::nullopt;
    return make(p.ops, load,
                "the last edit at " + (occ == "all" ? std::string("every time") : "time number " + occ) +
                    " only, applied to " + p.load);
  }
  if (!has_any(w_, {"no", "instead", "rather", "not"})) return std::nullopt;
  // "not forward, back": the direction said without "not" before it.
  std::string word;
  for (size_t i = 0; i < w_.size(); ++i) {
    const std::string& x = w_[i];
    const bool denied = i > 0 && w_[i - 1] == "not";
    if (!denied && (!translation_for(x).empty() || x == "backwards" || x == "forwards")) word = x;
  }
  if (word.empty()) return std::nullopt;
  bool changed = false;
  for (Op& op : p.ops) {
    if (op.kind == OpKind::kRotate && !rotation_for(op.joint, word).empty()) {
      op.direction = rotation_for(op.joint, word);
      changed = true;
    } else if (op.kind == OpKind::kTranslate && !translation_for(word).empty()) {
      op.direction = translation_for(word);
      changed = true;
    }
  }
  if (!changed) return std::nullopt;
  notes_.push_back("\"" + word + "\" replaces the direction of the last edit");
  return make(p.ops, load, "the last edit with the direction " + word + ", applied to " + p.load);
}

// "kick higher", "now faster", "a bit lower": a change of direction follows the last edit that moved a
// part (`last` when it did), not a speed change made after it.
program::Program Reader::last_moving_program(const program::Program& last) const {
  const auto moves = [](const program::Program& p) {
    return std::any_of(p.ops.begin(), p.ops.end(),
                       [](const Op& o) { return o.kind == OpKind::kTranslate || o.kind == OpKind::kRotate; });
  };
  if (moves(last)) return last;
  for (int i = latest_; i >= 1; i = s_.entry(i).loaded_from) {
    const SessionEntry& e = s_.entry(i);
    if (e.ir && moves(*e.ir)) return *e.ir;
  }
  return last;
}

}  // namespace meo::llm::detail
