// dlopen helpers for the language libraries (docs/NATURAL_LANGUAGE.md, "The language libraries").
// Private to src/llm/nlp.
#pragma once

#include <string>

namespace meo::llm::nlp {

// The first of `names` that dlopen opens (RTLD_NOW | RTLD_LOCAL), or nullptr. Set MEO_NLP=off to
// open none (the reader then works as it did without the libraries).
void* open_library(std::initializer_list<const char*> names);
// dlsym as a typed function pointer; nullptr when missing.
template <typename F>
F symbol(void* lib, const char* name);
bool nlp_disabled();
// Logs once per `what` that it is missing and what the reader does without it.
void say_missing(const std::string& what, const std::string& why);

}  // namespace meo::llm::nlp

#include <dlfcn.h>

template <typename F>
F meo::llm::nlp::symbol(void* lib, const char* name) {
  return lib ? reinterpret_cast<F>(dlsym(lib, name)) : nullptr;
}
