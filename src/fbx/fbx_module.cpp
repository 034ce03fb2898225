// The entry point of libmeo_fbx.so (meo/core/io/fbx_module.hpp): the Assimp FBX reader behind a
// table of functions, so that only this module links Assimp (docs/FORMATS.md, "FBX").
#include "meo/core/io/fbx_module.hpp"

#include "meo/fbx/assimp_reader.hpp"

namespace meo::fbx {
namespace {

void forward_log(void (*forward)(LogLevel, const std::string&)) {
  if (forward == nullptr) {
    set_log_sink({});
    return;
  }
  set_log_sink([forward](LogLevel level, const std::string& m) { forward(level, m); });
}

// The module has its own copy of the core: the host's limits apply to this call.
Status adopt(const Limits& host) { return set_limits(host); }

Expected<Motion> module_read(const std::string& path, const MotionReadOptions& options, const Limits& host) {
  if (Status st = adopt(host); !st.ok()) return st;
  return read_fbx_with_assimp(path, options);
}

Expected<std::vector<std::string>> module_list(const std::string& path, const Limits& host) {
  if (Status st = adopt(host); !st.ok()) return st;
  return list_fbx_animations_with_assimp(path);
}

const FbxModule kModule = {MEO_FBX_MODULE_ABI, forward_log, module_read, module_list};

}  // namespace
}  // namespace meo::fbx

extern "C" __attribute__((visibility("default"))) const meo::fbx::FbxModule* meo_fbx_module_v1(void) {
  return &meo::fbx::kModule;
}
