// The JSON form of a program (the IR for the C ABI and tools):
//   {"format":"meo-program","version":1,"load":"motion_0","save":"motion_1",
//    "ops":[{"op":"rotate","joint":"right_knee","direction":"flex","amount":"normal",
//            "time":{"fn":"when_joint","joint":"waist","moment":"highest","is_verb":false}}]}
// Interval ops use "start" and optional "end" instead of "time"; fix_joint uses "location",
// relative_translate "target", change_speed "speed". Reading validates like the Python parser.
#pragma once

#include <string>

#include "meo/core/program/program.hpp"
#include "meo/core/status.hpp"

namespace meo::program {

std::string program_to_json(const Program& program, int indent = 2);
Expected<Program> program_from_json(const std::string& text);

// Parses either form: text starting with '{' is JSON, anything else Python.
Expected<Program> parse_any(const std::string& text);

}  // namespace meo::program
