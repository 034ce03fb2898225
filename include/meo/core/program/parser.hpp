// The strict Python-subset parser (docs/MEO_LANGUAGE.md, "What a program may contain"). Accepts exactly: a `def` whose
// body holds calls of the MEO functions, string/number/bool/list literals, keyword arguments, assignments to plain
// names (whose value may be used later as an argument), `pass`, docstrings and comments. Code fences and
// prose around the `def` are skipped. Everything else (imports, attribute access, loops, operators,
// unknown functions) is rejected with "line N: ..." naming what was found and what was expected.
// Parsing never touches the file system, the network or the host: the program is data.
#pragma once

#include <string>

#include "meo/core/program/program.hpp"
#include "meo/core/status.hpp"

namespace meo::program {

struct ParseLimits {
  size_t max_bytes = 0;  // whole text; 0: the process-wide program_bytes limit (meo/core/limits.hpp)
  int max_depth = 8;     // nesting of calls and lists
  int max_statements = 512;
};

// Parses and validates (validator.hpp). Errors are kParseError (syntax) or kInvalidArgument (names).
Expected<Program> parse_program(const std::string& text, const ParseLimits& limits = {});

// Syntax only: the IR as written, without checking names against the vocabulary.
Expected<Program> parse_program_syntax(const std::string& text, const ParseLimits& limits = {});

// The program text inside a reply: the first fenced block containing `def`, else the text itself.
std::string extract_program_text(const std::string& reply);

}  // namespace meo::program
