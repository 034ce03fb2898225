#include "meo/core/program/validator.hpp"

#include <map>

#include "meo/core/program/vocabulary.hpp"

namespace meo::program {
namespace {

std::string at_line(int line) { return line > 0 ? "line " + std::to_string(line) + ": " : ""; }

std::string quoted(const std::string& s) { return "\"" + s + "\""; }

void normalize_word(const std::map<std::string, std::string>& aliases, std::string* w) {
  auto it = aliases.find(*w);
  if (it != aliases.end()) *w = it->second;
}

const std::map<std::string, std::string>& joint_aliases() {
  static const std::map<std::string, std::string> m = {{"pelvis", "waist"},
                                                       {"hips", "waist"},
                                                       {"root", "waist"},
                                                       {"torso", "chest"},
                                                       {"spine", "chest"},
                                                       {"left_wrist", "left_hand"},
                                                       {"right_wrist", "right_hand"},
                                                       {"left_ankle", "left_foot"},
                                                       {"right_ankle", "right_foot"},
                                                       {"neck", "head"},
                                                       {"floor", "ground"}};
  return m;
}

const std::map<std::string, std::string>& direction_aliases() {
  static const std::map<std::string, std::string> m = {
      {"out", "outward"},      {"outwards", "outward"},   {"in", "inward"},        {"inwards", "inward"},
      {"back", "backward"},    {"backwards", "backward"}, {"forwards", "forward"}, {"toward", "towards"},
      {"infront", "in_front"}, {"in front", "in_front"},  {"flexion", "flex"},     {"extension", "extend"},
      {"abduction", "abduct"}, {"adduction", "adduct"},   {"away_from", "away"},   {"next to", "next_to"},
      {"higher", "up"},        {"lower", "down"}};
  return m;
}

void normalize_time(TimeExpr* t) {
  normalize_word(joint_aliases(), &t->joint);
  static const std::map<std::string, std::string> moments = {
      {"start", "start_of_motion"}, {"middle", "middle_of_motion"},    {"end", "end_of_motion"},
      {"entire", "entire_motion"},  {"whole_motion", "entire_motion"}, {"highest_point", "highest"},
      {"lowest_point", "lowest"}};
  normalize_word(moments, &t->moment);
  static const std::map<std::string, std::string> occurrences = {
      {"every", "all"}, {"each", "all"}, {"current", "playhead"}, {"first", "1"}, {"second", "2"}, {"third", "3"}};
  normalize_word(occurrences, &t->occurrence);
}

// occurrence=: only on joint functions. "all" on an interval (relative_translate, fix_joint,
// change_speed) is one interval per occurrence: its end is absent or at every occurrence as well,
// so that the k-th start pairs with the k-th end (docs/MEO_LANGUAGE.md, "Repeated moments").
Status check_all_interval(const TimeExpr& t, const Op& op, const std::string& where) {
  const bool is_start = &t == &op.time;
  const TimeExpr* other = is_start ? (op.end ? &*op.end : nullptr) : &op.time;
  if (other == nullptr || other->occurrence == "all") return Status::Ok();
  return InvalidArgument(where + "occurrence=\"all\" on one end of an interval needs occurrence=\"all\" on " +
                         (is_start ? "its end (or no end)" : "its start") +
                         ": each occurrence is one interval; use a number or \"playhead\" for one of them");
}

Status check_occurrence(const TimeExpr& t, const Op& op, const std::string& where) {
  if (t.occurrence.empty()) return Status::Ok();
  const bool joint_fn = t.fn >= TimeFn::kWhenJoint && t.fn <= TimeFn::kAfterJoint;
  if (!joint_fn) {
    return InvalidArgument(where + "occurrence=\"" + t.occurrence + "\" is only for when_joint, as_joint, " +
                           "before_joint and after_joint");
  }
  if (t.occurrence == "playhead") return Status::Ok();
  if (t.occurrence == "all") {
    if (op.kind == OpKind::kRotate || op.kind == OpKind::kTranslate) return Status::Ok();
    return check_all_interval(t, op, where);
  }
  bool digits = t.occurrence.size() <= 4;
  for (char c : t.occurrence) digits = digits && c >= '0' && c <= '9';
  if (digits && std::stoi(t.occurrence) >= 1 && std::stoi(t.occurrence) <= 1000) return Status::Ok();
  return InvalidArgument(where + "occurrence=\"" + t.occurrence +
                         "\" is not an occurrence; use \"all\", \"playhead\" or a number from 1 to 1000");
}

Status check_time(const TimeExpr& t, const Op& op, const char* role) {
  const std::string where = at_line(t.line ? t.line : op.line) + op_name(op.kind) + "(): ";
  if (Status s = check_occurrence(t, op, where); !s.ok()) return s;
  switch (t.fn) {
    case TimeFn::kAtFrame:
    case TimeFn::kCurrentFrame:
      return Status::Ok();
    case TimeFn::kGlobalMoment:
      if (!contains(global_moments(), t.moment)) {
        return InvalidArgument(where + quoted(t.moment) + " is not a moment of at_global_moment; use " +
                               join_words(global_moments()));
      }
      if (std::string(role) == "end" && t.moment == "entire_motion") {
        return InvalidArgument(where + "\"entire_motion\" can only be the start time (it covers the whole clip)");
      }
      return Status::Ok();
    default:
      if (!contains(joint_names(), t.joint)) {
        return InvalidArgument(where + quoted(t.joint) + " is not a joint for " + time_fn_name(t.fn) +
                               "(); joints are " + join_words(joint_names()));
      }
      if (!contains(joint_moments(), t.moment)) {
        return InvalidArgument(where + quoted(t.moment) + " is not a moment for " + time_fn_name(t.fn) +
                               "(); moments are " + join_words(joint_moments()));
      }
      if ((t.moment == "touches_ground" || t.moment == "leaves_ground") && t.joint != "left_foot" &&
          t.joint != "right_foot") {
        return InvalidArgument(where + quoted(t.moment) + " needs a foot; use left_foot or right_foot");
      }
      if ((t.moment == "furthest_from_body" || t.moment == "closest_to_body") && t.joint == "waist") {
        return InvalidArgument(where + "the waist is the body's centre, so \"" + t.moment + "\" is not defined for it");
      }
      return Status::Ok();
  }
}

// The joint an op edits: one it can edit, named with the ones it can.
Status check_joint(const Op& op, const std::string& where) {
  const auto& editable = editable_joints(op.kind);
  if (contains(editable, op.joint)) return Status::Ok();
  const bool known = contains(joint_names(), op.joint);
  std::string what = known ? op.joint + " cannot be " +
                                 (op.kind == OpKind::kRotate     ? std::string("rotated")
                                  : op.kind == OpKind::kFixJoint ? std::string("fixed")
                                                                 : std::string("translated"))
                           : quoted(op.joint) + " is not a joint";
  return InvalidArgument(where + what + "; joints that " +
                         (op.kind == OpKind::kRotate     ? "rotate"
                          : op.kind == OpKind::kFixJoint ? "can be fixed"
                                                         : "translate") +
                         " are: " + join_words(editable));
}

// The target of relative_translate or the location of fix_joint, with the joint and direction.
Status check_target(const Op& op, const std::string& where) {
  const auto targets = targets_for(op.kind);
  if (!contains(targets, op.target)) {
    return InvalidArgument(where + quoted(op.target) + " is not a " +
                           (op.kind == OpKind::kFixJoint ? "location" : "target") + "; use " + join_words(targets));
  }
  if (op.target == op.joint) {
    return InvalidArgument(
        where + op.joint + " cannot be placed relative to itself" +
        (op.kind == OpKind::kFixJoint ? std::string("; to pin it where it is, use \"in_place\"") : ""));
  }
  if (op.target == "ground" && op.kind == OpKind::kRelativeTranslate &&
      !(op.direction == "above" || op.direction == "contact" || op.direction == "towards" || op.direction == "away")) {
    return InvalidArgument(where + "\"" + op.direction +
                           "\" the ground is not defined; with \"ground\" use above, contact, towards or away");
  }
  if (op.target == "ground" && op.joint == "waist") {
    return InvalidArgument(where + "the waist cannot be " +
                           (op.kind == OpKind::kFixJoint ? "fixed to" : "moved relative to") +
                           " the ground; translate it down, or fix it in_place");
  }
  if (op.joint == "waist" && op.kind == OpKind::kFixJoint && op.target != "in_place") {
    return InvalidArgument(where + "the waist can only be fixed \"in_place\"");
  }
  return Status::Ok();
}

// An op's words: its amount, then its speed, or its joint, direction and target.
Status check_words(const Op& op, const std::string& where) {
  if (!contains(amounts(), op.amount)) {
    return InvalidArgument(where + "amount " + quoted(op.amount) + " is not one of " + join_words(amounts()));
  }
  if (op.kind == OpKind::kChangeSpeed) {
    if (!contains(speeds(), op.speed)) {
      return InvalidArgument(where + quoted(op.speed) + " is not a speed; use " + join_words(speeds()));
    }
    return Status::Ok();
  }
  if (Status s = check_joint(op, where); !s.ok()) return s;
  if (op.kind != OpKind::kFixJoint) {
    const auto dirs = directions_for(op.kind, op.joint);
    if (!contains(dirs, op.direction)) {
      return InvalidArgument(where + quoted(op.direction) + " is not a direction for " + op.joint + " in " +
                             op_name(op.kind) + "; use " + join_words(dirs));
    }
  }
  if (op.kind == OpKind::kRelativeTranslate || op.kind == OpKind::kFixJoint) return check_target(op, where);
  return Status::Ok();
}

// An op's start (or only) time and its end time.
Status check_times(const Op& op, const std::string& where) {
  const char* start_role = is_interval_op(op.kind) ? "start" : "time";
  Status s = check_time(op.time, op, start_role);
  if (!s.ok()) return s;
  if (op.end) {
    s = check_time(*op.end, op, "end");
    if (!s.ok()) return s;
    if (op.time.fn == TimeFn::kGlobalMoment && op.time.moment == "entire_motion") {
      return InvalidArgument(where + "an end time is given but the start is \"entire_motion\"; drop the end time");
    }
  }
  if (!is_interval_op(op.kind) && op.end) return InvalidArgument(where + "takes one time, not a start and an end");
  return Status::Ok();
}

}  // namespace

void normalize_program(Program* p) {
  for (Op& op : p->ops) {
    normalize_word(joint_aliases(), &op.joint);
    normalize_word(joint_aliases(), &op.target);
    normalize_word(direction_aliases(), &op.direction);
    if (op.target == "in place" || op.target == "inplace" || op.target == "itself") op.target = "in_place";
    static const std::map<std::string, std::string> amount_aliases = {
        {"slight", "slightly"}, {"a_little", "slightly"}, {"little", "slightly"}, {"lot", "a_lot"},
        {"much", "a_lot"},      {"very", "a_lot"},        {"default", "normal"},  {"medium", "normal"}};
    normalize_word(amount_aliases, &op.amount);
    static const std::map<std::string, std::string> speed_aliases = {
        {"faster", "fast"}, {"slower", "slow"}, {"stop", "pause"}, {"hold", "pause"}, {"freeze", "pause"}};
    normalize_word(speed_aliases, &op.speed);
    normalize_time(&op.time);
    if (op.end) normalize_time(&*op.end);
  }
}

Status validate_program(const Program& p) {
  if (!motion_index(p.load)) {
    return InvalidArgument(at_line(p.load_line) + "load_motion(" + quoted(p.load) + "): motion names are \"motion_N\"");
  }
  if (!motion_index(p.save)) {
    return InvalidArgument(at_line(p.save_line) + "save_motion(" + quoted(p.save) + "): motion names are \"motion_N\"");
  }
  if (p.ops.empty()) return InvalidArgument("the program makes no edit; add at least one do_... call");
  if (p.ops.size() > 64)
    return InvalidArgument("the program has " + std::to_string(p.ops.size()) + " edits; the limit is 64");
  for (const Op& op : p.ops) {
    const std::string where = at_line(op.line) + op_name(op.kind) + "(): ";
    if (Status s = check_words(op, where); !s.ok()) return s;
    if (Status s = check_times(op, where); !s.ok()) return s;
  }
  return Status::Ok();
}

}  // namespace meo::program
