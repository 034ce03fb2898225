// The entry point of libmeo_diffusion.so (meo/diffusion/diffusion_module.hpp): the diffusion
// model and infill behind a table of functions, so that only this module links libtorch.
#include "meo/diffusion/diffusion_module.hpp"

#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <mutex>
#include <nlohmann/json.hpp>

#include "meo/diffusion/diffusion_infiller.hpp"
#include "meo/diffusion/residual_infiller.hpp"
#include "meo_module_abi.h"

namespace meo::diffusion {
namespace {
namespace fs = std::filesystem;

// Model loads seed torch's global generator (the networks' initialisation): one at a time.
std::mutex& load_mutex() {
  static std::mutex m;
  return m;
}

template <typename F>
Expected<ModelPtr> guarded_load(const std::string& what, F&& f) {
  try {
    std::lock_guard<std::mutex> lock(load_mutex());
    return f();
  } catch (const std::exception& e) {
    return Status(StatusCode::kInternal, what + ": " + std::string(e.what()).substr(0, 300));
  }
}

Expected<ModelPtr> module_load_model(const std::string& dir) {
  return guarded_load(dir, [&] { return load_model(dir); });
}

// The buffers are written to a private temporary folder (mode 0700), loaded with the folder
// loader, so both paths check the same things, and the folder is removed.
Expected<ModelPtr> module_load_model_memory(const ModelBuffers& b) {
  if (b.root_weights == nullptr || b.body_weights == nullptr || b.root_size == 0 || b.body_size == 0) {
    return InvalidArgument("model weights: root and body buffers must not be empty");
  }
  std::string pattern = (fs::temp_directory_path() / "meo-model-XXXXXX").string();
  if (mkdtemp(pattern.data()) == nullptr) return IoError(pattern + ": cannot create a temporary folder");
  const fs::path dir = pattern;
  auto write = [&](const char* name, const void* data, size_t size) {
    std::ofstream out(dir / name, std::ios::binary);
    out.write(static_cast<const char*>(data), static_cast<std::streamsize>(size));
    return static_cast<bool>(out);
  };
  Expected<ModelPtr> result = IoError(dir.string() + ": cannot write the model files");
  if (write("root.pt", b.root_weights, b.root_size) && write("body.pt", b.body_weights, b.body_size) &&
      write("root.json", b.root_json.data(), b.root_json.size()) &&
      write("body.json", b.body_json.data(), b.body_json.size())) {
    result = guarded_load("model from memory", [&] { return load_model(dir.string()); });
  }
  std::error_code ignored;
  fs::remove_all(dir, ignored);
  if (!result.ok()) {
    // Name the buffer rather than the temporary file that no longer exists.
    std::string m = result.status().message();
    const std::string prefix = dir.string() + "/";
    for (size_t at; (at = m.find(prefix)) != std::string::npos;) m.replace(at, prefix.size(), "(memory) ");
    return Status(result.status().code(), m);
  }
  return result;
}

Expected<ModelPtr> module_shared_model(const std::string& dir_in) {
  static std::mutex mutex;
  static std::map<std::string, ModelPtr> loaded;
  const std::string dir = dir_in.empty() ? default_model_dir(library_dir_for_models()) : dir_in;
  {
    std::lock_guard<std::mutex> lock(mutex);
    if (auto it = loaded.find(dir); it != loaded.end()) return it->second;
  }
  auto m = module_load_model(dir);
  if (!m.ok()) return m;
  std::lock_guard<std::mutex> lock(mutex);
  const auto [it, first] = loaded.emplace(dir, *m);  // a racing load of the same folder keeps the first
  // Say once which folder the default lookup chose (docs/INSTALL.md, "Installing the build"); the
  // module shares the host's core, so this reaches the host's log sink.
  if (first && dir_in.empty()) log(LogLevel::kInfo, "diffusion model: " + dir);
  return it->second;
}

Expected<std::shared_ptr<Infiller>> module_make_infiller(ModelPtr model, int steps) {
  if (!model) return InvalidArgument("diffusion infill: no model");
  DiffusionOptions options;
  if (steps > 0) options.steps = steps;
  return std::shared_ptr<Infiller>(std::make_shared<DiffusionInfiller>(std::move(model), options));
}

std::string module_describe(const DiffusionModel& m) {
  return nlohmann::json{{"format", "meo-model-info"},
                        {"dir", m.dir},
                        {"fps", m.fps},
                        {"frames", m.frames},
                        {"root_training_steps", m.root_steps},
                        {"body_training_steps", m.body_steps},
                        {"features", m.mean.size()},
                        {"limb_masks", m.limb_masks}}
      .dump(2);
}

std::string module_default_model_dir() { return default_model_dir(library_dir_for_models()); }

Expected<std::shared_ptr<Infiller>> module_make_residual_infiller(const std::string& dir) {
  try {
    std::lock_guard<std::mutex> lock(load_mutex());
    auto model = shared_residual_model(dir);
    if (!model.ok()) return model.status();
    return std::shared_ptr<Infiller>(std::make_shared<ResidualInfiller>(*model));
  } catch (const std::exception& e) {
    return Status(StatusCode::kInternal, "residual in-betweener: " + std::string(e.what()).substr(0, 300));
  }
}

const DiffusionModule kModule = {
    MEO_DIFFUSION_MODULE_ABI, module_load_model,    module_load_model_memory, module_shared_model,
    module_default_model_dir, module_make_infiller, module_describe,          module_make_residual_infiller};

}  // namespace
}  // namespace meo::diffusion

extern "C" __attribute__((visibility("default"))) const meo::diffusion::DiffusionModule* meo_diffusion_module_v1(void) {
  return &meo::diffusion::kModule;
}
