// Assimp's assertions as errors (docs/LIMITS.md, "FBX files"). Debian's Assimp is built with them on
// (ASSIMP_BUILD_DEBUG): a failed ai_assert calls Assimp::aiAssertViolation, whose handler prints a
// line and aborts, which would end the host's process on a damaged file the pre-scan lets through.
// The library calls that function through its PLT, so the first definition in the lookup order is
// the one that runs: this one, in the module (or program) that loads Assimp. It throws instead, and
// Assimp's importer catches the exception and fails the read with its message.
#include <stdexcept>
#include <string>

namespace Assimp {

__attribute__((visibility("default"), noreturn)) void aiAssertViolation(const char* expression, const char* file,
                                                                        int line) {
  std::string where = file != nullptr ? file : "?";
  const size_t slash = where.find_last_of('/');
  if (slash != std::string::npos) where = where.substr(slash + 1);
  throw std::runtime_error("an internal check of Assimp failed (" + std::string(expression ? expression : "?") +
                           " in " + where + ":" + std::to_string(line) + ")");
}

}  // namespace Assimp
