#include "tokenizer.hpp"

#include <cctype>

namespace meo::program::detail {
namespace {

std::string at_line(int line) { return "line " + std::to_string(line) + ": "; }

bool name_start(char c) { return std::isalpha(static_cast<unsigned char>(c)) || c == '_'; }
bool name_char(char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; }

// Where the number starting at text[i] ends: digits, letters, '.', '_' and a sign after an exponent.
size_t number_end(const std::string& text, size_t i) {
  const size_t n = text.size();
  size_t j = i;
  while (j < n && (std::isalnum(static_cast<unsigned char>(text[j])) || text[j] == '.' || text[j] == '_' ||
                   ((text[j] == '+' || text[j] == '-') && (text[j - 1] == 'e' || text[j - 1] == 'E')))) {
    ++j;
  }
  return j;
}

// The string literal starting at text[*i] (its quote): triple-quoted strings (docstrings) and
// plain strings; escapes are kept minimal. Moves *i past it and *line over its line breaks.
Status read_string(const std::string& text, size_t* i, int* line, std::vector<Token>* out) {
  const size_t n = text.size();
  const char c = text[*i];
  const bool triple = *i + 2 < n && text[*i + 1] == c && text[*i + 2] == c;
  const int start_line = *line;
  std::string value;
  size_t j = *i + (triple ? 3 : 1);
  bool closed = false;
  while (j < n) {
    if (triple && j + 2 < n && text[j] == c && text[j + 1] == c && text[j + 2] == c) {
      j += 3;
      closed = true;
      break;
    }
    if (!triple && text[j] == c) {
      ++j;
      closed = true;
      break;
    }
    if (text[j] == '\n') {
      if (!triple) break;
      ++*line;
    }
    if (text[j] == '\\' && j + 1 < n) {
      value += text[j + 1];
      j += 2;
      continue;
    }
    value += text[j++];
  }
  if (!closed) return ParseError(at_line(start_line) + "unterminated string literal");
  out->push_back(Token{Tok::kString, value, start_line});
  *i = j;
  return Status::Ok();
}

// The punctuation at text[i]: one of the two-character operators, else the one character.
std::string punct_at(const std::string& text, size_t i) {
  static const std::string two[] = {"==", "!=", "<=", ">=", "->", "**", "//", "+=", "-=", "*=", ":="};
  std::string p(1, text[i]);
  if (i + 1 < text.size()) {
    const std::string pair = text.substr(i, 2);
    for (const auto& t : two) {
      if (pair == t) p = pair;
    }
  }
  return p;
}

}  // namespace

Expected<std::vector<Token>> tokenize(const std::string& text, int first_line) {
  std::vector<Token> out;
  int line = first_line;
  int depth = 0;
  size_t i = 0;
  const size_t n = text.size();
  auto push = [&](Tok k, std::string t) { out.push_back(Token{k, std::move(t), line}); };
  while (i < n) {
    const char c = text[i];
    if (c == '\n') {
      if (depth == 0 && (out.empty() || out.back().kind != Tok::kNewline)) push(Tok::kNewline, "\n");
      ++line;
      ++i;
    } else if (c == ' ' || c == '\t' || c == '\r') {
      ++i;
    } else if (c == '\\' && i + 1 < n && text[i + 1] == '\n') {
      i += 2;
      ++line;
    } else if (c == '#') {
      while (i < n && text[i] != '\n') ++i;
    } else if (name_start(c)) {
      size_t j = i;
      while (j < n && name_char(text[j])) ++j;
      push(Tok::kName, text.substr(i, j - i));
      i = j;
    } else if (std::isdigit(static_cast<unsigned char>(c)) ||
               (c == '.' && i + 1 < n && std::isdigit(static_cast<unsigned char>(text[i + 1])))) {
      const size_t j = number_end(text, i);
      push(Tok::kNumber, text.substr(i, j - i));
      i = j;
    } else if (c == '"' || c == '\'') {
      if (Status st = read_string(text, &i, &line, &out); !st.ok()) return st;
    } else {
      const std::string p = punct_at(text, i);
      if (p == "(" || p == "[" || p == "{") ++depth;
      if (p == ")" || p == "]" || p == "}") depth = depth > 0 ? depth - 1 : 0;
      if (static_cast<unsigned char>(c) < 32 || static_cast<unsigned char>(c) >= 127) {
        return ParseError(at_line(line) + "unexpected character (byte " +
                          std::to_string(static_cast<unsigned char>(c)) + ") outside a string");
      }
      push(Tok::kPunct, p);
      i += p.size();
    }
  }
  if (out.empty() || out.back().kind != Tok::kNewline) push(Tok::kNewline, "\n");
  push(Tok::kEnd, "");
  return out;
}

}  // namespace meo::program::detail
