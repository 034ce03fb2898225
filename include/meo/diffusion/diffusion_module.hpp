// The diffusion infill as a module (docs/ARCHITECTURE.md, "Modules"): libmeo_diffusion.so links
// libtorch and exports meo_diffusion_module_v1(), the table below; libmeo.so and the CLI load it
// on first use (meo/core/module_loader.hpp), so they never link libtorch themselves. Both sides are
// built from the same sources: the table passes C++ types, and its ABI string (the interface
// version, meo's version and a hash of the headers whose types cross, computed by CMake) must
// match exactly, so a module from another build is refused with a message rather than run.
#pragma once

#include <memory>
#include <string>

#include "meo/core/engine/constraints.hpp"
#include "meo/core/log.hpp"
#include "meo/core/status.hpp"

namespace meo::diffusion {

struct DiffusionModel;  // meo/diffusion/diffusion_infiller.hpp, complete inside the module only
using ModelPtr = std::shared_ptr<const DiffusionModel>;

// The model files held in memory (meo_model_load_memory).
struct ModelBuffers {
  const void* root_weights = nullptr;
  size_t root_size = 0;
  std::string root_json;
  const void* body_weights = nullptr;
  size_t body_size = 0;
  std::string body_json;
};

struct DiffusionModule {
  const char* abi;  // first member: open_module() checks it
  // A fresh load each call; errors as load_model() in diffusion_infiller.hpp. Loads are serialised.
  Expected<ModelPtr> (*load_model)(const std::string& dir);
  Expected<ModelPtr> (*load_model_memory)(const ModelBuffers& buffers);
  // load_model once per folder per process; a failed load is not kept (a later call tries again).
  Expected<ModelPtr> (*shared_model)(const std::string& dir);
  // $MEO_MODEL_DIR, then the installed share/meo/models, then the source tree's models/.
  std::string (*default_model_dir)();
  // The diffusion infill on `model`; `steps` 0 for the default. The infiller holds a reference.
  Expected<std::shared_ptr<Infiller>> (*make_infiller)(ModelPtr model, int steps);
  // JSON: folder, fps, frames, training steps, feature width.
  std::string (*describe)(const DiffusionModel& model);
  // The residual in-betweener (meo/diffusion/residual_infiller.hpp) on the model in `dir` (empty:
  // the first model folder holding inbetween.json), loaded once per folder per process.
  Expected<std::shared_ptr<Infiller>> (*make_residual_infiller)(const std::string& dir);
};

// The ABI string this build expects (MEO_DIFFUSION_MODULE_ABI from CMake).
const char* diffusion_module_abi();

// Loads libmeo_diffusion.so on first use (thread-safe); kUnsupported names what is missing.
Expected<const DiffusionModule*> diffusion_module();

}  // namespace meo::diffusion

extern "C" const meo::diffusion::DiffusionModule* meo_diffusion_module_v1(void);
