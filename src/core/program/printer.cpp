#include "meo/core/program/printer.hpp"

namespace meo::program {
namespace {

std::string q(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  return out + "\"";
}

}  // namespace

std::string print_time(const TimeExpr& t) {
  const std::string verb = t.is_verb ? ", is_verb=True" : "";
  switch (t.fn) {
    case TimeFn::kAtFrame:
      return "at_frame(" + std::to_string(t.frame) + verb + ")";
    case TimeFn::kGlobalMoment:
      return "at_global_moment(" + q(t.moment) + verb + ")";
    case TimeFn::kCurrentFrame:
      return t.is_verb ? "get_current_frame(is_verb=True)" : "get_current_frame()";
    default: {
      std::string occ;
      if (!t.occurrence.empty()) {
        const bool number = t.occurrence.find_first_not_of("0123456789") == std::string::npos;
        occ = ", occurrence=" + (number ? t.occurrence : q(t.occurrence));
      }
      return std::string(time_fn_name(t.fn)) + "(" + q(t.joint) + ", " + q(t.moment) + verb + occ + ")";
    }
  }
}

std::string print_op(const Op& op) {
  const std::string amount = op.amount != "normal" ? ", amount=" + q(op.amount) : "";
  const std::string end = op.end ? ", " + print_time(*op.end) : "";
  std::string out = op_name(op.kind);
  out += "(";
  switch (op.kind) {
    case OpKind::kRotate:
    case OpKind::kTranslate:
      out += q(op.joint) + ", " + q(op.direction) + ", " + print_time(op.time) + amount;
      break;
    case OpKind::kRelativeTranslate:
      out += q(op.joint) + ", " + q(op.target) + ", " + q(op.direction) + ", " + print_time(op.time) + end + amount;
      break;
    case OpKind::kFixJoint:
      out += q(op.joint) + ", " + q(op.target) + ", " + print_time(op.time) + end;
      break;
    case OpKind::kChangeSpeed:
      out += q(op.speed) + ", " + print_time(op.time) + end + amount;
      break;
  }
  return out + ")";
}

std::string print_program(const Program& p) {
  std::string out = "def " + (p.function_name.empty() ? std::string("edit") : p.function_name) + "():\n";
  out += "    load_motion(" + q(p.load) + ")\n";
  for (const Op& op : p.ops) out += "    " + print_op(op) + "\n";
  out += "    save_motion(" + q(p.save) + ")\n";
  return out;
}

}  // namespace meo::program
