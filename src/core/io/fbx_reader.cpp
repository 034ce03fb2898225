// read_fbx_file (meo/core/io/fbx_reader.hpp): opens the FBX module libmeo_fbx.so (Assimp) on first
// use and calls it with this process's limits (docs/FORMATS.md, "FBX"; docs/ARCHITECTURE.md, "Modules").
#include "meo/core/io/fbx_reader.hpp"

#include "meo/core/io/fbx_module.hpp"
#include "meo/core/module_loader.hpp"
#include "meo_module_abi.h"

namespace meo {
namespace fbx {
Expected<const FbxModule*> fbx_module() {
  auto opened = open_module("libmeo_fbx.so", "meo_fbx_module_v1", MEO_FBX_MODULE_ABI);
  if (!opened.ok()) {
#ifndef MEO_FBX_MODULE_BUILT
    return Unsupported("FBX reading: this meo was built without Assimp (MEO_WITH_ASSIMP; " + opened.status().message() +
                       ")");
#else
    return Unsupported("FBX reading needs the module " + opened.status().message());
#endif
  }
  const auto* module = static_cast<const FbxModule*>(*opened);
  return module;
}

}  // namespace fbx

Expected<Motion> read_fbx_file(const std::string& path, const MotionReadOptions& options) {
  auto module = fbx::fbx_module();
  if (!module.ok()) return Status(module.status().code(), path + ": " + module.status().message());
  return (*module)->read(path, options);
}

Expected<std::vector<std::string>> list_fbx_animations(const std::string& path) {
  auto module = fbx::fbx_module();
  if (!module.ok()) return Status(module.status().code(), path + ": " + module.status().message());
  return (*module)->list_animations(path);
}

}  // namespace meo
