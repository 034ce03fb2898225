// Sides and moments (rule_reader.hpp; docs/NATURAL_LANGUAGE.md, "How an instruction is read"): which side
// does an action, from the context or the motion, and the times an edit starts and ends at.
#include <algorithm>

#include "meo/core/query/motion_query.hpp"
#include "meo/core/rig/canonical_body.hpp"
#include "rule_text.hpp"

namespace meo::llm::detail {
using program::TimeExpr;
using program::TimeFn;

// ---- sides and moments -----------------------------------------------------------------------

// The joint and moment an action happens at.
Expected<std::pair<std::string, std::string>> Reader::action_moment(Action a) {
  switch (a) {
    case Action::kJump:
      return std::make_pair(std::string("waist"), std::string("highest"));
    case Action::kSquat:
      return std::make_pair(std::string("waist"), std::string("lowest"));
    case Action::kKick:
    case Action::kStep:
    case Action::kLand:
      return std::make_pair(joint_name(Part::kFoot, action_side(a)),
                            std::string(a == Action::kKick ? "highest" : "touches_ground"));
    case Action::kPunch:
    case Action::kWave:
      return std::make_pair(joint_name(Part::kHand, action_side(a)),
                            std::string(a == Action::kPunch ? "furthest_from_body" : "highest"));
    case Action::kNone:
      break;
  }
  return InvalidArgument("I did not understand which movement the instruction refers to.");
}

// The side an action is done with: the context says, else the limb that does it most in the motion.
Side Reader::action_side(Action a) {
  Side s = side_from_context(req_.context, a);
  if (s != Side::kUnknown) return s;
  const bool leg_action = a == Action::kKick || a == Action::kStep || a == Action::kLand;
  // "straighten the right arm when punching": the clause's own limb is the one that punches.
  if (Side said = leg_action ? said_leg_ : said_arm_; said != Side::kUnknown) return said;
  const MotionAnalysis& an = analysis();  // one analysis per reading (notes_extremes.cpp)
  const bool legs = a == Action::kKick || a == Action::kStep || a == Action::kLand;
  const int l = legs ? canonical::kLeftAnkle : canonical::kLeftWrist;
  const int r = legs ? canonical::kRightAnkle : canonical::kRightWrist;
  auto peak = [&](int j) {
    const int f = *an.moment_frame(j, legs ? "highest" : "furthest_from_body");
    return legs ? an.height_of(f, j) - an.lowest(j) : an.distance_from_body(f, j);
  };
  s = peak(l) > peak(r) ? Side::kLeft : Side::kRight;
  const std::string word = legs ? (a == Action::kKick ? "kick" : "step") : (a == Action::kPunch ? "punch" : "wave");
  const std::string note = "the " + word + " is done with " + std::string(s == Side::kLeft ? "the left" : "the right") +
                           (legs ? " leg" : " hand") + " (it reaches furthest in motion_" + std::to_string(latest_) +
                           "; the context did not say)";
  if (std::find(notes_.begin(), notes_.end(), note) == notes_.end()) notes_.push_back(note);
  return s;
}

// The hand (or foot) whose height changes most in the motion, for "the arm" when the context names none.
Side Reader::motion_side(Part part, const std::string& why, bool clear_only) {
  const MotionAnalysis& an = analysis();  // one analysis per reading (notes_extremes.cpp)
  const bool leg = leg_part(part);
  const int l = leg ? canonical::kLeftAnkle : canonical::kLeftWrist;
  const int r = leg ? canonical::kRightAnkle : canonical::kRightWrist;
  auto range = [&](int j) { return an.height_of(*an.moment_frame(j, "highest"), j) - an.lowest(j); };
  const double rl = range(l), rr = range(r);
  // Only a clear difference decides: one limb rising at least 1.5 times as much as the other.
  if (clear_only && std::max(rl, rr) < 1.5 * std::min(rl, rr)) return Side::kUnknown;
  const Side s = rl > rr ? Side::kLeft : Side::kRight;
  notes_.push_back(std::string(s == Side::kLeft ? "the left" : "the right") + (leg ? " leg" : " arm") + " is " + why +
                   " (it rises most in motion_" + std::to_string(latest_) + "; the context did not say which)");
  return s;
}

// The sides a part refers to: explicit, plural, the action's limb, the context's, or the motion's
// when the context talks about that limb (or is empty) without a side.
Status Reader::sides(const PartRef& p, Action action, std::vector<Side>* out) {
  out->clear();
  if (p.side == Side::kBoth) {
    *out = {Side::kLeft, Side::kRight};
    return Status();
  }
  if (p.side == Side::kLeft || p.side == Side::kRight) {
    *out = {p.side};
    return Status();
  }
  const bool leg = leg_part(p.part);
  Action a = action;
  // "just after the punch lands, pull the hand back": the limb of the time's action.
  const bool time_limb =
      when_.kind == When::kAction &&
      (leg ? when_.action == Action::kKick : when_.action == Action::kPunch || when_.action == Action::kWave);
  if (a == Action::kNone && time_limb) action = a = when_.action;
  if (a == Action::kNone) a = leg ? Action::kKick : Action::kPunch;
  const Side ctx = side_from_context(req_.context, a);
  if (ctx != Side::kUnknown && (action != Action::kNone || !req_.context.empty())) {
    *out = {ctx};
    return Status();
  }
  if (action != Action::kNone) {
    *out = {action_side(action)};
    return Status();
  }
  const auto c = normalize(tokenize(req_.context));
  const bool talks =
      req_.context.empty() || (leg ? has_any(c, {"leg", "legs", "foot", "feet", "knee", "kick", "kicks", "kicking"})
                                   : has_any(c, {"hand", "hands", "arm", "arms", "wave", "waves", "waving", "raises",
                                                 "raise", "punch", "punches", "fist", "elbow"}));
  // "the hand" in a punch, "the foot" in a kick: the limb that punches or kicks, as the times use it.
  const Move move = main_move(req_.context);
  if ((move == Move::kPunch && !leg) || (move == Move::kKick && leg)) {
    *out = {action_side(move == Move::kPunch ? Action::kPunch : Action::kKick)};
    return Status();
  }
  if (talks) {
    const Side s = motion_side(p.part, "the one that moves", true);
    if (s != Side::kUnknown) {
      *out = {s};
      return Status();
    }
  }
  // Sides from the motion, not a refusal (docs/NATURAL_LANGUAGE.md, "Sides from the motion"): with a
  // context that says what the motion is, the limb that moves most, named in the assumptions. With
  // no context and no clear difference, the side is asked for.
  if (!req_.context.empty()) {
    *out = {motion_side(p.part, "the one that moves most, so the one meant")};
    return Status();
  }
  const char* word = p.part == Part::kHand ? "hand" : leg ? "leg" : p.part == Part::kElbow ? "elbow" : "shoulder";
  return InvalidArgument(std::string("I did not understand which ") + word + " you mean; say \"left " + word +
                         "\" or \"right " + word + "\".");
}

Status Reader::single_time(TimeExpr* t, Action fallback) const {
  When wh = when_;
  if (wh.kind == When::kNone && fallback != Action::kNone) {
    wh.kind = When::kAction;
    wh.action = fallback;
  }
  switch (wh.kind) {
    case When::kNone:
      *t = global_time("entire_motion");
      return Status();
    case When::kGlobal:
      *t = global_time(wh.moment);
      return Status();
    case When::kFrame:
      t->fn = TimeFn::kAtFrame;
      t->frame = wh.frame;
      return Status();
    case When::kCurrent:
      t->fn = TimeFn::kCurrentFrame;
      return Status();
    case When::kJoint:
      *t = joint_time(wh.fn, wh.joint, wh.moment);
      t->occurrence = wh.occurrence;
      return Status();
    case When::kAction: {
      auto am = const_cast<Reader*>(this)->action_moment(wh.action);
      if (!am.ok()) return am.status();
      *t = joint_time(wh.fn, am->first, am->second);
      t->occurrence = wh.occurrence;
      return Status();
    }
  }
  return InvalidArgument("no time");
}

Status Reader::interval(TimeExpr* start, std::optional<TimeExpr>* end, Action fallback) const {
  When wh = when_;
  if (wh.kind == When::kNone && fallback != Action::kNone) {
    wh.kind = When::kAction;
    wh.action = fallback;
    wh.fn = TimeFn::kAsJoint;
  }
  end->reset();
  std::string joint, moment;
  switch (wh.kind) {
    case When::kNone:
      *start = global_time("entire_motion");
      return Status();
    case When::kGlobal:
      if (wh.moment == "start_of_motion") {
        *start = global_time("start_of_motion");
        *end = global_time("middle_of_motion");
      } else if (wh.moment == "end_of_motion") {
        *start = global_time("middle_of_motion");
        *end = global_time("end_of_motion");
      } else {
        *start = global_time(wh.moment);
      }
      return Status();
    case When::kFrame:
      start->fn = TimeFn::kAtFrame;
      start->frame = wh.frame;
      return Status();
    case When::kCurrent:
      start->fn = TimeFn::kCurrentFrame;
      return Status();
    case When::kJoint:
      joint = wh.joint;
      moment = wh.moment;
      break;
    case When::kAction: {
      auto am = const_cast<Reader*>(this)->action_moment(wh.action);
      if (!am.ok()) return am.status();
      joint = am->first;
      moment = am->second;
      break;
    }
  }
  if (wh.fn == TimeFn::kAfterJoint && wh.occurrence == "all") {
    // "after each punch": a moment after every occurrence, each its own short interval (the rest of
    // the clip has no one end per occurrence; docs/MEO_LANGUAGE.md, "Repeated moments").
    *start = joint_time(TimeFn::kAfterJoint, joint, moment);
    end->reset();
  } else if (wh.fn == TimeFn::kAfterJoint) {
    *start = joint_time(TimeFn::kAfterJoint, joint, moment);
    *end = global_time("end_of_motion");
  } else if (wh.fn == TimeFn::kBeforeJoint) {
    *start = joint_time(TimeFn::kBeforeJoint, joint, moment);
    *end = joint_time(TimeFn::kWhenJoint, joint, moment);
  } else {
    *start = joint_time(TimeFn::kBeforeJoint, joint, moment);
    *end = joint_time(TimeFn::kAfterJoint, joint, moment);
  }
  start->occurrence = wh.occurrence;
  if (*end && (*end)->fn != TimeFn::kGlobalMoment) (*end)->occurrence = wh.occurrence;
  return Status();
}

// A time at the same limb of the other side ("left_hand" for the right hand's op) becomes the op's
// own side's: each of two strikes is changed at its own extreme.
void own_side_times(std::vector<program::Op>* ops) {
  const auto own = [](const std::string& joint, program::TimeExpr* t) {
    const bool left = joint.rfind("left_", 0) == 0, right = joint.rfind("right_", 0) == 0;
    if (!left && !right) return;
    const std::string limb = joint.substr(left ? 5 : 6);
    if (t->joint == (left ? "right_" : "left_") + limb) t->joint = joint;
  };
  for (program::Op& o : *ops) {
    own(o.joint, &o.time);
    if (o.end) own(o.joint, &*o.end);
  }
}

}  // namespace meo::llm::detail
