// Loads libmeo_diffusion.so (meo/diffusion/diffusion_module.hpp) for the host: libmeo or the CLI.
#include "meo/core/log.hpp"
#include "meo/core/module_loader.hpp"
#include "meo/diffusion/diffusion_module.hpp"
#include "meo_module_abi.h"

namespace meo::diffusion {
const char* diffusion_module_abi() { return MEO_DIFFUSION_MODULE_ABI; }

Expected<const DiffusionModule*> diffusion_module() {
  auto opened = open_module("libmeo_diffusion.so", "meo_diffusion_module_v1", MEO_DIFFUSION_MODULE_ABI);
  if (!opened.ok()) {
#ifndef MEO_DIFFUSION_MODULE_BUILT
    return Unsupported("the diffusion infill: this meo was built without libtorch (" + opened.status().message() + ")");
#else
    return Unsupported("the diffusion infill module: " + opened.status().message());
#endif
  }
  const auto* module = static_cast<const DiffusionModule*>(*opened);
  return module;
}

}  // namespace meo::diffusion
