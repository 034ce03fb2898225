// Tokens of the Python subset. Private to src/core/program.
#pragma once

#include <string>
#include <vector>

#include "meo/core/status.hpp"

namespace meo::program::detail {

enum class Tok { kName, kNumber, kString, kPunct, kNewline, kEnd };

struct Token {
  Tok kind = Tok::kEnd;
  std::string text;  // names, punctuation, string contents (unescaped), number spelling
  int line = 0;
};

// Newlines inside (), [] are dropped (Python's implicit line joining); comments are skipped.
Expected<std::vector<Token>> tokenize(const std::string& text, int first_line);

}  // namespace meo::program::detail
