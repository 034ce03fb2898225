// The relation emitter (rule_reader.hpp; docs/NATURAL_LANGUAGE.md, "How an instruction is read"):
// "<part> above / on / in front of / next to / towards <target>" as a do_relative_translate (or a pin).
#include <algorithm>

#include "rule_reader.hpp"

namespace meo::llm::detail {
using program::Op;
using program::OpKind;

namespace {

// The relation words of emit_relation, each with its direction, tried in this order.
const std::pair<const char*, const char*> kRelations[] = {
    {"above", "above"},      {"over", "above"},           {"below", "below"},     {"under", "below"},
    {"underneath", "below"}, {"in front of", "in_front"}, {"behind", "behind"},   {"next to", "next_to"},
    {"beside", "next_to"},   {"by", "next_to"},           {"towards", "towards"}, {"toward", "towards"},
    {"away from", "away"},   {"on", "contact"},           {"onto", "contact"},    {"touch", "contact"},
    {"touching", "contact"}, {"against", "contact"},      {"to", "contact"},      {"off", "above"},
    {"near", "next_to"},     {"close to", "next_to"}};

// The index of the first place the phrase's words pw appear in m; -1 when they do not.
int phrase_at(const Words& m, const Words& pw) {
  int at = -1;
  for (size_t i = 0; i + pw.size() <= m.size() && at < 0; ++i) {
    if (std::equal(pw.begin(), pw.end(), m.begin() + static_cast<long>(i))) at = static_cast<int>(i);
  }
  return at;
}

// The first part said after word index at (a relation's target); nullptr when none is.
const PartRef* part_after(const std::vector<PartRef>& parts, int at) {
  const PartRef* target = nullptr;
  for (const PartRef& p : parts) {
    if (p.index > at && !target) target = &p;
  }
  return target;
}

// The first part other than the target that can move to a place: a hand, a foot, the waist, a knee
// or the hips; nullptr when none is.
const PartRef* relation_mover(const std::vector<PartRef>& parts, const PartRef* target) {
  const PartRef* mover = nullptr;
  for (const PartRef& p : parts) {
    if (&p != target && !mover &&
        (p.part == Part::kHand || p.part == Part::kFoot || p.part == Part::kWaist || p.part == Part::kKnee ||
         (p.part == Part::kHip && p.plural))) {
      mover = &p;
    }
  }
  return mover;
}

// The joint a relation's target names for a mover on side s.
std::string relation_target_joint(const PartRef& target, Side s) {
  if (target.part == Part::kHead || target.part == Part::kChest || target.part == Part::kWaist ||
      target.part == Part::kGround) {
    return joint_name(target.part, s);
  }
  // A target on the body: the same side as the mover unless the target names its side.
  const Side ts = target.side == Side::kLeft || target.side == Side::kRight ? target.side : s;
  return joint_name(target.part, ts);
}

}  // namespace

// "<part> above / on / in front of / next to / towards <target>".
Expected<bool> Reader::emit_relation(const Frame& f, std::vector<Op>* ops) {
  const Words& m = f.words;
  const auto& parts = f.parts;
  if (parts.size() < 2) return false;
  // "scratch the head with the right hand", "touch the knee with the left hand": the part after "with" moves.
  const int with = find_any(m, {"with"});
  if (with > 0 &&
      has_any(m, {"touch", "tap", "scratch", "pat", "rub", "grab", "hold", "cup", "slap", "cover", "wipe", "brush"})) {
    const PartRef* target = nullptr;
    const PartRef* mover = nullptr;
    for (const PartRef& p : parts) {
      if (p.index < with && !target) target = &p;
      if (p.index > with && !mover && (p.part == Part::kHand || p.part == Part::kFoot)) mover = &p;
    }
    if (target && mover && !(target->part == Part::kHead && has(m, "cover"))) {
      std::vector<Side> ms;
      if (Status s = sides(*mover, Action::kNone, &ms); !s.ok()) return s;
      for (Side s : ms) {
        const bool central =
            target->part == Part::kHead || target->part == Part::kChest || target->part == Part::kWaist;
        const Side ts = target->side == Side::kLeft || target->side == Side::kRight ? target->side : s;
        Op o = op(OpKind::kRelativeTranslate, joint_name(mover->part, s), "contact");
        o.target = joint_name(target->part, central ? s : ts);
        if (o.target == o.joint) continue;
        if (Status st = interval(&o.time, &o.end, Action::kNone); !st.ok()) return st;
        ops->push_back(o);
      }
      if (!ops->empty()) return true;
    }
  }
  for (const auto& [phrase, direction] : kRelations) {
    if (!has_phrase(m, phrase)) continue;
    const int at = phrase_at(m, tokenize(phrase));
    const PartRef* target = part_after(parts, at);
    const PartRef* mover = relation_mover(parts, target);
    if (!mover || !target) continue;
    // "keep the foot off the ground": above the ground; off anything else is not a place.
    // "lift the foot higher off the ground" is a direction; only a kept state is the relation.
    if (std::string(phrase) == "off" &&
        (target->part != Part::kGround || !has_any(m, {"keep", "stay", "hold", "remain", "stays"})))
      continue;
    const Part mover_part = mover->part == Part::kKnee  ? Part::kFoot
                            : mover->part == Part::kHip ? Part::kWaist
                                                        : mover->part;
    std::vector<Side> ms = {Side::kLeft};
    if (mover_part != Part::kWaist) {
      if (Status s = sides(*mover, Action::kNone, &ms); !s.ok()) return s;
    }
    const bool fix =
        std::string(direction) == "contact" &&
        (has_any(m, {"keep", "hold", "rest", "leave", "fix", "pin", "glue", "lock", "stick", "nail", "attach"}) ||
         when_.moment == "entire_motion");
    for (Side s : ms) {
      const std::string tj = relation_target_joint(*target, s);
      const std::string mj = joint_name(mover_part, s);
      if (tj == mj) continue;
      // "cup the hand by the mouth": a cupped hand is at the mouth. "Fists by the chin", "hands near
      // the chest": near the middle of the body is closer to it, not beside its own side.
      const bool near_word = is_one_of(phrase, {"by", "near", "close to"});
      const bool middle = target->part == Part::kHead || target->part == Part::kChest;
      // "down near the floor": the ground has no side to be beside; near it is towards it.
      const bool ground = target->part == Part::kGround;
      const char* d = has(m, "cup") && std::string(direction) == "next_to"                       ? "contact"
                      : (near_word && middle) || (ground && std::string(direction) == "next_to") ? "towards"
                                                                                                 : direction;
      Op o = fix ? op(OpKind::kFixJoint, mj, "") : op(OpKind::kRelativeTranslate, mj, d);
      o.target = tj;
      if (fix) o.amount = "normal";
      if (Status st = interval(&o.time, &o.end, Action::kNone); !st.ok()) return st;
      ops->push_back(o);
    }
    if (!ops->empty()) return true;
  }
  return false;
}

}  // namespace meo::llm::detail
