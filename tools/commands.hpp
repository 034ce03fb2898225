// The meo command table: one entry per subcommand (its name, a one-line summary for `meo help`,
// its usage and options for `meo help NAME` / `meo NAME --help`, and the function that runs it).
// Adding a command is one row in command_table() (tools/commands.cpp); main.cpp dispatches through the
// table (docs/ARCHITECTURE.md, "The command line").
#pragma once

#include <cstdio>
#include <string>
#include <vector>

namespace meo::cli {

struct Command {
  const char* name;
  const char* summary;                // one line, no trailing newline
  const char* usage;                  // "usage: meo NAME ..." and the options, ending in a newline
  int (*run)(int argc, char** argv);  // argv after the command name
  // Optional: more help printed after `usage` (lists computed at run time, e.g. query's joints).
  void (*more_help)(FILE* out) = nullptr;
};

// Every command, in the order `meo help` lists them.
const std::vector<Command>& commands();

// The command called `name`, or nullptr.
const Command* find_command(const std::string& name);

// `meo help`: the version, every command with its summary, and the options most commands share.
void print_command_list(FILE* out);

// A command's usage and options.
void print_command_help(const Command& command, FILE* out);

// True when the arguments ask for help: any of them is --help or -h.
bool wants_help(int argc, char** argv);

// Prints `name`'s usage to stderr and returns 2: for a command whose arguments do not fit.
int usage_error(const char* name);

// Runs `command` with the table's help handling: --help/-h print its help (exit 0); an option
// parse_args refuses prints the error and the usage to stderr (the command returns 2).
int run_command(const Command& command, int argc, char** argv);

}  // namespace meo::cli
