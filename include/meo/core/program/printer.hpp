// Prints a program back as canonical Python: 4-space indent, double quotes, keyword `amount=` only when
// not "normal", `is_verb=True` only when set. parse_program(print_program(p)) == p.
#pragma once

#include <string>

#include "meo/core/program/program.hpp"

namespace meo::program {

std::string print_program(const Program& program);
std::string print_time(const TimeExpr& time);
std::string print_op(const Op& op);  // one call, without indentation

}  // namespace meo::program
