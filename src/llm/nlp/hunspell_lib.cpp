// hunspell through its C API, opened with dlopen on first use (docs/NATURAL_LANGUAGE.md, "The
// language libraries"): the en_US dictionary plus meo's own vocabulary, added word by word.
#include <atomic>
#include <mutex>

#include "dl.hpp"
#include "nlp.hpp"

namespace meo::llm::nlp {
namespace {

struct Hunhandle;
using CreateFn = Hunhandle* (*)(const char*, const char*);
using SpellFn = int (*)(Hunhandle*, const char*);
using SuggestFn = int (*)(Hunhandle*, char***, const char*);
using FreeListFn = void (*)(Hunhandle*, char***, int);
using AddFn = int (*)(Hunhandle*, const char*);

struct Speller {
  Hunhandle* h = nullptr;
  SpellFn spell = nullptr;
  SuggestFn suggest = nullptr;
  FreeListFn free_list = nullptr;
  std::mutex mu;  // hunspell handles are not thread-safe
};

Speller* open_speller(const std::vector<std::string>& extra) {
  void* lib = open_library({"libhunspell-1.7.so.0", "libhunspell-1.7.so", "libhunspell.so"});
  if (lib == nullptr) {
    say_missing("hunspell", nlp_disabled() ? "MEO_NLP=off" : "libhunspell-1.7.so.0 not found");
    return nullptr;
  }
  auto create = symbol<CreateFn>(lib, "Hunspell_create");
  auto add = symbol<AddFn>(lib, "Hunspell_add");
  auto* s = new Speller;
  s->spell = symbol<SpellFn>(lib, "Hunspell_spell");
  s->suggest = symbol<SuggestFn>(lib, "Hunspell_suggest");
  s->free_list = symbol<FreeListFn>(lib, "Hunspell_free_list");
  const std::string dir = "/usr/share/hunspell/";
  if (!create || !add || !s->spell || !s->suggest || !s->free_list) {
    say_missing("hunspell", "its C functions are missing");
    return nullptr;
  }
  FILE* f = std::fopen((dir + "en_US.dic").c_str(), "r");
  if (f == nullptr) {
    say_missing("hunspell", dir + "en_US.dic not found (package hunspell-en-us)");
    return nullptr;
  }
  std::fclose(f);
  s->h = create((dir + "en_US.aff").c_str(), (dir + "en_US.dic").c_str());
  if (s->h == nullptr) return nullptr;
  for (const std::string& w : extra) add(s->h, w.c_str());
  return s;
}

// meo's vocabulary, given before the first check; the dictionary itself is opened by the first call
// that needs hunspell's answer (a few tens of ms: a note of the grammar's own words never pays it).
std::atomic<const std::vector<std::string>*> g_vocabulary{nullptr};

Speller* speller() {
  static Speller* s = [] {
    const std::vector<std::string>* extra = g_vocabulary.load();
    return open_speller(extra != nullptr ? *extra : std::vector<std::string>{});
  }();
  return s;
}

}  // namespace

void set_speller_vocabulary(const std::vector<std::string>& extra) {
  const std::vector<std::string>* none = nullptr;
  g_vocabulary.compare_exchange_strong(none, &extra);
}

bool speller_ready(const std::vector<std::string>& extra) {
  set_speller_vocabulary(extra);
  return speller() != nullptr;
}

bool spelled_right(const std::string& word) {
  Speller* s = speller();
  if (s == nullptr || word.empty() || word.size() > 64) return false;
  std::lock_guard<std::mutex> lock(s->mu);
  return s->spell(s->h, word.c_str()) != 0;
}

std::vector<std::string> suggestions(const std::string& word, size_t max) {
  std::vector<std::string> out;
  Speller* s = speller();
  if (s == nullptr || word.empty() || word.size() > 32) return out;
  std::lock_guard<std::mutex> lock(s->mu);
  char** list = nullptr;
  const int n = s->suggest(s->h, &list, word.c_str());
  for (int i = 0; i < n && out.size() < max; ++i) out.emplace_back(list[i]);
  if (list) s->free_list(s->h, &list, n);
  return out;
}

}  // namespace meo::llm::nlp
