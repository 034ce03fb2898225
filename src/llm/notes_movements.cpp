// Phases named by what the note is about (docs/NATURAL_LANGUAGE.md, "Phases of the motion"): every
// occurrence of an action the note speaks of in the plural, a limb's change in a movement the context
// names, and the top of such a movement.
#include "meo/core/query/motion_query.hpp"
#include "rule_reader.hpp"

namespace meo::llm::detail {

using program::Op;
using program::OpKind;
using program::TimeFn;

namespace {

bool is_any(const std::string& x, std::initializer_list<const char*> xs) {
  for (const char* y : xs)
    if (x == y) return true;
  return false;
}

}  // namespace

// "the hops are tiny", "his kicks look low", "hops a bit bigger": a note whose subject is the action
// in the plural speaks of every one of them, so a change at the action's moment is at each occurrence
// (occurrence="all"); a change at one moment only, never an interval.
void Reader::every_named_occurrence(std::vector<Op>* ops) {
  Action a = Action::kNone;
  for (size_t i = 0; i < raw_.size() && a == Action::kNone; ++i) {
    const std::string& x = raw_[i];
    // What the note is about ("the hops are tiny", "make his kicks higher"), not the time of a change
    // ("less reach on the punches": at the punch).
    const bool subject =
        i == 0 || (is_any(raw_[i - 1], {"the", "his", "her", "their", "these", "those", "all"}) &&
                   (i < 2 || !is_any(raw_[i - 2], {"on", "in", "at", "during", "for", "with", "after", "before"})));
    if (!subject || x.size() < 4 || x.back() != 's' || action_of(x) == Action::kNone) continue;
    const std::string one = x.substr(0, x.size() - (x.size() > 4 && x.compare(x.size() - 2, 2, "es") == 0 &&
                                                            action_of(x.substr(0, x.size() - 2)) != Action::kNone
                                                        ? 2
                                                        : 1));
    if (action_of(one) == action_of(x)) a = action_of(x);
  }
  if (a == Action::kNone || ops->empty()) return;
  auto am = action_moment(a);
  if (!am.ok()) return;
  bool any = false;
  for (Op& o : *ops) {
    if (o.end || o.time.fn != TimeFn::kWhenJoint || !o.time.occurrence.empty() || o.time.joint != am->first ||
        o.time.moment != am->second)
      continue;
    o.time.occurrence = "all";
    any = true;
  }
  if (any) notes_.push_back("the note speaks of every " + am->first + " " + am->second + " (each one of them)");
}

// "the leg higher in the arabesque", "raise the leg more during the rond de jambe": a change of how
// far a limb goes, said in a movement the context names, is at that limb's highest, where the
// movement takes it furthest.
bool Reader::place_in_named_movement(std::vector<Op>* ops) {
  const Words c = tokenize(req_.context), said = tokenize(req_.instruction);  // as said: "jambe" unspelt
  bool named = false;
  for (size_t i = 0; i + 2 < said.size() && !named; ++i) {
    if (!is_any(said[i], {"in", "during"}) || !is_any(said[i + 1], {"the", "his", "her", "a", "an"})) continue;
    const std::string& x = said[i + 2];
    named = x.size() >= 4 && has(c, x) && find_parts(Words{x}).empty() && x != "air";
  }
  if (!named || ops->empty()) return false;
  std::string limb;
  for (const Op& o : *ops) {
    if (o.kind != OpKind::kRotate && o.kind != OpKind::kTranslate) return false;
    if (o.time.fn != TimeFn::kGlobalMoment || o.time.moment != "entire_motion" || o.end) return false;
    const size_t u = o.joint.find('_');
    if (u == std::string::npos) return false;
    const std::string side = o.joint.substr(0, u + 1);
    const bool leg = o.joint.find("foot") != std::string::npos || o.joint.find("knee") != std::string::npos ||
                     o.joint.find("hip") != std::string::npos;
    const std::string end = side + (leg ? "foot" : "hand");
    if (!limb.empty() && limb != end) return false;
    limb = end;
  }
  for (Op& o : *ops) o.time = joint_time(TimeFn::kWhenJoint, limb, "highest");
  placed_ = ops->front().time;
  notes_.push_back("the change is where the movement the note names takes the " + limb + " highest");
  return true;
}

// "at the peak of the jete", "at the height of the grand jete": the top of a movement the context
// names that is no action the grammar knows is the body's highest point (waist highest); the words
// after "of the" are read from the note as said (the spelling stage may have split an unknown
// name) and taken out to the end of their clause.
bool Reader::named_movement_top(Words* w, When* wh) {
  Words& x = *w;
  const Words said = tokenize(req_.instruction), c = tokenize(req_.context);
  const auto top_of = [](const Words& v, size_t i) {
    return i > 0 && v[i - 1] == "the" && i + 2 < v.size() &&
           is_any(v[i], {"top", "peak", "height", "apex", "summit"}) && v[i + 1] == "of" &&
           is_any(v[i + 2], {"the", "his", "her", "a"});
  };
  bool named = false;
  for (size_t i = 0; i + 3 < said.size() && !named; ++i) {
    if (!top_of(said, i)) continue;
    const std::string& m = said[i + 3];
    named = m.size() >= 4 && has(c, m) && action_of(m) == Action::kNone && main_move(m) == Move::kNone &&
            find_parts(Words{m}).empty();
  }
  if (!named) return false;
  for (size_t i = 0; i + 3 < x.size(); ++i) {
    if (!top_of(x, i)) continue;
    size_t from = i - 1, to = i + 3;
    if (from > 0 && is_any(x[from - 1], {"at", "on", "in", "near", "by"})) --from;
    while (to < x.size() && !is_any(x[to], {",", "and", "then"})) ++to;
    x.erase(x.begin() + static_cast<long>(from), x.begin() + static_cast<long>(to));
    *wh = When{};
    wh->kind = When::kJoint;
    wh->joint = "waist";
    wh->moment = "highest";
    notes_.push_back("the top of a movement the context names is the body's highest point (waist highest)");
    return true;
  }
  return false;
}

}  // namespace meo::llm::detail
