#include "self_location.hpp"

#include <dlfcn.h>
#include <limits.h>
#include <stdlib.h>

#include <string>

namespace meo::capi {
namespace {

std::string find_library_dir() {
  Dl_info info{};
  // Any function of this library names the file it was loaded from: take this one's address.
  if (dladdr(reinterpret_cast<void*>(&find_library_dir), &info) == 0 || info.dli_fname == nullptr ||
      *info.dli_fname == '\0') {
    return "";
  }
  char resolved[PATH_MAX];
  std::string file = realpath(info.dli_fname, resolved) != nullptr ? resolved : info.dli_fname;
  const auto slash = file.rfind('/');
  if (slash == std::string::npos) return "";
  return slash == 0 ? "/" : file.substr(0, slash);
}

}  // namespace

std::string library_dir() {
  static const std::string dir = find_library_dir();
  return dir;
}

}  // namespace meo::capi
