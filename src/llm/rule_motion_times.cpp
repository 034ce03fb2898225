// Times named by what the motion does (docs/NATURAL_LANGUAGE.md, "Phases of the motion"): a time
// clause whose verb is the context's own movement ("when he scoops" on a scoop, "as he runs" on a
// run) is that movement's phase; in a walk, run or jog a change of how high
// a leg goes happens at each leg's own top, every step.
#include <algorithm>

#include "meo/core/query/motion_query.hpp"
#include "meo/core/rig/canonical_body.hpp"
#include "rule_reader.hpp"

namespace meo::llm::detail {

using program::Op;
using program::OpKind;
using program::TimeFn;

namespace {

const std::initializer_list<const char*> kGait = {"walks", "walk",    "walking", "runs",   "run",     "running", "jogs",
                                                  "jog",   "jogging", "strides", "stride", "marches", "march"};

// The joint whose top is a leg joint's top in a gait: the knee for the hip and knee, the foot for the foot.
std::string leg_top(const std::string& joint) {
  const std::string side = joint.substr(0, joint.find('_') + 1);
  if (joint.find("hip") != std::string::npos || joint.find("knee") != std::string::npos) return side + "knee";
  return side + "foot";
}

bool raises_leg(const Op& o) {
  const bool sided = o.joint.rfind("left_", 0) == 0 || o.joint.rfind("right_", 0) == 0;
  if (!sided) return false;
  if (o.kind == OpKind::kRotate)
    return o.direction == "flex" &&
           (o.joint.find("hip") != std::string::npos || o.joint.find("knee") != std::string::npos);
  return o.kind == OpKind::kTranslate && o.direction == "up" &&
         (o.joint.find("foot") != std::string::npos || o.joint.find("knee") != std::string::npos);
}

}  // namespace

bool gait_context(const std::string& context) {
  return has_any(tokenize(context), kGait) && main_move(context) == Move::kNone;
}

// The last foot to leave the ground ("the take off"), or at a short while before it.
std::optional<When> Reader::take_off_time(bool before) {
  const MotionAnalysis& an = analysis();
  const auto l = an.moment_frame(canonical::kLeftAnkle, "leaves_ground");
  const auto r = an.moment_frame(canonical::kRightAnkle, "leaves_ground");
  if (!l.ok() && !r.ok()) return std::nullopt;
  const bool left = l.ok() && (!r.ok() || *l >= *r);
  When wh;
  wh.kind = When::kJoint;
  wh.joint = left ? "left_foot" : "right_foot";
  wh.moment = "leaves_ground";
  wh.fn = before ? TimeFn::kBeforeJoint : TimeFn::kWhenJoint;
  return wh;
}

// The landing of a leap: with both feet off the ground at the waist's highest, the foot that touches
// the ground first after it. std::nullopt for a motion that never leaves the ground (a walk's steps).
std::optional<When> Reader::landing_time() {
  const MotionAnalysis& an = analysis();
  const auto top = an.moment_frame(canonical::kPelvis, "highest");
  if (!top.ok() || an.in_contact(*top, canonical::kLeftAnkle) || an.in_contact(*top, canonical::kRightAnkle))
    return std::nullopt;
  int first = -1;
  std::string foot;
  for (const auto& [ankle, name] :
       {std::pair{canonical::kLeftAnkle, "left_foot"}, {canonical::kRightAnkle, "right_foot"}})
    for (int f = *top; f < an.frame_count(); ++f)
      if (an.in_contact(f, ankle)) {
        if (first < 0 || f < first) first = f, foot = name;
        break;
      }
  if (first < 0) return std::nullopt;
  When wh;
  wh.kind = When::kJoint;
  wh.joint = foot;
  wh.moment = "touches_ground";
  wh.fn = TimeFn::kWhenJoint;
  notes_.push_back("the landing is the " + foot + " touching the ground first after the top (frame " +
                   std::to_string(first) + ")");
  return wh;
}

// "when he scoops", "before he jumps", "as he runs": the clause's verb is the movement the context
// says the motion makes; its phase is the time (the bottom of a bow or squat, the top of a raise or
// jump, the whole motion, every cycle, for a gait).
std::optional<When> Reader::motion_clause_time(const Words& c, TimeFn fn) {
  size_t k = 1;
  while (k < c.size() && is_one_of(c[k], {"he", "she", "they", "you", "the", "his", "her", "their", "its", "it", "is",
                                          "does", "a", "each", "every"}))
    ++k;
  if (k >= c.size() || k + 3 < c.size()) return std::nullopt;  // the verb and at most a few words after it
  const std::string& verb = c[k];
  const Move move = main_move(req_.context);
  if (gait_context(req_.context) && is_one_of(verb, kGait) && fn != TimeFn::kBeforeJoint && fn != TimeFn::kAfterJoint) {
    through_motion_ = true;
    When wh;
    wh.kind = When::kGlobal;
    wh.moment = "entire_motion";
    notes_.push_back("\"" + join(c) + "\" is the whole motion, every step");
    return wh;
  }
  // "as he raises the arm", "while he bows": the movement as it goes, not its top; left to the grammar.
  if (fn == TimeFn::kAsJoint || move == Move::kNone || main_move(verb + " hand") != move) return std::nullopt;
  // A time for how far the motion goes ("bend the knees more when he scoops", "don't fold so much
  // when he scoops"); other changes keep the grammar's reading of the clause. "Before" and "after"
  // the movement are times for any change ("slower after the bow": after its bottom).
  const bool around = fn == TimeFn::kBeforeJoint || fn == TimeFn::kAfterJoint;
  if (!around && !has_any(tokenize(req_.instruction), {"more", "less", "further", "farther", "deeper", "lower",
                                                       "higher", "much", "so", "too", "shallower", "enough"}))
    return std::nullopt;
  auto p = motion_phase(move == Move::kRaise || move == Move::kJump || move == Move::kKick || move == Move::kPunch ||
                        move == Move::kReach);
  if (!p) return std::nullopt;
  if (p->kind == When::kJoint) {
    p->fn = fn;
    notes_.push_back("\"" + join(c) + "\" is the motion's " + (p->moment == "lowest" ? "bottom" : "top") + " (" +
                     p->joint + " " + p->moment + ")");
  } else {
    p->fn = fn;
  }
  return p;
}

// "knees higher", "lift the foot higher on each step" in a walk, run or jog: each leg higher at its
// own top, every step; a foot the note names without a side is each foot in turn.
bool Reader::place_in_gait(const Frame& f, std::vector<Op>* ops) {
  if (!gait_context(req_.context) || ops->empty()) return false;
  const bool timed = (f.when.kind != When::kNone || f.own_time) && !through_motion_;
  const bool entire = std::all_of(ops->begin(), ops->end(), [](const Op& o) {
    return raises_leg(o) && o.time.fn == TimeFn::kGlobalMoment && o.time.moment == "entire_motion";
  });
  const bool sided = has_any(raw_, {"left", "right"});
  // "bend the left knee more" on a walk stays the whole motion: one named leg is a posture change.
  const bool each_step = through_motion_ || has_any(raw_, {"each", "every"});
  if (!timed && entire && !sided && each_step) {
    if (!has_any(raw_, {"higher", "high", "more", "further", "up"})) return false;
    for (Op& o : *ops) {
      o.time = joint_time(TimeFn::kWhenJoint, leg_top(o.joint), "highest");
      o.time.occurrence = "all";
    }
    notes_.push_back("in a gait each leg goes higher at its own top, every step");
  }
  // "on each step lift the foot higher": at each step's top (place_at_phase); the other foot too.
  Op other = ops->front();
  const bool each_top = raises_leg(other) && other.time.occurrence == "all" && other.time.joint == leg_top(other.joint);
  if (!each_top) return false;
  if (sided || ops->size() != 1) return true;
  if (!has_any(raw_, {"step", "steps", "stride", "strides", "each", "every"}) && !through_motion_) return true;
  const bool left = other.joint.rfind("left_", 0) == 0;
  const std::string to = left ? "right_" : "left_";
  other.joint = to + other.joint.substr(other.joint.find('_') + 1);
  other.time.joint = leg_top(other.joint);
  ops->push_back(other);
  notes_.push_back("\"the " + other.joint.substr(other.joint.find('_') + 1) + "\" on each step is each one in turn");
  return true;
}

// "knees higher", "arms up more" on a jump, said with no time: at the top of the jump, where the
// body is in the air (waist highest); a part lowered or a crouch keeps the grammar's reading.
bool Reader::place_in_jump(const Frame& f, std::vector<Op>* ops) {
  if (main_move(req_.context) != Move::kJump || ops->empty() || f.when.kind != When::kNone || f.own_time) return false;
  if (!has_any(raw_, {"higher", "high", "more", "further", "up", "tighter"})) return false;
  for (const Op& o : *ops) {
    if (o.time.fn != TimeFn::kGlobalMoment || o.time.moment != "entire_motion") return false;
    const bool arm = o.kind == OpKind::kTranslate && o.direction == "up" && o.joint.find("hand") != std::string::npos;
    const bool shoulder =
        o.kind == OpKind::kRotate && o.direction == "flex" && o.joint.find("shoulder") != std::string::npos;
    if (!raises_leg(o) && !arm && !shoulder) return false;
  }
  for (Op& o : *ops) o.time = joint_time(TimeFn::kWhenJoint, "waist", "highest");
  placed_ = ops->front().time;
  notes_.push_back("the change is at the top of the jump (waist highest), where the body is in the air");
  return true;
}

}  // namespace meo::llm::detail
