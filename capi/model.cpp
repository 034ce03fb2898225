// C shims for the model and translator handles (meo_model.h).
#include <cmath>
#include <cstddef>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <mutex>
#include <utility>

#include "capi_internal.hpp"
#include "meo/core/log.hpp"
#include "meo/core/module_loader.hpp"
#include "meo/llm/llm_module.hpp"
#include "self_location.hpp"

namespace meo::capi {

// Modules are loaded from the folder libmeo.so was loaded from (docs/ARCHITECTURE.md, "Modules").
void point_modules_at_library() {
  static std::once_flag once;
  std::call_once(once, [] { set_module_dir(library_dir()); });
}

std::string default_model_dir() {
  if (const char* env = std::getenv("MEO_MODEL_DIR"); env && *env) return env;
  const std::string lib = library_dir();
  if (!lib.empty()) {
    const std::filesystem::path installed = std::filesystem::path(lib) / MEO_LIB_TO_MODEL_DIR;
    std::error_code ec;
    if (std::filesystem::exists(installed / "root.json", ec)) {
      const std::string dir = installed.lexically_normal().string();
      // Once per process, as the module does for the folders it finds itself: where the model came from.
      static std::once_flag logged;
      std::call_once(logged, [&] { log(LogLevel::kInfo, "diffusion model: " + dir); });
      return dir;
    }
  }
  return {};
}

Expected<const diffusion::DiffusionModule*> diffusion_module() {
  point_modules_at_library();
  return diffusion::diffusion_module();
}

}  // namespace meo::capi

namespace {

using meo::capi::guarded;
using meo::capi::null_argument;
using meo::capi::set_error;
using meo::capi::to_c;

meo_status module_or_error(const char* fn, const meo::diffusion::DiffusionModule** out) {
  auto m = meo::capi::diffusion_module();
  if (!m.ok()) return to_c(meo::Status(m.status().code(), std::string(fn) + ": " + m.status().message()));
  *out = *m;
  return MEO_OK;
}

meo_status model_result(const char* fn, meo_model** out, meo::Expected<meo::diffusion::ModelPtr> loaded) {
  if (!loaded.ok())
    return to_c(meo::Status(loaded.status().code(), std::string(fn) + ": " + loaded.status().message()));
  *out = new meo_model{std::move(loaded).value()};
  return MEO_OK;
}

// The size of each version of meo_translator_options (0: not a version this libmeo knows).
size_t translator_options_size(unsigned int version) {
  switch (version) {
    case 1:
      return offsetof(meo_translator_options, llm_max_tries);
    case 2:
      return sizeof(meo_translator_options);
    default:
      return 0;
  }
}

}  // namespace

