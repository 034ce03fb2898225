#include "meo/core/program/typed_program.hpp"

#include "meo/core/program/vocabulary.hpp"

namespace meo::program {
namespace {

std::string at_line(int line) { return line > 0 ? "line " + std::to_string(line) + ": " : ""; }

// A word the vocabulary does not have: the program skipped validate_program.
Status unknown(const std::string& where, const std::string& what, const std::string& w) {
  return InvalidArgument(where + "\"" + w + "\" is not " + what +
                         " (the program was not validated; run validate_program first)");
}

Side side_of(const std::string& joint) {
  if (joint.rfind("left_", 0) == 0) return Side::kLeft;
  if (joint.rfind("right_", 0) == 0) return Side::kRight;
  return Side::kNone;
}

}  // namespace

std::optional<Occurrence> parse_occurrence(const std::string& w) {
  Occurrence o;
  if (w.empty()) return o;
  if (w == "all") {
    o.kind = OccurrenceKind::kAll;
    return o;
  }
  if (w == "playhead") {
    o.kind = OccurrenceKind::kPlayhead;
    return o;
  }
  bool digits = w.size() <= 4;
  for (char c : w) digits = digits && c >= '0' && c <= '9';
  if (!digits) return std::nullopt;
  o.kind = OccurrenceKind::kNth;
  o.nth = std::stoi(w);
  if (o.nth < 1 || o.nth > 1000) return std::nullopt;
  return o;
}

Expected<TypedTime> compile_time(const TimeExpr& t, int op_line) {
  const std::string where = at_line(t.line ? t.line : op_line) + time_fn_name(t.fn) + "(): ";
  TypedTime out;
  out.fn = t.fn;
  out.frame = t.frame;
  out.is_verb = t.is_verb;
  out.line = t.line;
  out.source = t;
  const auto occ = parse_occurrence(t.occurrence);
  if (!occ) return unknown(where + "occurrence=", "an occurrence", t.occurrence);
  out.occurrence = *occ;
  switch (t.fn) {
    case TimeFn::kAtFrame:
    case TimeFn::kCurrentFrame:
      return out;
    case TimeFn::kGlobalMoment: {
      const auto m = moment_of(t.moment);
      if (!m || !contains(global_moments(), t.moment)) return unknown(where, "a global moment", t.moment);
      out.moment = *m;
      return out;
    }
    default: {
      out.joint = canonical_joint(t.joint);
      if (out.joint < 0) return unknown(where, "a joint", t.joint);
      const auto m = moment_of(t.moment);
      if (!m || !contains(joint_moments(), t.moment)) return unknown(where, "a joint moment", t.moment);
      out.moment = *m;
      return out;
    }
  }
}

Expected<TypedOp> compile_op(const Op& op) {
  const std::string where = at_line(op.line) + op_name(op.kind) + "(): ";
  TypedOp out;
  out.kind = op.kind;
  out.line = op.line;
  out.source = op;
  const auto amount = amount_of(op.amount);
  if (!amount) return unknown(where + "amount ", "an amount", op.amount);
  out.amount = *amount;
  if (op.kind == OpKind::kChangeSpeed) {
    const auto speed = speed_of(op.speed);
    if (!speed) return unknown(where, "a speed", op.speed);
    out.speed = *speed;
  } else {
    out.joint = canonical_joint(op.joint);
    if (out.joint < 0) return unknown(where, "a joint", op.joint);
    out.side = side_of(op.joint);
    if (op.kind != OpKind::kFixJoint) {
      const auto dir = direction_of(op.direction);
      if (!dir) return unknown(where, "a direction", op.direction);
      out.direction = *dir;
    }
    if (op.kind == OpKind::kRelativeTranslate || op.kind == OpKind::kFixJoint) {
      if (const auto kind = target_kind_of(op.target)) {
        out.target_kind = *kind;
      } else {
        out.target_kind = TargetKind::kJoint;
        out.target = canonical_joint(op.target);
        if (out.target < 0) return unknown(where, op.kind == OpKind::kFixJoint ? "a location" : "a target", op.target);
      }
    }
  }
  auto time = compile_time(op.time, op.line);
  if (!time.ok()) return time.status();
  out.time = std::move(*time);
  if (op.end) {
    auto end = compile_time(*op.end, op.line);
    if (!end.ok()) return end.status();
    out.end = std::move(*end);
  }
  return out;
}

Expected<TypedProgram> compile_program(const Program& program) {
  TypedProgram out;
  out.source = program;
  out.ops.reserve(program.ops.size());
  for (const Op& op : program.ops) {
    auto typed = compile_op(op);
    if (!typed.ok()) return typed.status();
    out.ops.push_back(std::move(*typed));
  }
  return out;
}

}  // namespace meo::program
