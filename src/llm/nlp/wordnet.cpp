// A small reader of WordNet 3.0's database files (docs/NATURAL_LANGUAGE.md, "The language
// libraries"): index.<pos> for a lemma's synsets, data.<pos> (read at the byte offset the index gives)
// for a synset's words and pointers, <pos>.exc and the detachment rules for base forms (morphy).
// Each part of speech is read on first use and kept for the process.
#include <algorithm>
#include <array>
#include <cctype>
#include <cstdlib>
#include <fstream>
#include <mutex>
#include <sstream>
#include <unordered_map>

#include "dl.hpp"
#include "nlp.hpp"

namespace meo::llm::nlp {
namespace {

const char* const kDir = "/usr/share/wordnet/";

const char* pos_name(Pos p) {
  switch (p) {
    case Pos::kNoun:
      return "noun";
    case Pos::kVerb:
      return "verb";
    case Pos::kAdj:
      return "adj";
    case Pos::kAdv:
      return "adv";
  }
  return "noun";
}

Pos pos_of(char c) {
  if (c == 'v') return Pos::kVerb;
  if (c == 'a' || c == 's') return Pos::kAdj;
  if (c == 'r') return Pos::kAdv;
  return Pos::kNoun;
}

struct PosFiles {
  std::unordered_map<std::string, std::vector<long>> index;
  std::unordered_map<std::string, std::vector<std::string>> exceptions;
  std::ifstream data;
  bool ok = false;
};

struct WordNet {
  std::array<PosFiles, 4> pos;
  std::mutex mu;  // the data streams seek
};

void read_index(PosFiles* f, const std::string& path) {
  std::ifstream in(path);
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == ' ') continue;  // the licence header
    std::istringstream s(line);
    std::string lemma, pos;
    int synsets = 0, pointers = 0;
    s >> lemma >> pos >> synsets >> pointers;
    for (int i = 0; i < pointers; ++i) s >> pos;
    int senses = 0, tagged = 0;
    s >> senses >> tagged;
    std::vector<long>& offs = f->index[lemma];
    for (int i = 0; i < synsets; ++i) {
      long o = 0;
      if (s >> o) offs.push_back(o);
    }
  }
  f->ok = !f->index.empty();
}

void read_exceptions(PosFiles* f, const std::string& path) {
  std::ifstream in(path);
  std::string line;
  while (std::getline(in, line)) {
    std::istringstream s(line);
    std::string form, base;
    s >> form;
    while (s >> base) f->exceptions[form].push_back(base);
  }
}

WordNet* wordnet() {
  static WordNet* wn = [] {
    if (nlp_disabled()) {
      say_missing("WordNet", "MEO_NLP=off");
      return static_cast<WordNet*>(nullptr);
    }
    auto* w = new WordNet;
    for (Pos p : {Pos::kNoun, Pos::kVerb, Pos::kAdj, Pos::kAdv}) {
      PosFiles& f = w->pos[static_cast<size_t>(p)];
      const std::string n = pos_name(p);
      read_index(&f, kDir + std::string("index.") + n);
      read_exceptions(&f, kDir + n + ".exc");
      f.data.open(kDir + std::string("data.") + n, std::ios::binary);
      f.ok = f.ok && f.data.good();
    }
    if (!w->pos[static_cast<size_t>(Pos::kVerb)].ok) {
      say_missing("WordNet", std::string(kDir) + " has no readable database (package wordnet-base)");
      delete w;
      return static_cast<WordNet*>(nullptr);
    }
    return w;
  }();
  return wn;
}

Synset parse_data_line(const std::string& line) {
  Synset out;
  std::istringstream s(line);
  std::string lex, type, hex;
  s >> out.offset >> lex >> type >> hex;
  out.pos = pos_of(type.empty() ? 'n' : type[0]);
  const long words = std::strtol(hex.c_str(), nullptr, 16);
  for (long i = 0; i < words; ++i) {
    std::string w, id;
    s >> w >> id;
    if (out.pos == Pos::kAdj) w = w.substr(0, w.find('('));  // "long(a)"
    for (char& c : w) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    out.words.push_back(w);
  }
  int pointers = 0;
  s >> pointers;
  for (int i = 0; i < pointers; ++i) {
    Synset::Pointer p;
    std::string pos, st;
    s >> p.symbol >> p.offset >> pos >> st;
    p.pos = pos_of(pos.empty() ? 'n' : pos[0]);
    out.pointers.push_back(p);
  }
  const size_t bar = line.find(" | ");
  if (bar != std::string::npos) out.gloss = line.substr(bar + 3);
  return out;
}

}  // namespace

