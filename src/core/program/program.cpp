#include "meo/core/program/program.hpp"

#include <cctype>

namespace meo::program {

const char* op_name(OpKind kind) {
  switch (kind) {
    case OpKind::kRotate:
      return "do_rotate";
    case OpKind::kTranslate:
      return "do_translate";
    case OpKind::kRelativeTranslate:
      return "do_relative_translate";
    case OpKind::kFixJoint:
      return "do_fix_joint";
    case OpKind::kChangeSpeed:
      return "do_change_speed";
  }
  return "?";
}

const char* time_fn_name(TimeFn fn) {
  switch (fn) {
    case TimeFn::kAtFrame:
      return "at_frame";
    case TimeFn::kGlobalMoment:
      return "at_global_moment";
    case TimeFn::kWhenJoint:
      return "when_joint";
    case TimeFn::kAsJoint:
      return "as_joint";
    case TimeFn::kBeforeJoint:
      return "before_joint";
    case TimeFn::kAfterJoint:
      return "after_joint";
    case TimeFn::kCurrentFrame:
      return "get_current_frame";
  }
  return "?";
}

bool is_interval_op(OpKind kind) {
  return kind == OpKind::kRelativeTranslate || kind == OpKind::kFixJoint || kind == OpKind::kChangeSpeed;
}

std::optional<int> motion_index(const std::string& name) {
  const std::string prefix = "motion_";
  if (name.size() <= prefix.size() || name.compare(0, prefix.size(), prefix) != 0) return std::nullopt;
  if (name.size() - prefix.size() > 6) return std::nullopt;
  int value = 0;
  for (size_t i = prefix.size(); i < name.size(); ++i) {
    if (!std::isdigit(static_cast<unsigned char>(name[i]))) return std::nullopt;
    value = value * 10 + (name[i] - '0');
  }
  return value;
}

}  // namespace meo::program
