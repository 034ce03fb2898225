#include "line_reader.hpp"

#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <iostream>

#ifdef MEO_HAVE_LIBEDIT
#include <editline/readline.h>
#endif

namespace meo::cli {

LineReader::LineReader() {
#ifdef MEO_HAVE_LIBEDIT
  if (isatty(STDIN_FILENO) == 0) return;
  editing_ = true;
  using_history();
  stifle_history(kHistoryLines);
  if (const char* env = std::getenv("MEO_HISTORY")) {
    history_path_ = env;
  } else if (const char* home = std::getenv("HOME"); home != nullptr && *home != '\0') {
    history_path_ = std::string(home) + "/.meo_history";
  }
  if (!history_path_.empty()) read_history(history_path_.c_str());  // a missing file is a new history
#endif
}

LineReader::~LineReader() = default;

bool LineReader::read(const char* prompt, std::string* line) {
#ifdef MEO_HAVE_LIBEDIT
  if (editing_) {
    char* text = readline(prompt);
    if (text == nullptr) return false;
    *line = text;
    std::free(text);
    if (line->find_first_not_of(" \t") != std::string::npos) {
      add_history(line->c_str());
      // Written after every line, so a session that ends abruptly keeps its history.
      if (!history_path_.empty() && write_history(history_path_.c_str()) != 0) {
        std::fprintf(stderr, "meo: cannot write the history file %s (set MEO_HISTORY= to keep none)\n",
                     history_path_.c_str());
        history_path_.clear();
      }
    }
    return true;
  }
#endif
  std::fputs(prompt, stdout);
  std::fflush(stdout);
  return static_cast<bool>(std::getline(std::cin, *line));
}

}  // namespace meo::cli
