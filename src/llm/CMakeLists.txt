# libmeo_llm: the natural-language front end. RuleTranslator needs nothing beyond the core; the chat
# client (libcurl) is the only part of the project that may include curl.
add_library(meo_llm STATIC
  rule_words.cpp
  rule_translator.cpp
)
target_include_directories(meo_llm PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>)
target_link_libraries(meo_llm PUBLIC meo_core)
meo_warnings(meo_llm)
