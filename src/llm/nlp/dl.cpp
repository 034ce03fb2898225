#include "dl.hpp"

#include <dlfcn.h>

#include <cstdlib>
#include <mutex>
#include <set>

#include "meo/core/log.hpp"

namespace meo::llm::nlp {

bool nlp_disabled() {
  const char* v = std::getenv("MEO_NLP");
  return v != nullptr && std::string(v) == "off";
}

void* open_library(std::initializer_list<const char*> names) {
  if (nlp_disabled()) return nullptr;
  for (const char* n : names) {
    if (void* h = dlopen(n, RTLD_NOW | RTLD_LOCAL)) return h;
  }
  return nullptr;
}

void say_missing(const std::string& what, const std::string& why) {
  static std::mutex mu;
  static std::set<std::string> said;
  std::lock_guard<std::mutex> lock(mu);
  if (!said.insert(what).second) return;
  log(LogLevel::kWarning,
      "notes reader: " + what + " is not available (" + why + "); the rule translator reads notes without it");
}

}  // namespace meo::llm::nlp
