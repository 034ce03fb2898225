// A CLI module: a command (or a few) of `meo` that links what the rest of the program must not load
// at start-up (cairo, cpp-httplib and OpenSSL, libedit), in its own shared object beside libmeo
// (docs/ARCHITECTURE.md, "The command line"). The program opens it when one of its commands runs.
#pragma once

#include "meo/core/status.hpp"

namespace meo::cli {

// The table a CLI module's entry point, meo_cli_module_v1(), returns. `abi` comes first, as in
// every meo module (meo/core/module_loader.hpp): the program refuses a module of another build.
struct CliModule {
  const char* abi;
  // Runs `command` ("render", "view", ...) with the arguments after its name; 2 for a command this
  // module does not have.
  int (*run)(const char* command, int argc, char** argv);
};

// Opens a CLI module ("libmeo_cli_render.so") as its commands do: for `meo doctor`.
Status open_cli_module(const char* file);

}  // namespace meo::cli
