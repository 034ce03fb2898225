// The validated program in the typed form the engine consumes (docs/ARCHITECTURE.md, "Typed
// programs"): directions, amounts, speeds and moments as enums, joints as canonical joint indices,
// occurrences parsed. compile_program runs after validate_program; the engine compiles once and
// switches on these instead of comparing the words the user wrote. Every enum's words come from one
// table in vocabulary.cpp, the same one the validator's word lists are built from, so the two cannot
// disagree. Each typed op keeps its source op for reports and messages.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "meo/core/program/program.hpp"
#include "meo/core/status.hpp"

namespace meo::program {

// Every direction word of the vocabulary: rotate, translate, relative_translate. kNone where the op
// takes no direction (fix_joint, change_speed).
enum class Direction {
  kNone,
  kFlex,
  kExtend,
  kAbduct,
  kAdduct,
  kUp,
  kDown,
  kForward,
  kBackward,
  kOutward,
  kInward,
  kTowards,
  kAway,
  kAbove,
  kBelow,
  kInFront,
  kBehind,
  kContact,
  kNextTo,
};

enum class Amount { kSlightly, kNormal, kALot };

// kNone for every op but change_speed.
enum class Speed { kNone, kFast, kSlow, kPause };

// Global moments (at_global_moment) and joint moments (when_joint, ...); kNone for at_frame and
// get_current_frame.
enum class Moment {
  kNone,
  kStartOfMotion,
  kMiddleOfMotion,
  kEndOfMotion,
  kEntireMotion,
  kHighest,
  kLowest,
  kMidrangeHeight,
  kFurthestFromBody,
  kClosestToBody,
  kTouchesGround,
  kLeavesGround,
};

// relative_translate's target / fix_joint's location: another joint, the ground, or in place.
enum class TargetKind { kNone, kJoint, kGround, kInPlace };

enum class Side { kNone, kLeft, kRight };

// occurrence= of a joint function (docs/MEO_LANGUAGE.md, "Repeated moments"): "" the most extreme
// frame, "all", "playhead", or "1", "2", ... the nth in time.
enum class OccurrenceKind { kMostExtreme, kAll, kPlayhead, kNth };

struct Occurrence {
  OccurrenceKind kind = OccurrenceKind::kMostExtreme;
  int nth = 0;  // kNth: 1-based
  bool operator==(const Occurrence& o) const { return kind == o.kind && nth == o.nth; }
};

struct TypedTime {
  TimeFn fn = TimeFn::kGlobalMoment;
  long long frame = 0;  // kAtFrame
  Moment moment = Moment::kNone;
  int joint = -1;  // joint functions: the reference joint's canonical index
  bool is_verb = false;
  Occurrence occurrence;
  int line = 0;
  TimeExpr source;  // as written, for messages (print_time)
};

struct TypedOp {
  OpKind kind = OpKind::kRotate;
  int joint = -1;  // the edited joint's canonical index (-1 for change_speed)
  Side side = Side::kNone;
  Direction direction = Direction::kNone;
  TargetKind target_kind = TargetKind::kNone;
  int target = -1;  // TargetKind::kJoint: the other joint's canonical index
  Speed speed = Speed::kNone;
  Amount amount = Amount::kNormal;
  TypedTime time;
  std::optional<TypedTime> end;
  int line = 0;
  Op source;  // as written (after normalize_program), for reports and print_op
};

struct TypedProgram {
  std::vector<TypedOp> ops;
  Program source;
};

// Compiles a validated program. Fails only on a program validate_program would refuse a word of:
// InvalidArgument naming the line and the word ("line 3: do_rotate(): \"sideways\" is not a
// direction word").
Expected<TypedProgram> compile_program(const Program& program);
Expected<TypedOp> compile_op(const Op& op);
Expected<TypedTime> compile_time(const TimeExpr& time, int op_line = 0);
// "" / "all" / "playhead" / "1".."1000"; nullopt for anything else.
std::optional<Occurrence> parse_occurrence(const std::string& word);

// The vocabulary word of each value ("" for kNone), and back (nullopt for a word not in the table).
const char* word(Direction d);
const char* word(Amount a);
const char* word(Speed s);
const char* word(Moment m);
const char* word(TargetKind t);  // "ground", "in_place"; "" for kJoint and kNone
std::optional<Direction> direction_of(const std::string& word);
std::optional<Amount> amount_of(const std::string& word);
std::optional<Speed> speed_of(const std::string& word);
std::optional<Moment> moment_of(const std::string& word);
std::optional<TargetKind> target_kind_of(const std::string& word);  // "ground" / "in_place" only
// The MEO joint name of a canonical index ("" when no MEO joint stands for it).
const char* joint_word(int canonical_joint);

}  // namespace meo::program