bool wordnet_ready() { return wordnet() != nullptr; }

Synset synset_at(Pos pos, long offset) {
  WordNet* w = wordnet();
  if (w == nullptr || offset < 0) return {};
  PosFiles& f = w->pos[static_cast<size_t>(pos)];
  std::lock_guard<std::mutex> lock(w->mu);
  f.data.clear();
  f.data.seekg(offset);
  std::string line;
  if (!std::getline(f.data, line)) return {};
  return parse_data_line(line);
}

std::vector<Synset> synsets(const std::string& lemma, Pos pos, size_t max) {
  std::vector<Synset> out;
  WordNet* w = wordnet();
  if (w == nullptr) return out;
  const auto& idx = w->pos[static_cast<size_t>(pos)].index;
  const auto it = idx.find(lemma);
  if (it == idx.end()) return out;
  for (long o : it->second) {
    if (out.size() >= max) break;
    out.push_back(synset_at(pos, o));
  }
  return out;
}

std::vector<std::string> base_forms(const std::string& word, Pos pos) {
  std::vector<std::string> out;
  WordNet* w = wordnet();
  if (w == nullptr || word.empty() || word.size() > 40) return out;
  const PosFiles& f = w->pos[static_cast<size_t>(pos)];
  const auto add = [&](const std::string& b) {
    if (f.index.count(b) && std::find(out.begin(), out.end(), b) == out.end()) out.push_back(b);
  };
  add(word);
  const auto ex = f.exceptions.find(word);
  if (ex != f.exceptions.end())
    for (const auto& b : ex->second) add(b);
  // morphy's detachment rules (WordNet's morphy(7WN)).
  static const std::vector<std::pair<std::string, std::string>> kNoun = {{"s", ""},      {"ses", "s"},   {"xes", "x"},
                                                                         {"zes", "z"},   {"ches", "ch"}, {"shes", "sh"},
                                                                         {"men", "man"}, {"ies", "y"}};
  static const std::vector<std::pair<std::string, std::string>> kVerb = {
      {"s", ""}, {"ies", "y"}, {"es", "e"}, {"es", ""}, {"ed", "e"}, {"ed", ""}, {"ing", "e"}, {"ing", ""}};
  static const std::vector<std::pair<std::string, std::string>> kAdj = {
      {"er", ""}, {"est", ""}, {"er", "e"}, {"est", "e"}};
  const auto& rules = pos == Pos::kNoun ? kNoun : pos == Pos::kVerb ? kVerb : pos == Pos::kAdj ? kAdj : kAdj;
  for (const auto& [end, rep] : rules) {
    if (pos == Pos::kAdv) break;
    if (word.size() > end.size() + 1 && word.compare(word.size() - end.size(), end.size(), end) == 0) {
      const std::string b = word.substr(0, word.size() - end.size()) + rep;
      add(b);
      // doubled consonants: "tucked" -> "tuck", "hopping" -> "hop"
      if (b.size() > 2 && b[b.size() - 1] == b[b.size() - 2]) add(b.substr(0, b.size() - 1));
    }
  }
  return out;
}

std::string libraries_summary() {
  std::string s;
  s += stemmer_ready() ? "Snowball english" : "Snowball missing";
  s += wordnet_ready() ? ", WordNet 3.0" : ", WordNet missing";
  return s;
}

bool reaches_hypernym(const std::string& lemma, Pos pos, const std::string& ancestor, size_t senses, int max_steps,
                      size_t breadth, int min_step) {
  std::vector<Synset> level = synsets(lemma, pos, senses);
  for (int step = 0; step <= max_steps && !level.empty(); ++step) {
    std::vector<Synset> next;
    for (const Synset& s : level) {
      if (step >= min_step && std::find(s.words.begin(), s.words.end(), ancestor) != s.words.end()) return true;
      for (const auto& p : s.pointers)
        if (p.symbol == "@" && next.size() < breadth) next.push_back(synset_at(p.pos, p.offset));
    }
    level = std::move(next);
  }
  return false;
}

}  // namespace meo::llm::nlp
