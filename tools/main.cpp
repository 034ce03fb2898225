// meo: command-line front end. Each subcommand lives in its own cmd_*.cpp and has one row in the
// command table (tools/commands.cpp), which gives it its place in `meo help` and its --help.
#include <cstdio>
#include <cstring>
#include <string>

#include "commands.hpp"
#include "heap_pages.hpp"
#include "meo/core/io/file_output.hpp"
#include "meo/meo_common.h"

int main(int argc, char** argv) {
  using namespace meo::cli;
  // Ctrl-C or a kill during a write leaves no hidden temporary beside the target (docs/LIMITS.md).
  meo::install_temp_cleanup_on_signals();
  if (argc < 2) {
    print_command_list(stderr);
    return 2;
  }
  const std::string cmd = argv[1];
  if (cmd == "help" || cmd == "--help" || cmd == "-h") {
    if (argc < 3) {
      print_command_list(stdout);
      return 0;
    }
    const Command* c = find_command(argv[2]);
    if (c == nullptr) {
      std::fprintf(stderr, "meo: no command '%s'\n\n", argv[2]);
      print_command_list(stderr);
      return 2;
    }
    print_command_help(*c, stdout);
    return 0;
  }
  if (cmd == "--version" || cmd == "version") {
    std::printf("meo %s\n", MEO_VERSION_STRING);
    return 0;
  }
  if (const Command* c = find_command(cmd)) {
    keep_heap_on_huge_pages();
    return run_command(*c, argc - 2, argv + 2);
  }
  std::fprintf(stderr, "meo: unknown command '%s'\n\n", cmd.c_str());
  print_command_list(stderr);
  return 2;
}
