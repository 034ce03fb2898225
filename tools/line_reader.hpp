// Reading meo chat's input lines: with line editing and a history file (libedit) when stdin is a
// terminal, plain line reading otherwise (pipes, files, tests). docs/CLI.md, "Inside `meo chat` and `meo doctor`".
#pragma once

#include <string>

namespace meo::cli {

class LineReader {
 public:
  // The history file: $MEO_HISTORY when set (empty: no file), else ~/.meo_history. It keeps the
  // last kHistoryLines lines. Only used on a terminal.
  static constexpr int kHistoryLines = 1000;
  LineReader();
  ~LineReader();
  LineReader(const LineReader&) = delete;
  LineReader& operator=(const LineReader&) = delete;

  // Prints `prompt` and reads one line without its newline; false at the end of input.
  bool read(const char* prompt, std::string* line);

  // True when lines are edited with libedit (stdin is a terminal and meo was built with it).
  bool editing() const { return editing_; }
  const std::string& history_path() const { return history_path_; }

 private:
  bool editing_ = false;
  std::string history_path_;
};

}  // namespace meo::cli
