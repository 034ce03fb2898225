#include "meo/core/module_loader.hpp"

#include <dlfcn.h>
#include <unistd.h>

#include <cstdlib>
#include <cstring>
#include <map>
#include <mutex>

namespace meo {
namespace {

std::mutex& mutex() {
  static std::mutex m;
  return m;
}
std::string& explicit_dir() {
  static std::string d;
  return d;
}

std::string parent_of(const std::string& path) {
  const auto slash = path.rfind('/');
  return slash == std::string::npos ? std::string(".") : path.substr(0, slash);
}

bool is_file(const std::string& path) { return ::access(path.c_str(), R_OK) == 0; }

}  // namespace

void set_module_dir(const std::string& dir) {
  std::lock_guard<std::mutex> lock(mutex());
  explicit_dir() = dir;
}

std::vector<std::string> module_search_dirs() {
  if (const char* env = std::getenv("MEO_MODULE_DIR"); env && *env) return {env};
  std::vector<std::string> dirs;
  {
    std::lock_guard<std::mutex> lock(mutex());
    if (!explicit_dir().empty()) dirs.push_back(explicit_dir());
  }
  Dl_info info{};
  if (dladdr(reinterpret_cast<void*>(&module_search_dirs), &info) != 0 && info.dli_fname != nullptr) {
    std::string image = info.dli_fname;
    char exe[4096];
    const ssize_t n = ::readlink("/proc/self/exe", exe, sizeof exe - 1);
    const std::string self = n > 0 ? std::string(exe, static_cast<size_t>(n)) : std::string();
    // For the main program dladdr gives argv[0]; /proc/self/exe is its real path.
    char* real = ::realpath(image.c_str(), nullptr);
    const bool executable = image.find('/') == std::string::npos || (real != nullptr && self == real);
    if (real != nullptr) image = real;
    std::free(real);
    if (executable && !self.empty()) image = self;
    const std::string dir = parent_of(image);
    if (dirs.empty() || dirs.front() != dir) dirs.push_back(dir);
    if (executable) dirs.push_back(dir + "/../lib");
  }
  return dirs;
}

std::string core_library_dir() {
  Dl_info info{};
  if (dladdr(reinterpret_cast<void*>(&core_library_dir), &info) == 0 || info.dli_fname == nullptr) return "";
  char* real = ::realpath(info.dli_fname, nullptr);
  if (real == nullptr) return "";
  const std::string dir = parent_of(real);
  std::free(real);
  return dir;
}

Expected<const void*> open_module(const std::string& file, const std::string& entry, const std::string& abi,
                                  bool bind_now) {
  static std::mutex open_mutex;
  static std::map<std::string, const void*> opened;
  std::lock_guard<std::mutex> lock(open_mutex);
  if (auto it = opened.find(file); it != opened.end()) return it->second;
  const auto dirs = module_search_dirs();
  std::string searched;
  for (const auto& dir : dirs) {
    const std::string path = dir + "/" + file;
    searched += (searched.empty() ? "" : ", ") + dir;
    if (!is_file(path)) continue;
    dlerror();
    // Lazy by default: libtorch has ~10^5 symbols a host never calls.
    void* handle = dlopen(path.c_str(), (bind_now ? RTLD_NOW : RTLD_LAZY) | RTLD_LOCAL);
    if (handle == nullptr) {
      const char* why = dlerror();
      return Unsupported(path + ": cannot be loaded (" + std::string(why ? why : "unknown error") + ")");
    }
    using EntryFn = const void* (*)();
    auto fn = reinterpret_cast<EntryFn>(dlsym(handle, entry.c_str()));
    if (fn == nullptr) {
      dlclose(handle);
      return Unsupported(path + ": not a meo module (no entry point " + entry + ")");
    }
    const void* table = fn();
    const char* got = table ? *static_cast<const char* const*>(table) : nullptr;
    if (got == nullptr || abi != got) {
      const std::string have = got ? got : "(none)";
      dlclose(handle);
      return Unsupported(path + ": a stale or foreign module (its ABI is \"" + have + "\", this meo needs \"" + abi +
                         "\"); rebuild or reinstall it with this libmeo");
    }
    opened.emplace(file, table);  // never unloaded: objects made by the module outlive any call
    return table;
  }
  return Unsupported(file + ": not found (searched " + searched + ")");
}

}  // namespace meo
