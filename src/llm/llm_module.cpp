// The entry point of libmeo_llm.so (meo/llm/llm_module.hpp): the chat client and the LLM
// translator behind a table of functions, so that only this module links libcurl.
#include "meo/llm/llm_module.hpp"

#include "meo/llm/llm_translator.hpp"
#include "meo_module_abi.h"

namespace meo::llm {
namespace {

ChatOptions module_options_from_environment(ChatOptions defaults) {
  return options_from_environment(std::move(defaults));
}

std::unique_ptr<Translator> module_make_translator(ChatOptions options) {
  return std::make_unique<LlmTranslator>(std::move(options));
}

const LlmModule kModule = {MEO_LLM_MODULE_ABI, module_options_from_environment, module_make_translator};

}  // namespace
}  // namespace meo::llm

extern "C" __attribute__((visibility("default"))) const meo::llm::LlmModule* meo_llm_module_v1(void) {
  return &meo::llm::kModule;
}
