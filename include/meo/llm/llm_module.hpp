// The LLM client as a module (docs/ARCHITECTURE.md, "Modules"): libmeo_llm.so links libcurl and
// exports meo_llm_module_v1(), the table below; libmeo.so and the CLI load it on first use
// (meo/core/module_loader.hpp), so they never link libcurl. The table passes C++ types between
// two builds of the same sources; its ABI string must match exactly (see diffusion_module.hpp).
#pragma once

#include <memory>
#include <string>

#include "meo/core/log.hpp"
#include "meo/core/session/translator.hpp"
#include "meo/core/status.hpp"
#include "meo/llm/chat_client.hpp"

namespace meo::llm {

struct LlmModule {
  const char* abi;  // first member: open_module() checks it
  // MEO_LLM_BASE_URL, MEO_LLM_MODEL, MEO_LLM_API_KEY (else OPENAI_API_KEY), over `defaults`.
  ChatOptions (*options_from_environment)(ChatOptions defaults);
  // An LlmTranslator (meo/llm/llm_translator.hpp) on `options`.
  std::unique_ptr<Translator> (*make_translator)(ChatOptions options);
};

// Loads libmeo_llm.so on first use (thread-safe); kUnsupported names what is missing.
Expected<const LlmModule*> llm_module();

}  // namespace meo::llm

extern "C" const meo::llm::LlmModule* meo_llm_module_v1(void);
