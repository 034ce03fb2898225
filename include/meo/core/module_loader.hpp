// Optional parts of meo that live in their own shared objects and are loaded on first use
// (docs/ARCHITECTURE.md, "Modules"): libmeo_diffusion.so (libtorch) and libmeo_llm.so (libcurl),
// so that libmeo.so and the CLI load without them. A module exports one versioned C entry point
// returning a table whose first member is its ABI string; a module whose string differs from the
// one this build expects (another version, another build of the interfaces) is refused.
#pragma once

#include <string>
#include <vector>

#include "meo/core/status.hpp"

namespace meo {

// The folder searched first for modules (libmeo sets the folder it was loaded from; the CLI the
// library folder beside its bin/). Thread-safe; an empty string clears it.
void set_module_dir(const std::string& dir);

// Where modules are looked for, in order: $MEO_MODULE_DIR alone when it is set; else the folder
// set_module_dir() gave, the folder of the binary holding this code and, for an executable, its
// ../lib.
std::vector<std::string> module_search_dirs();

// The folder of the binary holding the core (libmeo.so, beside the modules; the
// program itself where the core is linked statically), resolved through symbolic links; "" when the
// system cannot say. Installed data is found relative to it, so a moved prefix still works.
std::string core_library_dir();

// Opens `file` (e.g. "libmeo_diffusion.so") from the first search folder holding it, resolves the
// C function `entry` (no arguments, returns the table) and checks the table's ABI string against
// `abi`. Loaded modules stay loaded; a failure is not cached (a later call tries again).
// kUnsupported names the folders searched, the file, or the two ABI strings. `bind_now` resolves
// every symbol at open (RTLD_NOW), so that a module missing one is refused here, not killed later:
// the CLI modules use it, whose symbols come from the program (docs/ARCHITECTURE.md, "The command
// line").
Expected<const void*> open_module(const std::string& file, const std::string& entry, const std::string& abi,
                                  bool bind_now = false);

}  // namespace meo
