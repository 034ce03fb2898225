// The MEO program IR: what a parsed program is, independent of how it was written (Python text or
// JSON). A program is data, never code: it names a motion to load, a list of operations, and the
// motion to save. Names (joints, directions, moments) are kept as the strings the user wrote; the
// validator checks them against the vocabulary in vocabulary.hpp.
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace meo::program {

// A time expression: at_frame(n), at_global_moment(m), when/as/before/after_joint(j, m),
// get_current_frame().
enum class TimeFn { kAtFrame, kGlobalMoment, kWhenJoint, kAsJoint, kBeforeJoint, kAfterJoint, kCurrentFrame };

struct TimeExpr {
  TimeFn fn = TimeFn::kGlobalMoment;
  long long frame = 0;  // kAtFrame
  std::string moment;   // kGlobalMoment: start_of_motion ...; joint functions: highest ...
  std::string joint;    // joint functions: the reference joint
  bool is_verb = false;
  // Joint functions: which occurrence of a repeated moment (a kick's peak): "" the most extreme in
  // the clip, "all" every occurrence (do_rotate / do_translate), "playhead" the one nearest the
  // playhead, or "1", "2", ... the nth in time (docs/MEO_LANGUAGE.md, "Repeated moments").
  std::string occurrence;
  int line = 0;  // 1-based source line, 0 when unknown (JSON)

  bool operator==(const TimeExpr& o) const {
    return fn == o.fn && frame == o.frame && moment == o.moment && joint == o.joint && is_verb == o.is_verb &&
           occurrence == o.occurrence;
  }
};

enum class OpKind { kRotate, kTranslate, kRelativeTranslate, kFixJoint, kChangeSpeed };

struct Op {
  OpKind kind = OpKind::kRotate;
  std::string joint;      // edited joint (empty for change_speed)
  std::string direction;  // rotate / translate / relative_translate
  std::string target;     // relative_translate: the other joint or "ground"; fix_joint: the location
  std::string speed;      // change_speed: fast / slow / pause
  std::string amount = "normal";
  TimeExpr time;                // rotate/translate: the time; interval ops: the start
  std::optional<TimeExpr> end;  // interval ops only; absent means "same as start"
  int line = 0;

  bool operator==(const Op& o) const {
    return kind == o.kind && joint == o.joint && direction == o.direction && target == o.target && speed == o.speed &&
           amount == o.amount && time == o.time && end == o.end;
  }
};

struct Program {
  std::string function_name = "edit";
  std::string load;  // "motion_N"
  std::string save;  // "motion_M"
  std::vector<Op> ops;
  int load_line = 0;
  int save_line = 0;
  // What the parser accepted with a correction (at_frame("50") read as at_frame(50)); the engine
  // copies them into the edit report's warnings. Not part of the program's identity.
  std::vector<std::string> warnings;

  bool operator==(const Program& o) const { return load == o.load && save == o.save && ops == o.ops; }
};

const char* op_name(OpKind kind);                          // "do_rotate", ...
const char* time_fn_name(TimeFn fn);                       // "at_frame", ...
bool is_interval_op(OpKind kind);                          // relative_translate, fix_joint, change_speed
std::optional<int> motion_index(const std::string& name);  // "motion_3" -> 3

}  // namespace meo::program
