# meo_llm: the natural-language front end. RuleTranslator needs nothing beyond the core; the chat
# client (libcurl) is the only part of the project that may include curl, and it lives in the
# module libmeo_llm.so, loaded on first use (issue 16, docs/ARCHITECTURE.md, "Modules").
set(MEO_LLM_MODULE_ABI "meo-llm-module/2 meo-${PROJECT_VERSION} ${MEO_MODULE_ABI_HASH}")
set_source_files_properties(llm_module.cpp llm_module_loader.cpp PROPERTIES
  COMPILE_DEFINITIONS "MEO_LLM_MODULE_ABI=\"${MEO_LLM_MODULE_ABI}\"")

# The rule translator's objects are part of the core (cmake/Core.cmake); meo_llm names it.
add_library(meo_llm_objects OBJECT
  rule_words.cpp
  rule_translator.cpp
  rule_emit.cpp
  rule_explain.cpp
  rule_phases.cpp
  rule_followups.cpp
  rule_motion_times.cpp
  llm_settings.cpp
  notes_tokens.cpp
  notes_clauses.cpp
  notes_refusal.cpp
  notes_negation.cpp
  notes_props.cpp
  notes_duration.cpp
  notes_parse.cpp
  nlp/dl.cpp
  nlp/hunspell_lib.cpp
  nlp/stemmer_lib.cpp
  nlp/link_grammar_lib.cpp
  nlp/wordnet.cpp
  nlp/concepts.cpp
  nlp/lexicon.cpp
  prompt.cpp
  program_schema.cpp
  program_grammar.cpp
  reply_reader.cpp
  llm_module_loader.cpp
)
target_link_libraries(meo_llm_objects PUBLIC meo_core_headers PRIVATE nlohmann_json::nlohmann_json)
meo_warnings(meo_llm_objects)
add_library(meo_llm INTERFACE)
target_link_libraries(meo_llm INTERFACE meo_core)

if(MEO_WITH_CURL)
  # meo_llm_client: the chat client and the LLM translator (libcurl), for the module and the tests.
  add_library(meo_llm_client STATIC chat_client.cpp llm_translator.cpp)
  target_link_libraries(meo_llm_client PUBLIC meo_llm PRIVATE nlohmann_json::nlohmann_json CURL::libcurl)
  target_compile_definitions(meo_llm_client PUBLIC MEO_HAVE_LLM=1)
  meo_warnings(meo_llm_client)
  target_compile_definitions(meo_llm_objects PRIVATE MEO_LLM_MODULE_BUILT=1)

  # libmeo_llm.so: the module libmeo and the CLI load (llm_module.hpp).
  add_library(meo_llm_module MODULE llm_module.cpp)
  target_link_libraries(meo_llm_module PRIVATE meo_llm_client CURL::libcurl)
  set_target_properties(meo_llm_module PROPERTIES
    OUTPUT_NAME meo_llm PREFIX lib
    LIBRARY_OUTPUT_DIRECTORY ${MEO_LIBRARY_OUTPUT_DIR}
    CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
  target_link_options(meo_llm_module PRIVATE "LINKER:--exclude-libs,ALL" "LINKER:-Bsymbolic")
  meo_beside_core(meo_llm_module)
meo_warnings(meo_llm_module)
endif()
