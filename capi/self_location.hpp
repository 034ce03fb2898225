// Where libmeo.so itself was loaded from, so that what ships beside it (the model under
// <prefix>/share/meo/models, modules beside the library) is found from a moved or relocated
// install without configuration (docs/ARCHITECTURE.md, "Modules"; docs/INSTALL.md, "Installing the build").
#pragma once

#include <string>

namespace meo::capi {

// The directory holding the loaded libmeo.so (symlinks resolved, no trailing slash), found with
// dladdr on a function of the library; empty when it cannot be found. Computed once per process.
std::string library_dir();

}  // namespace meo::capi
