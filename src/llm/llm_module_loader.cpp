// Loads libmeo_llm.so (meo/llm/llm_module.hpp) for the host: libmeo or the CLI.
#include "meo/core/module_loader.hpp"
#include "meo/llm/llm_module.hpp"
#include "meo_module_abi.h"

namespace meo::llm {
Expected<const LlmModule*> llm_module() {
  auto opened = open_module("libmeo_llm.so", "meo_llm_module_v1", MEO_LLM_MODULE_ABI);
  if (!opened.ok()) {
#ifndef MEO_LLM_MODULE_BUILT
    return Unsupported("the LLM translator: this meo was built without libcurl (" + opened.status().message() + ")");
#else
    return Unsupported("the LLM translator module: " + opened.status().message());
#endif
  }
  const auto* module = static_cast<const LlmModule*>(*opened);
  return module;
}

}  // namespace meo::llm
