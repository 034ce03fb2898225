// link-grammar's English parser through its C API, opened with dlopen on first use
// (docs/NATURAL_LANGUAGE.md, "The language libraries"). Short sentences only, a bounded parse time,
// and at most a few words left unlinked; one parse at a time (a mutex), deterministic.
#include <clocale>
#include <mutex>
#include <string>

#include "dl.hpp"
#include "nlp.hpp"

namespace meo::llm::nlp {
namespace {

// link-grammar's handles are opaque pointers (link-includes.h).
using Dict = void*;
using Opts = void*;
using Sent = void*;
using Link = void*;

struct Api {
  Dict (*dict_create)(const char*) = nullptr;
  Opts (*opts_create)() = nullptr;
  void (*set_max_time)(Opts, int) = nullptr;
  void (*set_verbosity)(Opts, int) = nullptr;
  void (*set_linkage_limit)(Opts, int) = nullptr;
  void (*set_min_null)(Opts, int) = nullptr;
  void (*set_max_null)(Opts, int) = nullptr;
  Sent (*sent_create)(const char*, Dict) = nullptr;
  int (*sent_parse)(Sent, Opts) = nullptr;
  void (*sent_delete)(Sent) = nullptr;
  Link (*link_create)(int, Sent, Opts) = nullptr;
  void (*link_delete)(Link) = nullptr;
  int (*num_words)(Link) = nullptr;
  const char* (*word)(Link, int) = nullptr;
  int (*num_links)(Link) = nullptr;
  const char* (*label)(Link, int) = nullptr;
  int (*lword)(Link, int) = nullptr;
  int (*rword)(Link, int) = nullptr;
  void* (*error_handler)(void (*)(void*, void*), void*) = nullptr;
};

struct Parser {
  Api api;
  Dict dict = nullptr;
  Opts opts = nullptr;
  std::mutex mu;  // one parse at a time
};

// Puts the process's locale back as it was when it goes out of scope.
struct LocaleGuard {
  std::string saved;
  LocaleGuard() {
    const char* l = std::setlocale(LC_ALL, nullptr);
    saved = l ? l : "C";
  }
  ~LocaleGuard() { std::setlocale(LC_ALL, saved.c_str()); }
  LocaleGuard(const LocaleGuard&) = delete;
  LocaleGuard& operator=(const LocaleGuard&) = delete;
};

// link-grammar reports dictionary and locale notes through this handler; the reader says nothing.
void quiet(void*, void*) {}

bool load_api(void* lib, Api* a) {
  a->dict_create = symbol<decltype(a->dict_create)>(lib, "dictionary_create_lang");
  a->opts_create = symbol<decltype(a->opts_create)>(lib, "parse_options_create");
  a->set_max_time = symbol<decltype(a->set_max_time)>(lib, "parse_options_set_max_parse_time");
  a->set_verbosity = symbol<decltype(a->set_verbosity)>(lib, "parse_options_set_verbosity");
  a->set_linkage_limit = symbol<decltype(a->set_linkage_limit)>(lib, "parse_options_set_linkage_limit");
  a->set_min_null = symbol<decltype(a->set_min_null)>(lib, "parse_options_set_min_null_count");
  a->set_max_null = symbol<decltype(a->set_max_null)>(lib, "parse_options_set_max_null_count");
  a->sent_create = symbol<decltype(a->sent_create)>(lib, "sentence_create");
  a->sent_parse = symbol<decltype(a->sent_parse)>(lib, "sentence_parse");
  a->sent_delete = symbol<decltype(a->sent_delete)>(lib, "sentence_delete");
  a->link_create = symbol<decltype(a->link_create)>(lib, "linkage_create");
  a->link_delete = symbol<decltype(a->link_delete)>(lib, "linkage_delete");
  a->num_words = symbol<decltype(a->num_words)>(lib, "linkage_get_num_words");
  a->word = symbol<decltype(a->word)>(lib, "linkage_get_word");
  a->num_links = symbol<decltype(a->num_links)>(lib, "linkage_get_num_links");
  a->label = symbol<decltype(a->label)>(lib, "linkage_get_link_label");
  a->lword = symbol<decltype(a->lword)>(lib, "linkage_get_link_lword");
  a->rword = symbol<decltype(a->rword)>(lib, "linkage_get_link_rword");
  a->error_handler = symbol<decltype(a->error_handler)>(lib, "lg_error_set_handler");
  return a->dict_create && a->opts_create && a->set_max_time && a->set_verbosity && a->set_linkage_limit &&
         a->set_min_null && a->set_max_null && a->sent_create && a->sent_parse && a->sent_delete && a->link_create &&
         a->link_delete && a->num_words && a->word && a->num_links && a->label && a->lword && a->rword &&
         a->error_handler;
}

Parser* open_parser() {
  void* lib = open_library({"liblink-grammar.so.5", "liblink-grammar.so"});
  auto* p = new Parser;
  if (!load_api(lib, &p->api)) {
    say_missing("link-grammar", nlp_disabled() ? "MEO_NLP=off" : "liblink-grammar.so.5 not found");
    delete p;
    return nullptr;
  }
  p->api.error_handler(quiet, nullptr);
  // link-grammar sets the process's LC_CTYPE to C.UTF-8 when it opens a dictionary; the host's
  // locale (Python, Blender) is put back.
  const LocaleGuard keep;
  p->dict = p->api.dict_create("en");
  if (p->dict == nullptr) {
    say_missing("link-grammar", "its English dictionary (link-grammar-dictionaries-en) did not load");
    delete p;
    return nullptr;
  }
  p->opts = p->api.opts_create();
  p->api.set_max_time(p->opts, 1);  // seconds; the sentences here parse in about a millisecond
  p->api.set_verbosity(p->opts, 0);
  p->api.set_linkage_limit(p->opts, 20);
  return p;
}

Parser* parser() {
  static Parser* p = open_parser();
  return p;
}

// "looks.v" -> word "looks", tag 'v'; "[so]" (a word left out) -> "so", tag '?'.
ParsedWord split_word(const std::string& w) {
  ParsedWord out;
  std::string x = w;
  if (x.size() > 2 && x.front() == '[' && x.back() == ']') {
    x = x.substr(1, x.size() - 2);
    out.tag = '?';
  }
  const size_t dot = x.rfind('.');
  if (dot != std::string::npos && dot > 0 && dot + 1 < x.size()) {
    if (out.tag != '?') out.tag = x[dot + 1];
    x = x.substr(0, dot);
  }
  out.word = x;
  return out;
}

// Parses with no word left out, then with up to `max_null` left out.
int parse_with_nulls(Parser* p, Sent s, int max_null) {
  p->api.set_min_null(p->opts, 0);
  p->api.set_max_null(p->opts, 0);
  int n = p->api.sent_parse(s, p->opts);
  if (n > 0 || max_null == 0) return n;
  p->api.set_min_null(p->opts, 1);
  p->api.set_max_null(p->opts, max_null);
  n = p->api.sent_parse(s, p->opts);
  return n;
}

}  // namespace

bool parser_ready() { return parser() != nullptr; }

std::optional<Parse> parse_sentence(const std::string& sentence, size_t max_words, int max_null) {
  Parser* p = parser();
  if (p == nullptr || sentence.empty()) return std::nullopt;
  size_t words = 1;
  for (char c : sentence) words += c == ' ' ? 1 : 0;
  if (words > max_words) return std::nullopt;
  std::lock_guard<std::mutex> lock(p->mu);
  const LocaleGuard keep;
  Sent s = p->api.sent_create(sentence.c_str(), p->dict);
  if (s == nullptr) return std::nullopt;
  std::optional<Parse> out;
  if (parse_with_nulls(p, s, max_null) > 0) {
    if (Link l = p->api.link_create(0, s, p->opts)) {
      Parse parse;
      for (int i = 0; i < p->api.num_words(l); ++i) parse.words.push_back(split_word(p->api.word(l, i)));
      for (int i = 0; i < p->api.num_links(l); ++i)
        parse.links.push_back({p->api.label(l, i), p->api.lword(l, i), p->api.rword(l, i)});
      p->api.link_delete(l);
      out = std::move(parse);
    }
  }
  p->api.sent_delete(s);
  return out;
}

}  // namespace meo::llm::nlp
