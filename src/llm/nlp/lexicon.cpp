// WordNet's road from an unseen word to a MEO concept (docs/NATURAL_LANGUAGE.md, "The language
// libraries"): the word's base forms (morphy), its most frequent senses, then their synonyms,
// similar adjectives, pertainyms, verb groups, hypernyms and holonyms (the chin is part
// of the face, a sword is a weapon), breadth first and at most two steps away. A seed reached
// through an antonym reads as the concept's opposite. Deterministic: senses in WordNet's order,
// the nearest concept wins, ties go to the earlier row of the table.
#include <map>
#include <mutex>
#include <set>
#include <sstream>

#include "concepts.hpp"

namespace meo::llm::nlp {
namespace {

using SeedIndex = std::map<std::pair<std::string, Pos>, size_t>;

const SeedIndex& seed_index() {
  static const SeedIndex idx = [] {
    SeedIndex out;
    const auto& c = concepts();
    for (size_t i = 0; i < c.size(); ++i) {
      std::istringstream s(c[i].seeds);
      for (std::string w; s >> w;) out.emplace(std::make_pair(w, c[i].pos), i);
    }
    return out;
  }();
  return idx;
}

struct Hit {
  size_t concept = SIZE_MAX;
  bool opposite = false;
  std::string via;
};

// The first seed among the synset's lemmas.
Hit seed_in(const Synset& s, bool antonym) {
  const SeedIndex& idx = seed_index();
  for (const std::string& w : s.words) {
    const auto it = idx.find({w, s.pos});
    if (it != idx.end()) return {it->second, antonym, w};
  }
  return {};
}

// The pointers followed one step out: similar adjectives, pertainyms (an adverb's adjective), verb
// groups, also-see, hypernyms and part holonyms; the second step only hypernyms and holonyms.
// Derivations are not followed: they cross into senses too far from the word.
bool follows(const std::string& symbol, int depth) {
  if (depth == 0)
    return symbol == "&" || symbol == "\\" || symbol == "$" || symbol == "^" || symbol == "@" || symbol == "#p";
  return symbol == "@" || symbol == "#p";
}

// Breadth first from `start` (a word's senses), two steps at most, 256 synsets at most.
Hit search(const std::vector<Synset>& start) {
  std::vector<Synset> level = start;
  std::set<std::pair<int, long>> seen;
  for (const Synset& s : start) seen.insert({static_cast<int>(s.pos), s.offset});
  for (int depth = 0; depth <= 2 && !level.empty(); ++depth) {
    for (const Synset& s : level) {
      if (Hit h = seed_in(s, false); h.concept != SIZE_MAX) return h;
    }
    for (const Synset& s : level) {
      for (const auto& p : s.pointers) {
        if (p.symbol != "!") continue;
        if (Hit h = seed_in(synset_at(p.pos, p.offset), true); h.concept != SIZE_MAX) return h;
      }
    }
    if (depth == 2) break;
    std::vector<Synset> next;
    for (const Synset& s : level) {
      for (const auto& p : s.pointers) {
        if (!follows(p.symbol, depth) || !seen.insert({static_cast<int>(p.pos), p.offset}).second) continue;
        if (seen.size() > 256) break;
        next.push_back(synset_at(p.pos, p.offset));
      }
    }
    level = std::move(next);
  }
  return {};
}

}  // namespace

Meaning meaning_of(const std::string& word, bool nouns_only) {
  static std::mutex mu;
  static std::map<std::string, Meaning> cache;
  {
    std::lock_guard<std::mutex> lock(mu);
    const auto it = cache.find((nouns_only ? "n:" : "") + word);
    if (it != cache.end()) return it->second;
  }
  Meaning out;
  if (wordnet_ready() && word.size() >= 3 && word.size() <= 24) {
    for (Pos pos : {Pos::kVerb, Pos::kAdj, Pos::kNoun, Pos::kAdv}) {
      if (nouns_only && pos != Pos::kNoun) continue;
      for (const std::string& base : base_forms(word, pos)) {
        // The most frequent senses only: two for verbs and adjectives, three for nouns.
        const Hit h = search(synsets(base, pos, pos == Pos::kNoun ? 3 : 2));
        if (h.concept == SIZE_MAX) continue;
        const Concept& c = concepts()[h.concept];
        out.reads = h.opposite ? c.opposite : c.reads;
        if (out.reads.empty()) continue;
        out.why = h.opposite ? "WordNet: the opposite of \"" + h.via + "\"" : "WordNet: a sense of \"" + h.via + "\"";
        break;
      }
      if (!out.reads.empty()) break;
    }
  }
  std::lock_guard<std::mutex> lock(mu);
  if (cache.size() < 4096) cache[(nouns_only ? "n:" : "") + word] = out;
  return out;
}

namespace {

Meaning context_sense(const std::string& word, const std::vector<std::string>& context) {
  Meaning out;
  // A lemma of the sense that starts a context word of 4+ letters: "sword" in "swordplay".
  const auto named = [&](const Synset& s) {
    for (const std::string& l : s.words) {
      if (l.size() < 4 || l == word) continue;
      for (const std::string& c : context)
        if (c.size() >= l.size() && c.compare(0, l.size(), l) == 0) return true;
    }
    return false;
  };
  for (const std::string& base : base_forms(word, Pos::kNoun)) {
    std::vector<Synset> picked;
    for (const Synset& s : synsets(base, Pos::kNoun, 8))
      if (named(s)) picked.push_back(s);
    if (picked.empty()) continue;
    const Hit h = search(picked);
    if (h.concept == SIZE_MAX || h.opposite) continue;
    const Concept& c = concepts()[h.concept];
    if (c.pos != Pos::kNoun) continue;
    out.reads = c.reads;
    out.why = "WordNet: the sense of \"" + h.via + "\" that the context names";
    return out;
  }
  return out;
}

}  // namespace

Meaning meaning_in_context(const std::string& word, const std::vector<std::string>& context) {
  if (!wordnet_ready() || word.size() < 4 || word.size() > 24 || context.empty() || context.size() > 64) return {};
  static std::mutex mu;
  static std::map<std::string, Meaning> cache;
  std::string key = word;
  for (const std::string& c : context) key += " " + c;
  {
    std::lock_guard<std::mutex> lock(mu);
    const auto it = cache.find(key);
    if (it != cache.end()) return it->second;
  }
  const Meaning out = context_sense(word, context);
  std::lock_guard<std::mutex> lock(mu);
  if (cache.size() < 4096) cache[key] = out;
  return out;
}

}  // namespace meo::llm::nlp

namespace meo::llm::nlp {

Meaning meaning_in_senses(const std::string& word, size_t senses) {
  Meaning out;
  if (!wordnet_ready() || word.size() < 3 || word.size() > 24) return out;
  // Each sense on its own, in WordNet's order: the first sense that reaches a concept says it.
  for (Pos pos : {Pos::kVerb, Pos::kAdj, Pos::kAdv}) {
    for (const std::string& base : base_forms(word, pos)) {
      for (const Synset& s : synsets(base, pos, senses)) {
        const Hit h = search({s});
        if (h.concept == SIZE_MAX) continue;
        const Concept& c = concepts()[h.concept];
        out.reads = h.opposite ? c.opposite : c.reads;
        if (out.reads.empty() || c.pos == Pos::kNoun) continue;
        out.why = "WordNet: a less frequent sense, " + std::string(h.opposite ? "the opposite of \"" : "of \"") +
                  h.via + "\"";
        return out;
      }
    }
  }
  return {};
}

}  // namespace meo::llm::nlp
