// Checks a syntactically valid program against the vocabulary: joints, directions per operator and
// joint, targets, moments, amounts, load/save names. Messages are short, name the line and the bad
// value, and list the allowed values, so they can be fed back to an LLM as they are.
#pragma once

#include "meo/core/program/program.hpp"
#include "meo/core/status.hpp"

namespace meo::program {

Status validate_program(const Program& program);

}  // namespace meo::program

namespace meo::program {

// Maps common synonyms to vocabulary words before validation ("left_wrist" -> "left_hand",
// "out" -> "outward", "pelvis" -> "waist", ...). parse_program and program_from_json call it.
void normalize_program(Program* program);

}  // namespace meo::program
