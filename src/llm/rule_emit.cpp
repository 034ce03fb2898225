// The RuleTranslator's last stage (rule_reader.hpp): a resolved frame to MEO operations, one emitter
// per kind of edit, tried in order (docs/NATURAL_LANGUAGE.md lists what each understands).
#include <algorithm>

#include "notes_carried.hpp"
#include "notes_verbs.hpp"
#include "rule_reader.hpp"
#include "rule_text.hpp"

namespace meo::llm::detail {
using program::Op;
using program::OpKind;
using program::TimeExpr;
using program::TimeFn;

namespace {
bool named(const Frame& f, Part q) {
  return std::any_of(f.parts.begin(), f.parts.end(), [q](const PartRef& p) { return p.part == q; });
}
bool is_any_of(const std::string& x, std::initializer_list<const char*> words) {
  for (const char* c : words) {
    if (x == c) return true;
  }
  return false;
}
bool is_torso_word(const std::string& w) {
  return w == "torso" || w == "spine" || w == "posture" || w == "trunk" || w == "body" || w == "belly" ||
         w == "stomach";
}

// The direction a translation note says, the first of up, down, forward, backward, outward, inward
// it has a word for; "" when none.
std::string translation_direction(const Words& m) {
  std::string dir;
  if (has_any(m, {"higher", "up", "upward", "upwards", "raise", "lift", "high", "taller"})) dir = "up";
  if (has_any(m, {"lower", "down", "downward", "downwards", "drop", "low"})) dir = dir.empty() ? "down" : dir;
  if (has_any(m, {"forward", "forwards", "further", "farther", "longer", "harder", "extend", "reach", "push"}))
    dir = dir.empty() ? "forward" : dir;
  if (has_any(m, {"back", "backward", "backwards", "behind", "pull"})) dir = dir.empty() ? "backward" : dir;
  if (has_any(m, {"sideways", "outward", "outwards", "apart", "out", "wide", "wider", "spread", "open"}))
    dir = dir.empty() ? "outward" : dir;
  if (has_any(m, {"in", "inward", "inwards", "closer", "narrower"})) dir = dir.empty() ? "inward" : dir;
  return dir;
}

}  // namespace

// ---- stage 4: the program --------------------------------------------------------------------

Expected<std::vector<Op>> Reader::emit(const Frame& f) {
  if (!f.copied.empty()) return f.copied;
  said_arm_ = said_leg_ = Side::kUnknown;
  for (const PartRef& p : f.parts) {
    if (p.index < 0 || (p.side != Side::kLeft && p.side != Side::kRight)) continue;
    // "the standing knee": the limb that does not do the action; the action's own times keep its side.
    const size_t at = static_cast<size_t>(p.index);
    if (at > 0 && at <= f.words.size() &&
        is_any(f.words[at - 1], {"standing", "supporting", "support", "planted", "grounded", "base", "idle"}))
      continue;
    if (arm_part(p.part) && said_arm_ == Side::kUnknown) said_arm_ = p.side;
    if (leg_part(p.part) && said_leg_ == Side::kUnknown) said_leg_ = p.side;
  }
  when_ = f.when;
  amount_ = f.amount;
  std::vector<Op> ops;
  // emit_rotation tries emit_relation after the knee ("lift your knee to your chest" is the hip flexing).
  Status failed;
  for (auto stage : {&Reader::emit_bounce, &Reader::emit_arm_swing, &Reader::emit_speed, &Reader::emit_posture,
                     &Reader::emit_rotation, &Reader::emit_translation}) {
    auto done = (this->*stage)(f, &ops);
    if (!done.ok()) {
      failed = done.status();
      break;
    }
    if (*done) return ops;
  }
  // What the grammar's emitters do not read: changes named by a phase of the motion (rule_phases.cpp).
  ops.clear();
  auto phase = emit_hold(f, &ops);
  if (!phase.ok()) return phase.status();
  if (*phase) return ops;
  if (!failed.ok()) return failed;
  const auto named =
      std::find_if(f.parts.begin(), f.parts.end(), [](const PartRef& p) { return p.part != Part::kGround; });
  if (named != f.parts.end()) {
    return InvalidArgument("I did not understand what to do with the " + named->word +
                           "; say for example higher, lower, forward, back, out or in.");
  }
  return InvalidArgument("I did not understand \"" + req_.instruction +
                         "\"; name a body part and a change, for example \"raise your left hand\".");
}

Op Reader::op(OpKind kind, const std::string& joint, const std::string& dir) const {
  Op o;
  o.kind = kind;
  o.joint = joint;
  o.direction = dir;
  o.amount = amount_;
  return o;
}

// faster / slower / pause.
Expected<bool> Reader::emit_speed(const Frame& f, std::vector<Op>* ops) {
  const Words& m = f.words;
  const bool fast = has_any(m, {"faster", "quickly", "fast", "hurry", "sped", "rapidly"}) || has_phrase(m, "speed up");
  const bool slow = has_any(m, {"slower", "slowly", "slow"}) || has_phrase(m, "slow down");
  const bool hold = has(m, "hold") && (f.parts.empty() || has_phrase(m, "hold the pose")) && !has(m, "it");
  const bool pause = has_any(m, {"pause", "freeze", "stop", "halt", "wait"}) || has_phrase(m, "hold still") || hold;
  const bool body_only =
      std::all_of(f.parts.begin(), f.parts.end(), [](const PartRef& p) { return p.part == Part::kWaist; });
  if (!(fast || slow || pause) || !(f.parts.empty() || f.action != Action::kNone || (body_only && !pause)))
    return false;
  Op o;
  o.kind = OpKind::kChangeSpeed;
  o.speed = pause ? "pause" : fast ? "fast" : "slow";
  o.amount = amount_;
  // "walk faster": the walk is the whole clip.
  const Action a =
      f.action == Action::kStep || has_any(m, {"walk", "walking", "run", "running"}) ? Action::kNone : f.action;
  if (pause) {
    if (Status s = single_time(&o.time, a); !s.ok()) return s;
    if (when_.kind == When::kNone && a == Action::kNone) {
      o.time = TimeExpr();
      o.time.fn = TimeFn::kCurrentFrame;
      if (auto held = held_phase()) {  // "hold the point": at the movement's extreme (rule_phases.cpp)
        const When keep = when_;
        when_ = *held;
        Status st = single_time(&o.time, Action::kNone);
        when_ = keep;
        if (!st.ok()) return st;
      }
    }
  } else if (Status s = interval(&o.time, &o.end, a); !s.ok()) {
    return s;
  }
  ops->push_back(o);
  return true;
}

// Guard the face, clap / catch, keep a part planted or still.
Expected<bool> Reader::emit_posture(const Frame& f, std::vector<Op>* ops) {
  const Words& m = f.words;
  const auto& parts = f.parts;
  if (has_any(m, {"guard", "cover", "protect", "block", "shield"}) && named(f, Part::kHead)) {
    std::vector<Side> hands = {Side::kLeft, Side::kRight};
    for (const PartRef& p : parts) {
      if (p.part == Part::kHand) {
        if (Status s = sides(p, Action::kNone, &hands); !s.ok()) return s;
      }
    }
    for (Side s : hands) {
      Op o = op(OpKind::kRelativeTranslate, joint_name(Part::kHand, s), "in_front");
      o.target = "head";
      if (Status st = interval(&o.time, &o.end, Action::kNone); !st.ok()) return st;
      ops->push_back(o);
    }
    return true;
  }
  if (has_any(m, {"clap", "catch"}) ||
      (has_any(m, {"together", "meet", "join"}) && !parts.empty() && parts[0].part == Part::kHand) ||
      (has_any(m, {"touch", "meet"}) && parts.size() == 1 && parts[0].part == Part::kHand && parts[0].plural)) {
    Op o = op(OpKind::kRelativeTranslate, "left_hand", "contact");
    o.target = "right_hand";
    if (Status st = interval(&o.time, &o.end, Action::kNone); !st.ok()) return st;
    ops->push_back(o);
    return true;
  }
  // "nail it to the floor", "lock the hand in place", "glue the feet down".
  // A pinning verb says both ("anchor the left heel", "freeze the hand where it is").
  // "lock the feet" pins them; "lock the legs" straightens them (emit_rotation).
  const bool limb_word = !parts.empty() && is_any_of(parts[0].word, {"leg", "legs", "arm", "arms"});
  const bool pin_verb =
      (has_any(m, {"pin", "nail", "glue", "anchor", "freeze", "fasten"}) || (has(m, "lock") && !limb_word)) &&
      (parts.empty() || parts[0].part == Part::kHand || parts[0].part == Part::kFoot);
  const bool keep = pin_verb ||
                    has_any(m, {"keep", "plant", "pin", "hold", "stay", "stays", "leave", "nail", "glue", "lock",
                                "anchor", "stick", "fix", "fasten", "stop", "prevent"}) ||
                    has(m, "planted");
  // "keep the foot off the ground" is a relation (emit_relation), not a pin.
  const bool still =
      !has(m, "off") &&
      (pin_verb ||
       has_any(m, {"planted", "still", "place", "ground", "floor", "down", "fixed", "there", "stationary", "steady"}) ||
       has(m, "plant"));
  if (!keep || !still) return false;
  // "keep the right hand steady in front of his chest": the place is the relation; steady says how.
  const bool placed = parts.size() >= 2 && parts[1].part != Part::kGround && !pin_verb &&
                      has_any(m, {"steady", "still", "stable"}) &&
                      (has_phrase(m, "in front of") || has_any(m, {"above", "below", "behind", "beside", "by"}) ||
                       has_phrase(m, "next to"));
  if (placed) return false;
  if (parts.empty() || parts[0].part == Part::kWaist || has_phrase(m, "stay in place")) {
    Op o = op(OpKind::kFixJoint, "waist", "");
    o.target = "in_place";
    if (Status st = interval(&o.time, &o.end, Action::kNone); !st.ok()) return st;
    ops->push_back(o);
    return true;
  }
  const PartRef& p = parts[0];
  if (p.part != Part::kHand && p.part != Part::kFoot) {
    return InvalidArgument("I can keep a hand, a foot or the whole body in place, not the " + p.word + ".");
  }
  std::vector<Side> ss;
  if (Status s = sides(p, Action::kNone, &ss); !s.ok()) return s;
  const bool ground =
      (has_any(m, {"planted", "ground", "floor", "down", "plant"}) || (pin_verb && !has_any(m, {"freeze", "place"}))) &&
      p.part == Part::kFoot;
  for (Side s : ss) {
    Op o = op(OpKind::kFixJoint, joint_name(p.part, s), "");
    o.target = ground ? "ground" : "in_place";
    if (Status st = interval(&o.time, &o.end, Action::kNone); !st.ok()) return st;
    ops->push_back(o);
  }
  return true;
}

Expected<bool> Reader::rotate_parts(const Frame& f, Part part, const std::string& dir, std::vector<Op>* ops) {
  const bool sided = part != Part::kWaist && part != Part::kHead && part != Part::kChest;
  std::vector<Side> ss = sided ? std::vector<Side>{Side::kLeft, Side::kRight} : std::vector<Side>{Side::kLeft};
  for (const PartRef& p : f.parts) {
    if (!sided) break;
    if (p.part == part || (part == Part::kShoulder && p.part == Part::kHand) ||
        (part == Part::kHip && (p.part == Part::kFoot || p.part == Part::kKnee)) ||
        (part == Part::kKnee && p.part == Part::kFoot) || (part == Part::kElbow && p.part == Part::kHand)) {
      if (Status s = sides(p, f.action, &ss); !s.ok()) return s;
      break;
    }
  }
  for (Side s : ss) {
    Op o = op(OpKind::kRotate, joint_name(part, s), dir);
    if (Status st = single_time(&o.time, f.action); !st.ok()) return st;
    ops->push_back(o);
  }
  return true;
}

// The spine and the head by their own words: "straighten up the torso", "stand more upright", "chest
// up", "tuck the chin", "the landing is too stiff" (the knees at the landing).
Expected<bool> Reader::emit_torso_head(const Frame& f, std::vector<Op>* ops) {
  const Words& m = f.words;
  // "straighten up the torso", "keep the torso upright": the spine extends.
  // The waist is the spine's hinge: "straighten at the waist" extends the spine as the torso's words do.
  const bool torso =
      named(f, Part::kChest) || named(f, Part::kWaist) ||
      std::any_of(f.parts.begin(), f.parts.end(), [](const PartRef& p) { return is_torso_word(p.word); });
  if (torso && has_any(m, {"straighten", "upright", "straight", "erect", "tall", "taller"}))
    return rotate_parts(f, Part::kWaist, "extend", ops);
  // "stand more upright", "sit up straight", "straighten up": no part, the spine.
  if (f.parts.empty() && (has_any(m, {"upright", "erect"}) || has_phrase(m, "straighten up") ||
                          has_phrase(m, "sit up straight") || has_phrase(m, "sit up")))
    return rotate_parts(f, Part::kWaist, "extend", ops);
  if (torso && has_any(m, {"round", "curl", "hunch", "bend", "flex"}) && !has_any(m, {"back", "backward"}))
    return rotate_parts(f, Part::kWaist, "flex", ops);
  // "the landing is too stiff" (-> bend), "land softer": the knees bend at the landing.
  if (f.parts.empty() && (f.action == Action::kLand || f.action == Action::kJump) &&
      (has_any(m, {"bend", "flex"}) || (f.action == Action::kLand && has_any(m, {"softer", "soft", "softly"}))))
    return rotate_parts(f, Part::kKnee, "flex", ops);
  // "make the bow shallower": less bend.
  if (has(m, "bow") && has_any(m, {"shallower", "smaller", "less", "shallow"}))
    return rotate_parts(f, Part::kWaist, "extend", ops);
  // "tuck the chin", "lift the chin": the head bends forward or back.
  if (named(f, Part::kHead) && (has_any(m, {"tuck", "tucked", "duck", "inward"}) || (has(m, "in") && !has(m, "out"))))
    return rotate_parts(f, Part::kHead, "flex", ops);
  if (named(f, Part::kHead) && has_any(m, {"raise", "lift", "higher", "up"}) && !has(m, "down"))
    return rotate_parts(f, Part::kHead, "extend", ops);
  // "lean the upper body forward", "tilt the torso back", "chest up": the spine bends.
  const bool only_torso = !f.parts.empty() && std::all_of(f.parts.begin(), f.parts.end(), [](const PartRef& p) {
    return p.part == Part::kChest || is_torso_word(p.word);
  });
  if (only_torso && has_any(m, {"lean", "tilt", "bend", "tip", "pitch"}) && has_any(m, {"forward", "forwards"}))
    return rotate_parts(f, Part::kWaist, "flex", ops);
  if (only_torso &&
      (has_any(m, {"lean", "tilt", "bend", "tip", "arch"}) && has_any(m, {"back", "backward", "backwards"})))
    return rotate_parts(f, Part::kWaist, "extend", ops);
  if (only_torso && named(f, Part::kChest) && has_any(m, {"up", "out", "lift", "raise", "open", "puff", "proud"}))
    return rotate_parts(f, Part::kWaist, "extend", ops);
  return false;
}

namespace {

// A knee lowered is the thigh lowered, the hip extending; a knee to the floor is a relation, "knee
// height" a height, and a knee bent or straightened turns at the knee.
bool knee_lowered(const Frame& f) {
  const auto knee =
      std::find_if(f.parts.begin(), f.parts.end(), [](const PartRef& p) { return p.part == Part::kKnee; });
  return knee != f.parts.end() && has_any(f.words, {"down", "lower", "drop"}) &&
         !has_any(f.words, {"bend", "bent", "flex", "straighten", "straight", "floor", "ground", "height", "level"});
}

}  // namespace

// Bend / straighten, lean, look, and a limb word with an anatomical direction (limb_directions()).
// The knee's readings: up (to the chest) is the hip flexing (and the knee folding), "tuck the knees"
// folds them, and a knee carried elsewhere is the hip; std::nullopt when the frame is none of them.
std::optional<Expected<bool>> Reader::emit_knee(const Frame& f, std::vector<Op>* ops) {
  const Words& m = f.words;
  if (named(f, Part::kKnee) && has(m, "tuck")) return rotate_parts(f, Part::kKnee, "flex", ops);
  if (named(f, Part::kKnee) && has_any(m, {"up", "higher", "raise", "lift", "chest"})) {
    auto r = rotate_parts(f, Part::kHip, "flex", ops);
    if (!r.ok() || !has(m, "chest")) return r;
    return rotate_parts(f, Part::kKnee, "flex", ops);
  }
  // The knee is carried by the hip: down or back (the thigh lowered) is the hip extending, out or in
  // (ab/ad)ducting it.
  if (const char* hip = knee_by_hip(f); hip || knee_lowered(f))
    return rotate_parts(f, Part::kHip, hip ? hip : "extend", ops);
  return std::nullopt;
}

Expected<bool> Reader::emit_rotation(const Frame& f, std::vector<Op>* ops) {
  const Words& m = f.words;
  if (auto knee = emit_knee(f, ops)) return *knee;
  // "point the toes", "flex the ankles": the ankle itself turns (notes_verbs.cpp).
  if (const char* turn = ankle_turn(m, f.parts)) return rotate_parts(f, Part::kFoot, turn, ops);
  auto rel = emit_relation(f, ops);
  if (!rel.ok() || *rel) return rel;
  auto torso = emit_torso_head(f, ops);
  if (!torso.ok() || *torso) return torso;
  // A limb word ("arm", "leg") with a direction: the shoulder or hip moves anatomically.
  for (const PartRef& p : f.parts) {
    const bool arm = p.word == "arm" || p.word == "arms";
    const bool leg = p.word == "leg" || p.word == "legs";
    if (!arm && !leg) continue;
    for (const LimbDirection& d : limb_directions()) {
      if ((arm ? "arm" : "leg") != std::string(d.limb) || !has(m, d.word)) continue;
      if (leg && has(m, "kick")) break;
      return rotate_parts(f, arm ? Part::kShoulder : Part::kHip, d.direction, ops);
    }
  }
  const bool arm_word =
      std::any_of(f.parts.begin(), f.parts.end(), [](const PartRef& p) { return p.word == "arm" || p.word == "arms"; });
  const bool leg_word =
      std::any_of(f.parts.begin(), f.parts.end(), [](const PartRef& p) { return p.word == "leg" || p.word == "legs"; });
  // "keep the knees soft", "bend the right leg": the knee bends; "lock the elbows", "fully extended": straightens.
  const bool bend = has_any(m, {"bend", "bent", "flex"}) ||
                    (has_any(m, {"soft", "softer", "relaxed"}) && (named(f, Part::kKnee) || named(f, Part::kElbow)));
  if (bend && (named(f, Part::kKnee) || leg_word)) return rotate_parts(f, Part::kKnee, "flex", ops);
  if (has_any(m, {"straighten", "straight", "lock", "extend", "extended"}) &&
      (named(f, Part::kKnee) || named(f, Part::kFoot))) {
    return rotate_parts(f, Part::kKnee, "extend", ops);
  }
  if (bend && (named(f, Part::kElbow) || named(f, Part::kHand))) {
    return rotate_parts(f, Part::kElbow, "flex", ops);
  }
  if ((has_any(m, {"straighten", "straight", "extend", "extended"}) || (has(m, "lock") && named(f, Part::kElbow))) &&
      (named(f, Part::kElbow) || (named(f, Part::kHand) && (arm_word || !has(m, "extend"))))) {
    return rotate_parts(f, Part::kElbow, "extend", ops);
  }
  if (has_phrase(m, "lean forward") || has_phrase(m, "bend forward") || has_phrase(m, "bend over") ||
      has_any(m, {"bow", "hunch", "slouch"}) || has_phrase(m, "lean in") || has_phrase(m, "lean into") ||
      has_phrase(m, "lean forward")) {
    return rotate_parts(f, Part::kWaist, "flex", ops);
  }
  if (has_phrase(m, "lean back") || has(m, "arch") || has_phrase(m, "bend back")) {
    return rotate_parts(f, Part::kWaist, "extend", ops);
  }
  if (has_phrase(m, "look down") || has(m, "nod") || has_phrase(m, "head down") || has_phrase(m, "chin down") ||
      ((has_any(m, {"drop", "lower", "tilt"}) && named(f, Part::kHead) && has_any(m, {"drop", "down", "lower"})))) {
    return rotate_parts(f, Part::kHead, "flex", ops);
  }
  if (has_phrase(m, "look up") || has_phrase(m, "head up") || has_phrase(m, "chin up") ||
      (named(f, Part::kHead) && has(m, "tilt") && has(m, "back"))) {
    return rotate_parts(f, Part::kHead, "extend", ops);
  }
  // "shoulders back", "pull the shoulders back": the chest opens; "shoulders forward": it closes. Both
  // shoulders move with the spine (one shoulder said alone is its arm).
  const bool shoulders =
      std::any_of(f.parts.begin(), f.parts.end(), [](const PartRef& p) { return p.word == "shoulders" && p.plural; });
  if (shoulders && !arm_word && has_any(m, {"back", "backward", "open"}) && !has_any(m, {"down", "up"}))
    return rotate_parts(f, Part::kWaist, "extend", ops);
  if (shoulders && !arm_word && has_any(m, {"forward", "rounded", "round"}) && !has_any(m, {"down", "up"}))
    return rotate_parts(f, Part::kWaist, "flex", ops);
  if (!arm_word) return false;
  const bool sideways = has_any(m, {"sideways", "out", "wide", "wider", "spread", "open", "outward"});
  if (sideways) return rotate_parts(f, Part::kShoulder, "abduct", ops);
  if (has_any(m, {"in", "down", "lower", "inward", "by", "close"}))
    return rotate_parts(f, Part::kShoulder, "adduct", ops);
  if (has_any(m, {"raise", "lift", "up", "higher", "forward"})) return rotate_parts(f, Part::kShoulder, "flex", ops);
  if (has_any(m, {"back", "backward", "behind"})) return rotate_parts(f, Part::kShoulder, "extend", ops);
  return false;
}

// The whole body up or down, an action made bigger ("kick higher", "jump" itself), or a hand / foot
// moved in a direction.
// "kick higher", "make the hop smaller", "now leap": the action's own joint (the body for a jump or a
// squat) moved at the action's moment, in `dir` or in the action's own direction.
Expected<bool> Reader::emit_action_translation(const Words& m, Action action, std::string dir, std::vector<Op>* ops) {
  // "make the hop smaller", "more oomph on the kick": the action's own direction, less or more of it.
  const bool smaller = has_any(m, {"smaller", "less", "weaker", "softer", "gentler", "lighter", "shorter"});
  if ((dir.empty() || smaller) && (smaller || has_any(m, {"bigger", "stronger", "longer", "big"}))) {
    const bool up = action == Action::kJump || action == Action::kKick || action == Action::kWave;
    dir = up ? (smaller ? "down" : "up") : smaller ? "backward" : "forward";
  }
  if (dir.empty() && action == Action::kJump) dir = "up";
  if (dir.empty()) {
    const char* what = action == Action::kKick    ? "kick"
                       : action == Action::kPunch ? "punch"
                       : action == Action::kJump  ? "jump"
                                                  : "movement";
    return InvalidArgument(std::string("I did not understand how to change the ") + what +
                           "; say for example higher, lower, further or faster.");
  }
  auto am = action_moment(action);
  if (!am.ok()) return am.status();
  const std::string joint = action == Action::kJump || action == Action::kSquat ? "waist" : am->first;
  if (joint == "waist" && (dir == "outward" || dir == "inward")) {
    return InvalidArgument("I did not understand which way to move the body; say higher, lower, forward or back.");
  }
  Op o = op(OpKind::kTranslate, joint, dir);
  if (Status s = single_time(&o.time, action); !s.ok()) return s;
  ops->push_back(o);
  return true;
}

Expected<bool> Reader::emit_translation(const Frame& f, std::vector<Op>* ops) {
  const Words& m = f.words;
  const auto& parts = f.parts;
  const Action action = f.action;
  auto waist = [&](const std::string& dir, Action fallback) -> Expected<bool> {
    Op o = op(OpKind::kTranslate, "waist", dir);
    if (Status s = single_time(&o.time, fallback); !s.ok()) return s;
    ops->push_back(o);
    return true;
  };
  if (has_any(m, {"squat", "crouch", "crouched", "duck", "sit", "sink", "settle", "dip"}) || has_phrase(m, "get low") ||
      has_phrase(m, "get lower") || has_phrase(m, "go low") || has_phrase(m, "go lower") || has_phrase(m, "stay low") ||
      has_phrase(m, "stay lower") || has_phrase(m, "lower your body") || has_phrase(m, "lower your hips") ||
      has_phrase(m, "hips down") || has_phrase(m, "bend down")) {
    // "sink deeper on the landing": a landing said beside the squat is its moment.
    return waist("down", action == Action::kLand ? action : Action::kNone);
  }
  if (has_phrase(m, "stand taller") || has_phrase(m, "stand tall") || has_phrase(m, "stand up straight") ||
      has_phrase(m, "hips up") || has_phrase(m, "rise up")) {
    return waist("up", Action::kNone);
  }
  std::string dir = translation_direction(m);

  // Actions: "kick higher", "punch further", "jump higher"; a jump itself ("hop at the start", "now
  // leap") lifts the body at that time (docs/MEO_LANGUAGE.md: do_translate("waist", "up", ...)).
  if (action != Action::kNone && parts.empty()) return emit_action_translation(m, action, dir, ops);
  if (parts.empty() || dir.empty()) return false;
  // "<part> <direction>": raise your left hand, move your feet apart.
  const PartRef& p = parts[0];
  Part part = p.part == Part::kHip ? Part::kWaist : p.part;
  if (part == Part::kHead || part == Part::kChest) {
    return InvalidArgument(
        "I can move hands, feet and the whole body, or bend the head; I did not understand how to move the " + p.word +
        " " + dir + ".");
  }
  if (part == Part::kWaist) {
    if (dir == "outward" || dir == "inward") {
      return InvalidArgument("I did not understand which way to move the body; say higher, lower, forward or back.");
    }
    return waist(dir, action);
  }
  if (part != Part::kHand && part != Part::kFoot) {
    return InvalidArgument("I did not understand how to move the " + p.word + "; name a hand or a foot.");
  }
  // "raise the left hand and the right foot": each hand or foot joined by "and" moves the same way.
  std::vector<const PartRef*> movers = {&p};
  for (size_t k = 1; k < parts.size(); ++k) {
    const PartRef& q = parts[k];
    const auto from = m.begin() + movers.back()->index, to = m.begin() + q.index;
    if (q.index < 0 || movers.back()->index < 0 || std::find(from, to, "and") == to) break;
    if (q.part != Part::kHand && q.part != Part::kFoot) break;
    movers.push_back(&q);
  }
  for (const PartRef* mp : movers) {
    std::vector<Side> ss;
    if (Status s = sides(*mp, action, &ss); !s.ok()) return s;
    const Part mpart = mp == &p ? part : mp->part;
    for (Side s : ss) {
      Op o = op(OpKind::kTranslate, joint_name(mpart, s), dir);
      if (Status st = single_time(&o.time, action); !st.ok()) return st;
      ops->push_back(o);
    }
  }
  return true;
}

}  // namespace meo::llm::detail
