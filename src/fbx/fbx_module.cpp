// The entry point of libmeo_fbx.so (meo/core/io/fbx_module.hpp): the Assimp FBX reader behind a
// table of functions, so that only this module links Assimp (docs/FORMATS.md, "FBX").
#include "meo/core/io/fbx_module.hpp"

#include "meo/fbx/assimp_reader.hpp"
#include "meo_module_abi.h"

namespace meo::fbx {
namespace {

// The module links the process's one core (libmeo.so): its limits and log sink are the host's.
const FbxModule kModule = {MEO_FBX_MODULE_ABI, read_fbx_with_assimp, list_fbx_animations_with_assimp};

}  // namespace
}  // namespace meo::fbx

extern "C" __attribute__((visibility("default"))) const meo::fbx::FbxModule* meo_fbx_module_v1(void) {
  return &meo::fbx::kModule;
}
