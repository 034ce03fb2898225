// Where libmeo.so itself was loaded from (dladdr on one of its own symbols): the folder its modules
// are loaded from and the root of a moved installation (docs/ARCHITECTURE.md, "Modules").
#pragma once

#include <string>

namespace meo::capi {

// The folder holding the loaded libmeo.so, without a trailing slash ("" if it cannot be found).
std::string library_dir();

}  // namespace meo::capi
