// Shared pieces of the C shims: handle definitions, the thread-local error, and the exception
// guard that keeps C++ exceptions from crossing the C boundary.
#pragma once

#include <cmath>
#include <exception>
#include <memory>
#include <new>
#include <optional>
#include <string>

#include "meo/core/motion.hpp"
#include "meo/core/rig/retarget.hpp"
#include "meo/core/status.hpp"
#include "meo/diffusion/diffusion_module.hpp"
#include "meo/llm/chat_client.hpp"
#include "meo/llm/llm_module.hpp"
#include "meo/llm/llm_settings.hpp"
#include "meo/meo.h"

struct meo_motion {
  meo::Motion motion;
  std::optional<meo::RigBinding> binding;  // set for motions made by meo_motion_retarget
};

namespace meo::capi {

// What a meo_translator holds (meo_model.h): immutable once made, shared by sessions.
struct TranslatorConfig {
  std::string kind;       // "rules" or "llm"
  llm::ChatOptions chat;  // "llm": the endpoint, the environment's values already taken
};

}  // namespace meo::capi

// A loaded model pair; sessions hold their own reference to `model` (meo_model.h).
struct meo_model {
  meo::diffusion::ModelPtr model;
};

struct meo_translator {
  std::shared_ptr<const meo::capi::TranslatorConfig> config;
};

namespace meo::capi {

// The model folder used when a caller gives none: $MEO_MODEL_DIR, else the share/meo/models of
// the installation libmeo.so was loaded from, else "" (the module's default_model_dir()).
std::string default_model_dir();

// Modules load from the folder libmeo.so was loaded from (capi/model.cpp); once per process.
void point_modules_at_library();

// The diffusion module, loaded from libmeo's own folder (capi/model.cpp).
Expected<const diffusion::DiffusionModule*> diffusion_module();

void set_error(const std::string& message);
void clear_error();
const char* last_error();
meo_status to_c(const Status& s);  // records the message when not ok
// A malloc'ed, NUL-terminated copy of `s` into *out (freed by meo_string_free); `function` names the
// caller in the out-of-memory message.
meo_status copy_string(char** out, const std::string& s, const char* function = "meo");

// The LLM settings of an options struct with llm_* fields (meo_edit_options, meo_translator_options),
// the later versions' fields already at their defaults, for llm::llm_chat_options, which reads the
// environment and checks them (meo/llm/llm_settings.hpp). A field at its "default" value (NULL, 0, a
// negative temperature or seed) is left unset; a negative count or time, or a temperature that is not
// finite, is passed on, to be refused naming the field. `zero_is_a_temperature`: the struct's version
// sends 0 as 0 (older ones took 0 for "the default").
template <typename Options>
llm::LlmSettings llm_settings(const Options& o, bool zero_is_a_temperature) {
  llm::LlmSettings s;
  if (o.llm_base_url) s.base_url = o.llm_base_url;
  if (o.llm_model) s.model = o.llm_model;
  if (o.llm_api_key) s.api_key = o.llm_api_key;
  const double t = o.llm_temperature;
  if (!std::isfinite(t) || (zero_is_a_temperature ? t >= 0 : t > 0)) s.temperature = t;
  if (o.llm_timeout_seconds != 0) s.timeout_seconds = o.llm_timeout_seconds;
  if (o.llm_deadline_seconds != 0) s.deadline_seconds = o.llm_deadline_seconds;
  if (o.llm_max_tries != 0) s.max_tries = o.llm_max_tries;
  if (o.llm_max_tokens != 0) s.max_tokens = o.llm_max_tokens;
  if (o.llm_seed >= 0) s.seed = static_cast<long long>(o.llm_seed);
  if (o.llm_structured) s.structured = std::string(o.llm_structured);
  return s;
}

// Runs `body` (returning meo_status); turns exceptions into MEO_ERROR_INTERNAL/NO memory.
template <typename F>
meo_status guarded(const char* function, F&& body) noexcept {
  try {
    clear_error();
    return body();
  } catch (const std::bad_alloc&) {
    set_error(std::string(function) + ": out of memory");
    return MEO_ERROR_INTERNAL;
  } catch (const std::exception& e) {
    set_error(std::string(function) + ": internal error: " + e.what());
    return MEO_ERROR_INTERNAL;
  } catch (...) {
    set_error(std::string(function) + ": internal error");
    return MEO_ERROR_INTERNAL;
  }
}

// A rig map from a JSON path (preferred) or a built-in name; none when both are NULL.
meo_status rig_map_option(const char* rig, const char* rig_map_path, std::optional<meo::RigMap>* out);

inline meo_status null_argument(const char* function, const char* name) {
  set_error(std::string(function) + ": argument '" + name + "' must not be NULL");
  return MEO_ERROR_INVALID_ARGUMENT;
}

}  // namespace meo::capi