extern "C" {

MEO_API meo_status meo_model_load(meo_model** out, const char* dir) {
  return guarded("meo_model_load", [&]() -> meo_status {
    if (out == nullptr) return null_argument("meo_model_load", "out");
    *out = nullptr;
    const meo::diffusion::DiffusionModule* module = nullptr;
    if (meo_status st = module_or_error("meo_model_load", &module); st != MEO_OK) return st;
    std::string folder = dir ? dir : meo::capi::default_model_dir();
    if (folder.empty()) folder = module->default_model_dir();
    return model_result("meo_model_load", out, module->load_model(folder));
  });
}

MEO_API meo_status meo_model_load_memory(meo_model** out, const void* root_weights, size_t root_size,
                                         const char* root_json, const void* body_weights, size_t body_size,
                                         const char* body_json) {
  return guarded("meo_model_load_memory", [&]() -> meo_status {
    if (out == nullptr) return null_argument("meo_model_load_memory", "out");
    *out = nullptr;
    if (root_weights == nullptr) return null_argument("meo_model_load_memory", "root_weights");
    if (body_weights == nullptr) return null_argument("meo_model_load_memory", "body_weights");
    if (root_json == nullptr) return null_argument("meo_model_load_memory", "root_json");
    if (body_json == nullptr) return null_argument("meo_model_load_memory", "body_json");
    if (root_size == 0 || body_size == 0) {
      set_error(std::string("meo_model_load_memory: ") + (root_size == 0 ? "root_size" : "body_size") +
                " must not be 0");
      return MEO_ERROR_INVALID_ARGUMENT;
    }
    const meo::diffusion::DiffusionModule* module = nullptr;
    if (meo_status st = module_or_error("meo_model_load_memory", &module); st != MEO_OK) return st;
    meo::diffusion::ModelBuffers b;
    b.root_weights = root_weights;
    b.root_size = root_size;
    b.root_json = root_json;
    b.body_weights = body_weights;
    b.body_size = body_size;
    b.body_json = body_json;
    return model_result("meo_model_load_memory", out, module->load_model_memory(b));
  });
}

MEO_API void meo_model_free(meo_model* model) { delete model; }

MEO_API meo_status meo_model_info_json(char** out, const meo_model* model) {
  return guarded("meo_model_info_json", [&]() -> meo_status {
    if (out == nullptr) return null_argument("meo_model_info_json", "out");
    *out = nullptr;
    if (model == nullptr) return null_argument("meo_model_info_json", "model");
    const meo::diffusion::DiffusionModule* module = nullptr;
    if (meo_status st = module_or_error("meo_model_info_json", &module); st != MEO_OK) return st;
    return meo::capi::copy_string(out, module->describe(*model->model));
  });
}

MEO_API meo_status meo_translator_options_init(meo_translator_options* opts, unsigned int version) {
  if (opts == nullptr) return null_argument("meo_translator_options_init", "opts");
  const size_t size = translator_options_size(version);
  if (size == 0) {
    set_error("meo_translator_options_init: options version " + std::to_string(version) + " is not supported");
    return MEO_ERROR_UNSUPPORTED;
  }
  meo_translator_options defaults = MEO_TRANSLATOR_OPTIONS_INIT;
  if (version < 2) {
    // Version 1's own defaults (docs/C_API.md, "LLM settings").
    defaults.llm_temperature = 0.2;
    defaults.llm_timeout_seconds = 60.0;
    defaults.llm_deadline_seconds = 180.0;
  }
  // An older caller's struct ends before the later fields: write only what it allocated.
  std::memcpy(opts, &defaults, size);
  opts->version = version;
  return MEO_OK;
}

MEO_API meo_status meo_translator_create(meo_translator** out, const meo_translator_options* opts) {
  return guarded("meo_translator_create", [&]() -> meo_status {
    if (out == nullptr) return null_argument("meo_translator_create", "out");
    *out = nullptr;
    meo_translator_options o = MEO_TRANSLATOR_OPTIONS_INIT;
    if (opts != nullptr) {
      const size_t size = translator_options_size(opts->version);
      if (size == 0) {
        set_error("meo_translator_create: options version " + std::to_string(opts->version) + " is not supported");
        return MEO_ERROR_UNSUPPORTED;
      }
      std::memcpy(&o, opts, size);  // the later versions' fields keep their defaults
    }
    auto config = std::make_shared<meo::capi::TranslatorConfig>();
    config->kind = o.kind ? o.kind : "rules";
    if (config->kind == "llm") {
      meo::capi::point_modules_at_library();
      auto c = meo::llm::llm_chat_options(meo::capi::llm_settings(o, o.version >= 2));
      if (!c.ok()) return to_c(meo::Status(c.status().code(), "meo_translator_create: " + c.status().message()));
      config->chat = std::move(c).value();
    } else if (config->kind != "rules") {
      set_error("meo_translator_create: kind \"" + config->kind + "\" is not one of \"rules\" or \"llm\"");
      return MEO_ERROR_INVALID_ARGUMENT;
    }
    *out = new meo_translator{std::move(config)};
    return MEO_OK;
  });
}

MEO_API void meo_translator_free(meo_translator* translator) { delete translator; }

}  // extern "C"
