# libmeo_llm: the natural-language front end. RuleTranslator needs nothing beyond the core; the chat
# client (libcurl) is the only part of the project that may include curl.
add_library(meo_llm STATIC
  rule_words.cpp
  rule_translator.cpp
  prompt.cpp
)
target_include_directories(meo_llm PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>)
target_link_libraries(meo_llm PUBLIC meo_core PRIVATE nlohmann_json::nlohmann_json)
if(MEO_WITH_CURL)
  target_sources(meo_llm PRIVATE chat_client.cpp llm_translator.cpp)
  target_link_libraries(meo_llm PRIVATE CURL::libcurl)
  target_compile_definitions(meo_llm PUBLIC MEO_HAVE_LLM=1)
endif()
meo_warnings(meo_llm)
