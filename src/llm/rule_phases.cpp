// The motion's phases for the reader (docs/NATURAL_LANGUAGE.md, "Phases of the motion"): the apex or
// the lowest point of what the motion already does (from the context's verb: a raise peaks at the
// hand's highest, a bow bottoms out at the head's lowest), the take-off and the way up or down, and
// intensity edits ("bow deeper", "arm higher") placed at that moment instead of the whole clip.
#include <algorithm>

#include "meo/core/query/motion_query.hpp"
#include "meo/core/rig/canonical_body.hpp"
#include "notes_extremes.hpp"
#include "notes_negation.hpp"
#include "rule_reader.hpp"

namespace meo::llm::detail {

using program::Op;
using program::OpKind;
using program::TimeFn;

namespace {

bool any_of_words(const Words& w, std::initializer_list<const char*> xs) { return has_any(w, xs); }

bool is_any(const std::string& x, std::initializer_list<const char*> xs) {
  for (const char* y : xs)
    if (x == y) return true;
  return false;
}

}  // namespace

Move main_move(const std::string& context) {
  const Words c = tokenize(context);
  if (any_of_words(c, {"bows", "bow", "bowing", "scoops", "scoop", "picks", "bends", "stoops"})) return Move::kBow;
  if (any_of_words(c, {"kicks", "kick", "kicking"})) return Move::kKick;
  if (any_of_words(c, {"raises", "raise", "raising", "lifts", "lift", "reaches", "waves", "wave", "waving"}) &&
      any_of_words(c, {"hand", "hands", "arm", "arms"}))
    return Move::kRaise;
  if (any_of_words(c, {"shoots", "shoot", "shooting"})) return Move::kRaise;  // a shot peaks with the hands up
  if (any_of_words(c, {"punches", "punch", "strikes", "jabs", "throws"})) return Move::kPunch;
  if (any_of_words(c, {"jumps", "jump", "hops", "leaps", "jumping"}) &&
      !any_of_words(c, {"walks", "runs", "dances", "dribbles", "starts"}))
    return Move::kJump;
  if (any_of_words(c, {"squats", "squat", "crouches", "sits"})) return Move::kSquat;
  // An arm held out to show, point or offer: its extreme is the hand furthest from the body.
  if (any_of_words(c, {"gestures", "gesture", "gesturing", "points", "pointing", "presents", "offers", "beckons",
                       "directs", "guides"}))
    return Move::kReach;
  return Move::kNone;
}

std::string main_limb(const std::string& context) {
  switch (main_move(context)) {
    case Move::kRaise:
    case Move::kPunch:
    case Move::kReach:
      return "hand";
    case Move::kKick:
      return "foot";
    case Move::kJump:
    case Move::kSquat:
      return "hips";
    case Move::kBow:
      return "bow";  // "deeper with the bow", "shallower with the bow"
    case Move::kNone:
      break;
  }
  return "";
}

std::string phase_notes(const std::string& context) {
  const char* top = nullptr;
  switch (main_move(context)) {
    case Move::kRaise:
      top = "the top of the raise: when_joint(the raised hand, \"highest\")";
      break;
    case Move::kBow:
      top = has_any(tokenize(context), {"scoops", "scoop", "scooping", "picks", "pick", "picking"})
                ? "the bottom of the scoop: when_joint(the scooping hand, \"lowest\")"
                : "the bottom of the bow: when_joint(\"head\", \"lowest\")";
      break;
    case Move::kJump:
      top = "the top of the jump: when_joint(\"waist\", \"highest\"); the take-off: leaves_ground of the last foot";
      break;
    case Move::kSquat:
      top = "the bottom of the squat: when_joint(\"waist\", \"lowest\")";
      break;
    case Move::kReach:
      top = "the furthest reach of the gesture: when_joint(the gesturing hand, \"furthest_from_body\")";
      break;
    case Move::kKick:
    case Move::kPunch:
    case Move::kNone:
      break;
  }
  std::string out;
  if (top)
    out = std::string("# The motion's phase the offline reader uses for \"at the top\" / \"at the bottom\" and ") +
          "for \"deeper\" / \"higher\" with no time: " + top + ".\n";
  return out;
}

namespace {

bool arm_joint(const std::string& j) {
  return j.find("hand") != std::string::npos || j.find("elbow") != std::string::npos ||
         j.find("shoulder") != std::string::npos;
}

}  // namespace

// The side of the hand a raise or wave is done with: the context's side word, else the side an
// earlier assumption already chose, else the motion's (the hand that rises most).
Side Reader::raise_side() {
  const Words c = tokenize(req_.context);
  const bool left = has(c, "left"), right = has(c, "right");
  if (left != right) return left ? Side::kLeft : Side::kRight;
  for (const std::string& n : notes_) {
    if (n.rfind("the left arm is", 0) == 0) return Side::kLeft;
    if (n.rfind("the right arm is", 0) == 0) return Side::kRight;
  }
  return motion_side(Part::kHand, "the one that rises");
}

std::optional<When> Reader::motion_phase(bool top) {
  When wh;
  wh.kind = When::kJoint;
  wh.fn = TimeFn::kWhenJoint;
  switch (main_move(req_.context)) {
    case Move::kRaise:
      if (!top) return std::nullopt;
      wh.joint = joint_name(Part::kHand, raise_side());
      wh.moment = "highest";
      return wh;
    case Move::kBow:
      if (top) return std::nullopt;
      // A scoop or a pick-up is done with the hands: its bottom is the hand's lowest (the hand that
      // moves most); a bow's is the head's.
      wh.joint = has_any(tokenize(req_.context), {"scoops", "scoop", "scooping", "picks", "pick", "picking"})
                     ? joint_name(Part::kHand, motion_side(Part::kHand, "the hand that scoops"))
                     : "head";
      wh.moment = "lowest";
      return wh;
    case Move::kKick:
    case Move::kPunch: {
      const Action a = main_move(req_.context) == Move::kKick ? Action::kKick : Action::kPunch;
      if (!top) return std::nullopt;
      wh.kind = When::kAction;
      wh.action = a;
      return wh;
    }
    case Move::kJump:
      wh.joint = "waist";
      wh.moment = top ? "highest" : "lowest";
      return wh;
    case Move::kSquat:
      wh.joint = "waist";
      wh.moment = top ? "highest" : "lowest";
      return wh;
    case Move::kReach:
      if (!top) return std::nullopt;
      wh.joint = joint_name(Part::kHand, motion_side(Part::kHand, "the hand that gestures"));
      wh.moment = "furthest_from_body";
      return wh;
    case Move::kNone:
      return clip_phase(top);  // what the clip itself does (notes_extremes.cpp)
  }
  return std::nullopt;
}

// "the take off", "on the way up", "on the way down", "hang time", "the release": times from the
// motion's phases; the words are taken out of `w`.
bool Reader::read_phase_time(Words* w, When* wh) {
  Words& x = *w;
  if (named_movement_top(w, wh) || read_landing_phrase(w, wh)) return true;  // (notes_extremes.cpp)
  spell_the_way(w);
  for (size_t i = 0; i < x.size(); ++i) {
    size_t from = i, to = i + 1;
    auto prep = [&] {
      if (from > 0 && x[from - 1] == "the") --from;
      if (from > 0 && is_any(x[from - 1], {"on", "at", "during", "in", "for", "before", "after"})) --from;
    };
    // "the take off" (normalize() reads "take off" as "leave"): the last foot to leave the ground.
    const bool take_off = x[i] == "leave" && i > 0 &&
                          is_any(x[i - 1], {"the", "before", "on", "at", "faster", "slower"}) &&
                          (i + 1 >= x.size() || !is_any(x[i + 1], {"the", "it", "him", "her", "ground", "floor"}));
    const bool hang = x[i] == "hang" && i + 1 < x.size() && x[i + 1] == "time";
    // "before the jump", "before jumping": the crouch before the take-off, not 0.4 s before the top.
    if (x[i] == "before" && i + 1 < x.size()) {
      size_t k = i + 1;
      if (k < x.size() && is_any(x[k], {"the", "his", "her", "he", "she"})) ++k;
      if (k < x.size() && is_any(x[k], {"jump", "jumps", "jumping", "leap", "hop"})) {
        x[i + 1] = "leave";  // read below as the take-off
        x.erase(x.begin() + static_cast<long>(i + 2), x.begin() + static_cast<long>(k + 1));
        --i;
        continue;
      }
    }
    // "on the way back up": the way up.
    if (x[i] == "way" && i + 2 < x.size() && x[i + 1] == "back" && is_any(x[i + 2], {"up", "down"}))
      x.erase(x.begin() + static_cast<long>(i + 1));
    const bool way =
        x[i] == "way" && i > 0 && x[i - 1] == "the" && i + 1 < x.size() && is_any(x[i + 1], {"up", "down"});
    const bool release = is_any(x[i], {"release", "shot"}) && i > 0 && is_any(x[i - 1], {"the", "at", "on"});
    if (!take_off && !hang && !way && !release) continue;
    prep();
    const bool before = from < i && x[from] == "before";
    if (take_off) {
      const auto t = take_off_time(before);
      if (!t) continue;
      *wh = *t;
    } else if (hang) {
      ++to;
      *wh = When{};
      wh->kind = When::kJoint;
      wh->joint = "waist";
      wh->moment = "highest";
    } else {
      if (way) ++to;
      if (way && to < x.size() && x[to] == "from") {
        to += (to + 2 < x.size() && x[to + 1] == "the") ? 3 : 2;  // "from the kick"
        to = std::min(to, x.size());
      }
      // A bow or squat has a bottom, not a top: its way down is before the bottom, its way up after.
      const auto top = motion_phase(true);
      const auto p = top || !way ? top : motion_phase(false);
      if (!p) continue;
      *wh = *p;
      const bool up = way && x[i + 1] == "up";
      if (way) wh->fn = (up == static_cast<bool>(top)) ? TimeFn::kBeforeJoint : TimeFn::kAfterJoint;
      // "after the release", "before the shot": after or before the raise's top.
      if (release && from < i && is_any(x[from], {"after", "before"}))
        wh->fn = x[from] == "after" ? TimeFn::kAfterJoint : TimeFn::kBeforeJoint;
    }
    x.erase(x.begin() + static_cast<long>(from), x.begin() + static_cast<long>(to));
    return true;
  }
  return false;
}

// The phase a change is placed at, then which occurrences of it the note speaks of.
void Reader::place_at_phase(const Frame& f, std::vector<Op>* ops) {
  place_at_motion_phase(f, ops);
  every_named_occurrence(ops);
}

// "bow deeper", "arm higher", "don't lift it so high": a change of how far the motion goes, said
// with no time, happens at the motion's apex (or lowest point) on the limb that makes it, with the
// usual blend around it; the report names the moment.
void Reader::place_at_motion_phase(const Frame& f, std::vector<Op>* ops) {
  // "lift the foot higher on each step": a foot raised higher at every step is raised at each step's top.
  for (Op& o : *ops) {
    if (o.kind == OpKind::kTranslate && o.direction == "up" && o.joint.find("foot") != std::string::npos &&
        o.time.moment == "touches_ground" && o.time.fn == TimeFn::kWhenJoint && o.time.occurrence == "all" &&
        has(raw_, "higher")) {
      o.time.joint = o.joint;
      o.time.moment = "highest";
    }
  }
  if (place_in_gait(f, ops) || place_in_jump(f, ops)) return;
  if (f.when.kind != When::kNone || f.own_time) return;
  if (place_ground_reach(ops)) return;  // notes_extremes.cpp
  const Words& m = f.words;
  const auto degree_in = [](const Words& w) {
    return has_any(w, {"higher", "lower", "deeper", "further", "more", "straighter", "shallower", "bigger", "harder",
                       "taller", "farther", "wider", "shallow", "deep"});
  };
  // The frame's own words, or the note's as said ("straighter" reads as "straighten").
  // "don't bend so far", "bend less": a negated degree asks for less of how far the motion goes.
  const Words said = tokenize(req_.instruction);
  const bool less_of = says_no(said) && has_any(said, {"far", "much", "less", "deep", "high", "low"});
  const bool degree = degree_in(m) || ((degree_in(raw_) || less_of) && f.parts.size() <= 2) || f.amount != "normal" ||
                      asks_degree(said);
  // "keep that but also ...": the conversation keeps the last edit; no keeping of a posture.
  const bool keeps_last = has_phrase(m, "keep that") || has_phrase(m, "keep it") || has_phrase(m, "keep this");
  if (!keeps_last && has_any(m, {"keep", "always", "stay", "stays", "still"})) return;
  const Move named_move = main_move(req_.context);
  // "point the toe", "flex the foot" in a kick: the kicking foot's own shape is shown at the kick.
  const bool foot_shape =
      named_move == Move::kKick && !ops->empty() && std::all_of(ops->begin(), ops->end(), [](const Op& o) {
        return o.kind == OpKind::kRotate && o.joint.find("foot") != std::string::npos;
      });
  if (!degree && foot_shape && place_at_action(static_cast<int>(named_move), ops)) return;
  if (!degree) {
    // "deeper bow, head down too": a change joined to one placed at a phase happens there too.
    if (!placed_) return;
    for (const Op& o : *ops)
      if ((o.kind != OpKind::kRotate && o.kind != OpKind::kTranslate) || o.time.fn != TimeFn::kGlobalMoment ||
          o.time.moment != "entire_motion")
        return;
    for (Op& o : *ops) o.time = *placed_;
    return;
  }
  const Move move = main_move(req_.context);
  if (move == Move::kNone && place_in_named_movement(ops)) return;
  if (place_by_context_move(static_cast<int>(move), ops)) return;
  // No movement the context names fits the change: the clip's own extreme that way (notes_extremes.cpp).
  // (a walk, run or jog is a cycle: no one of its extremes is the one meant)
  if (move != Move::kJump && !gait_context(req_.context) && (asks_degree(said) || less_of) &&
      place_at_motion_extreme(ops, says_no(said) || has_any(said, {"less", "too"})))
    return;
  // "higher leg, straighter standing knee": a change joined to one placed at a phase happens there
  // when it has no extreme of its own.
  const bool whole = std::all_of(ops->begin(), ops->end(), [](const Op& o) {
    return (o.kind == OpKind::kRotate || o.kind == OpKind::kTranslate) && o.time.fn == TimeFn::kGlobalMoment &&
           o.time.moment == "entire_motion" && !o.end;
  });
  if (placed_ && whole)
    for (Op& o : *ops) o.time = *placed_;
}

// The movement the context names, where it fits the change: a kick's top, a punch's reach, a raise's
// top, a bow's or squat's bottom, a gesture's furthest reach.
bool Reader::place_by_context_move(int move_id, std::vector<Op>* ops) {
  const Move move = static_cast<Move>(move_id);
  if (move == Move::kKick || move == Move::kPunch) return place_at_action(move_id, ops);
  if (move != Move::kRaise && move != Move::kBow && move != Move::kSquat && move != Move::kReach) return false;
  if (ops->empty()) return false;
  const bool arm_move = move == Move::kRaise || move == Move::kReach;
  for (const Op& o : *ops) {
    if (o.kind != OpKind::kRotate && o.kind != OpKind::kTranslate) return false;
    if (o.time.fn != TimeFn::kGlobalMoment || o.time.moment != "entire_motion") return false;
    if (arm_move && !arm_joint(o.joint)) return false;
    if (move == Move::kSquat && o.joint != "waist" && o.joint.find("knee") == std::string::npos) return false;
  }
  std::optional<When> p;
  const std::string& j = ops->front().joint;
  if (arm_move && (j.rfind("left_", 0) == 0 || j.rfind("right_", 0) == 0)) {
    p = When{};
    p->kind = When::kJoint;
    p->joint = j.substr(0, j.find('_')) + "_hand";  // the raised (or reaching) hand of the edited arm
    p->moment = move == Move::kRaise ? "highest" : "furthest_from_body";
  } else {
    p = motion_phase(arm_move);
  }
  if (!p || p->kind != When::kJoint || ops->empty()) return false;
  for (Op& o : *ops) o.time = joint_time(TimeFn::kWhenJoint, p->joint, p->moment);
  placed_ = ops->front().time;
  const std::string note = "the change is at the " +
                           std::string(move == Move::kRaise   ? "top of the raise"
                                       : move == Move::kReach ? "furthest reach of the gesture"
                                       : move == Move::kBow   ? "bottom of the bow"
                                                              : "bottom of the squat") +
                           " (" + p->joint + " " + p->moment + "), where the motion already goes furthest";
  if (std::find(notes_.begin(), notes_.end(), note) == notes_.end()) notes_.push_back(note);
  return true;
}

// "the leg higher" in a kick, "the arm further" in a punch: a change on the limb that kicks or
// punches happens at the kick's top or the punch's furthest reach.
bool Reader::place_at_action(int move, std::vector<Op>* ops) {
  const Action a = move == static_cast<int>(Move::kKick) ? Action::kKick : Action::kPunch;
  const Side side = action_side(a);
  const std::string s = side == Side::kLeft ? "left_" : "right_";
  for (const Op& o : *ops) {
    if (o.kind != OpKind::kRotate && o.kind != OpKind::kTranslate) return false;
    if (o.time.fn != TimeFn::kGlobalMoment || o.time.moment != "entire_motion") return false;
    const bool limb = a == Action::kKick
                          ? (o.joint == s + "foot" || o.joint == s + "hip" || o.joint == s + "knee")
                          : (o.joint == s + "hand" || o.joint == s + "elbow" || o.joint == s + "shoulder");
    if (!limb) return false;
  }
  auto am = action_moment(a);
  if (!am.ok()) return false;
  for (Op& o : *ops) o.time = joint_time(TimeFn::kWhenJoint, am->first, am->second);
  placed_ = ops->front().time;
  notes_.push_back(std::string("the change is at the ") +
                   (a == Action::kKick ? "top of the kick" : "punch's furthest reach") + " (" + am->first + " " +
                   am->second + ")");
  return true;
}

// Changes that name a phase of the motion instead of a body part: "more bounce" (the body higher at
// every peak of its bounce), "not so bouncy" (lower there); and, where the grammar's emitters read
// nothing, "hold it there", "hold it at the bottom" (a pause at the phase, at the last edit's
// moment, or at the top of what the motion does).
Expected<bool> Reader::emit_bounce(const Frame& f, std::vector<Op>* ops) {
  const Words& m = f.words;
  const bool said_part = std::any_of(f.parts.begin(), f.parts.end(), [](const PartRef& p) { return p.index >= 0; });
  // "bounce the ball" is a dribble, not the body's bounce.
  const bool ball =
      has_any(raw_, {"ball", "basketball"}) || has_phrase(raw_, "bounce the") || has_phrase(raw_, "bounce it");
  // "the pelvis bounces" in a walk or run: the tokens stage reads "bounces" through WordNet as
  // "jumps", but the hips do not jump in a gait; their bounce is the body's.
  const auto bouncy = [](const Words& w) {
    return has_any(w, {"bounce", "bounces", "bouncy", "bouncier", "bouncing", "springy", "spring", "springier"});
  };
  const bool hips = !f.parts.empty() && std::all_of(f.parts.begin(), f.parts.end(), [](const PartRef& p) {
    return p.part == Part::kHip || p.part == Part::kWaist;
  });
  if ((bouncy(m) || (hips && gait_context(req_.context) && bouncy(tokenize(req_.instruction)))) && !ball &&
      (!said_part || has_any(m, {"step", "steps", "walk", "stride"}))) {
    const bool less = has_any(raw_, {"too", "less", "not", "dont", "no", "flatter", "calmer", "smaller"});
    Op o = op(OpKind::kTranslate, "waist", less ? "down" : "up");
    o.time = joint_time(TimeFn::kWhenJoint, "waist", "highest");
    o.time.occurrence = "all";
    ops->push_back(o);
    notes_.push_back("the bounce is the body's rise at every step (waist highest, every time)");
    return true;
  }
  return false;
}

// "less arm swing", "don't swing the arms so much", "more arm swing" in a walk or run: each hand
// back (or forward) where it swings furthest, every time.
Expected<bool> Reader::emit_arm_swing(const Frame& /*f*/, std::vector<Op>* ops) {
  const Words c = tokenize(req_.context);
  const bool gait = has_any(c, {"walks", "walk", "walking", "runs", "run", "running", "jogs", "jogging", "strides"});
  // The note as said: the negation stage has already turned "don't swing so far" into its opposite.
  const Words said = tokenize(req_.instruction);
  const bool arms = has_any(raw_, {"arm", "arms"});
  // "less arm", "more arms": in a gait the arms' part is their swing.
  const bool bare = has_any(said, {"less", "more"}) && std::all_of(said.begin(), said.end(), [](const std::string& x) {
                      return is_any(x, {"less", "more", "arm", "arms", "the", "his", "her", "a", "bit", "little", "lot",
                                        "much", "please", "movement", "motion", "action", "way", ","});
                    });
  if (!gait || !arms || (!has_any(raw_, {"swing", "swings", "swinging"}) && !bare) ||
      main_move(req_.context) != Move::kNone)
    return false;
  const bool less = has_any(said, {"less", "not", "dont", "smaller", "too", "never", "shouldnt", "stop", "no"}) ||
                    has_phrase(said, "do not");
  const bool more = has_any(said, {"more", "bigger", "bolder", "further", "wider"});
  if (less == more) return false;
  const bool left = has(raw_, "left"), right = has(raw_, "right");
  for (const char* side : {"left", "right"}) {
    if (left != right && (std::string(side) == "left") != left) continue;  // "the right arm swings too much"
    Op o = op(OpKind::kTranslate, std::string(side) + "_hand", less ? "backward" : "forward");
    o.time = joint_time(TimeFn::kWhenJoint, std::string(side) + "_hand", "furthest_from_body");
    o.time.occurrence = "all";
    ops->push_back(o);
  }
  notes_.push_back("the arm swing is each hand's furthest reach, every time");
  return true;
}

// "hold the point a moment", "hold the bow longer", "freeze the jump": what is held is the named
// movement's own extreme, the bottom of a dip and the top of anything else (the motion's phase);
// std::nullopt when the note holds no movement ("hold the pose" is wherever the playhead is).
std::optional<When> Reader::held_phase() {
  for (size_t i = 0; i + 2 < raw_.size(); ++i) {
    if (!is_any(raw_[i], {"hold", "linger", "freeze"}) || raw_[i + 1] != "the") continue;
    const std::string& x = raw_[i + 2];
    if (!find_parts(Words{x}).empty() || is_any(x, {"pose", "position", "frame", "shot", "camera", "moment"}))
      return std::nullopt;
    return motion_phase(!is_any(x, {"bow", "crouch", "squat", "dip", "plie", "bottom", "lunge"}));
  }
  return std::nullopt;
}

Expected<bool> Reader::emit_hold(const Frame& f, std::vector<Op>* ops) {
  const Words& m = f.words;
  const bool said_part = std::any_of(f.parts.begin(), f.parts.end(), [](const PartRef& p) { return p.index >= 0; });
  const bool hold = has_any(m, {"hold", "linger", "pause", "freeze"}) &&
                    (has_any(raw_, {"it", "there", "that"}) || f.when.kind != When::kNone) && !said_part;
  if (!hold) return false;
  Op o;
  o.kind = OpKind::kChangeSpeed;
  o.speed = "pause";
  o.amount = amount_;
  if (f.when.kind != When::kNone) {
    if (Status st = single_time(&o.time, Action::kNone); !st.ok()) return st;
  } else if (auto last = last_program();
             last && !last->ops.empty() && last->ops[0].time.fn != TimeFn::kGlobalMoment && !last->ops[0].end) {
    o.time = last->ops[0].time;  // "there": where the last edit was
    notes_.push_back("\"there\" is the moment of the last edit");
  } else if (auto p = motion_phase(!has_any(raw_, {"bow", "crouch", "squat", "dip", "plie", "bottom", "lunge"}))) {
    When keep = when_;
    when_ = *p;
    Status st = single_time(&o.time, Action::kNone);
    when_ = keep;
    if (!st.ok()) return st;
    notes_.push_back(p->moment == "lowest" ? "the pause is at the bottom of the motion"
                                           : "the pause is at the top of the motion");
  } else {
    o.time.fn = TimeFn::kCurrentFrame;
  }
  ops->push_back(o);
  return true;
}

}  // namespace meo::llm::detail
