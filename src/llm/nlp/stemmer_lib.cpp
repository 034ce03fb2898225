// Snowball's English stemmer through libstemmer's C API, opened with dlopen on first use
// (docs/NATURAL_LANGUAGE.md, "The language libraries").
#include <mutex>

#include "dl.hpp"
#include "nlp.hpp"

namespace meo::llm::nlp {
namespace {

struct sb_stemmer;
using NewFn = sb_stemmer* (*)(const char*, const char*);
using StemFn = const unsigned char* (*)(sb_stemmer*, const unsigned char*, int);
using LengthFn = int (*)(sb_stemmer*);

struct Stemmer {
  sb_stemmer* st = nullptr;
  StemFn stem = nullptr;
  LengthFn length = nullptr;
  std::mutex mu;  // a stemmer is not thread-safe
};

Stemmer* open_stemmer() {
  void* lib = open_library({"libstemmer.so.0d", "libstemmer.so"});
  auto make = symbol<NewFn>(lib, "sb_stemmer_new");
  auto* s = new Stemmer;
  s->stem = symbol<StemFn>(lib, "sb_stemmer_stem");
  s->length = symbol<LengthFn>(lib, "sb_stemmer_length");
  if (!make || !s->stem || !s->length) {
    say_missing("Snowball", nlp_disabled() ? "MEO_NLP=off" : "libstemmer.so.0d not found");
    delete s;
    return nullptr;
  }
  s->st = make("english", "UTF_8");
  if (s->st == nullptr) {
    delete s;
    return nullptr;
  }
  return s;
}

Stemmer* stemmer() {
  static Stemmer* s = open_stemmer();
  return s;
}

}  // namespace

bool stemmer_ready() { return stemmer() != nullptr; }

std::string stem(const std::string& word) {
  Stemmer* s = stemmer();
  if (s == nullptr || word.empty() || word.size() > 64) return word;
  std::lock_guard<std::mutex> lock(s->mu);
  const unsigned char* out =
      s->stem(s->st, reinterpret_cast<const unsigned char*>(word.data()), static_cast<int>(word.size()));
  if (out == nullptr) return word;
  return std::string(reinterpret_cast<const char*>(out), static_cast<size_t>(s->length(s->st)));
}

}  // namespace meo::llm::nlp
