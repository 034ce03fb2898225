// The spelling step of the tokens stage (docs/NATURAL_LANGUAGE.md, "The notes reader"): the words
// no library should change, and hunspell's corrections of the others, ranked against meo's words.
#include "notes_spelling.hpp"

#include <algorithm>
#include <cctype>
#include <map>
#include <mutex>

#include "nlp/concepts.hpp"
#include "nlp/nlp.hpp"
#include "rule_words.hpp"

namespace meo::llm::detail {
// Function words and fillers that no library should turn into something else.
bool keep_as_is(const std::string& x) {
  static const char* const kKeep[] = {
      "the", "a", "an", "and", "or", "but", "not", "no", "dont", "doesnt", "isnt", "its", "it", "he", "she", "they",
      "his", "her", "their", "him", "them", "you", "your", "we", "our", "this", "that", "these", "those", "is", "are",
      "was", "were", "be", "been", "being", "to", "of", "for", "with", "on", "at", "in", "by", "from", "so", "too",
      "very", "just", "please", "can", "could", "should", "would", "will", "must", "make", "get", "let", "do", "does",
      "did", "have", "has", "had", "some", "any", "all", "more", "less", "much", "many", "like", "as", "than", "then",
      "when", "while", "if", "there", "here", "what", "which", "who", "how", "why", "where", "way", "bit", "lot",
      "thing", "guy", "person", "character", "one", "ok", "okay", "yeah", "hmm", "um", "uh", "now", "again", "also",
      "well", "really", "still", "need", "needs", "want", "wants", "try", "think", "looks", "look", "feel", "feels",
      "seems", "little", "kind", "sort", "top", "bottom", "end", "start", "middle", "side", "sides", "front", "peak",
      "beginning", "moment", "time", "frame", "motion", "animation", "clip", "shot", "take", "pose", "part", "whole",
      "give", "gives", "go", "goes", "put", "got", "see", "say", "tell", "use", "come", "comes", "show", "shows",
      "seem", "find", "work", "works",
      // Movements the MEOs cannot express stay as said, so that the grammar refuses them by name
      // (docs/NATURAL_LANGUAGE.md, "What the rule translator understands").
      "twist", "twists", "turn", "turns", "spin", "spins", "rotate", "roll", "rolls", "wind", "flip", "blink", "wink",
      "smile", "frown", "breathe", "stretch", "stretches",
      // Read by the bounce emitter (rule_phases.cpp).
      "bounce", "bouncy", "bouncier", "bouncing", "springy", "springier",
      // Read by the grammar's own rules for knees and elbows ("relaxed" = bent).
      "relax", "relaxes",
      // Depth words, which the negation stage turns round ("not so deep" -> shallower).
      "deep", "deeper", "shallow", "shallower", "short", "shorter",
      // Negations as the tokenizer writes them (no apostrophe), not misspellings.
      "shouldnt", "wouldnt", "couldnt", "didnt", "wasnt", "werent", "arent", "cant", "wont", "aint", "doesnt", "isnt",
      "dont"};
  for (const char* k : kKeep)
    if (x == k) return true;
  return false;
}

// The grammar's words under four letters (its vocabulary list keeps longer words only).
static bool short_grammar_word(const std::string& x) {
  static const char* const kShort[] = {"arm", "leg", "hip", "bow", "low", "hop", "jab", "top", "end", "out", "up",
                                       "run", "toe", "fix", "nod", "dip", "hit", "set", "lay", "sit", "far", "off"};
  for (const char* k : kShort)
    if (x == k) return true;
  return keep_as_is(x);
}

bool letters_only(const std::string& x);

bool is_limb_word(const std::string& x) {
  for (const char* k : {"hand", "hands", "arm", "arms", "fist", "fists", "wrist", "wrists"})
    if (x == k) return true;
  return false;
}

// A word the grammar reads as it is: one of its words, or one with an ending that hunspell (when
// loaded) knows as a word ("lifts", not "lesss").
bool reads_as_is(const std::string& x) {
  const auto& g = grammar_words();
  if (std::binary_search(g.begin(), g.end(), x) || short_grammar_word(x)) return true;
  static const bool speller = nlp::speller_ready(grammar_words());
  return grammar_form(x) && (!speller || nlp::spelled_right(x));
}

bool letters_only(const std::string& x) {
  return !x.empty() &&
         std::all_of(x.begin(), x.end(), [](char c) { return std::islower(static_cast<unsigned char>(c)) != 0; });
}

// Snowball stem -> the shortest grammar word with that stem.
const std::map<std::string, std::string>& stems_of_grammar() {
  static const std::map<std::string, std::string> m = [] {
    std::map<std::string, std::string> out;
    for (const std::string& g : grammar_words()) {
      if (!letters_only(g)) continue;
      const std::string s = nlp::stem(g);
      auto it = out.find(s);
      if (it == out.end() || g.size() < it->second.size()) out[s] = g;
    }
    return out;
  }();
  return m;
}

std::vector<std::string> split_words(const std::string& s) {
  std::vector<std::string> out;
  std::string cur;
  for (char c : s) {
    if (c == ' ') {
      if (!cur.empty()) out.push_back(cur);
      cur.clear();
    } else {
      cur += c;
    }
  }
  if (!cur.empty()) out.push_back(cur);
  return out;
}

// Is `x` what `s` is with letters left out ("fastr" in "faster", "hed" in "head")?
static bool dropped_letters(const std::string& x, const std::string& s) {
  size_t i = 0;
  for (char c : s)
    if (i < x.size() && x[i] == c) ++i;
  return i == x.size() && s.size() > x.size();
}

// How well a hunspell suggestion fits: 0 not at all; else 2 when the grammar reads every word of it
// (1 when they are only common English or WordNet lemmas), plus 2 when the note only left letters
// out ("fastr" for "faster", "hed" for "head"), plus 1 when it only ran words together ("alot");
// the first of equals wins.
static int fit(const std::string& x, const std::string& low) {
  bool grammar = true, known = true;
  for (const std::string& p : split_words(low)) {
    const bool g = grammar_form(p) || short_grammar_word(p);
    grammar = grammar && g;
    known = known && (g || known_word(p) || !nlp::base_forms(p, nlp::Pos::kAdj).empty() ||
                      !nlp::base_forms(p, nlp::Pos::kVerb).empty() || !nlp::base_forms(p, nlp::Pos::kNoun).empty());
  }
  if (!known) return 0;
  const bool dropped = dropped_letters(x, low) && (grammar || x.size() >= 4);  // not "teh" -> "teth"
  // Words run together ("alot" -> "a lot", not "allot"): the suggestion is the note's own letters.
  std::string letters = low;
  letters.erase(std::remove(letters.begin(), letters.end(), ' '), letters.end());
  const bool joined = letters == x && low.find(' ') != std::string::npos;
  return (dropped ? 2 : 0) + (grammar ? 2 : 1) + (joined ? 1 : 0);
}

// hunspell's correction of a misspelt word: a doubled last letter dropped ("lesss", "bendd"), else
// the best fitting of its first sixteen suggestions (a word, or words: "alittle" -> "a little"); ""
// when hunspell knows the word or has nothing that fits.
static std::string corrected_uncached(const std::string& x) {
  if (nlp::spelled_right(x) || known_word(x)) return "";
  if (x.size() > 3 && x[x.size() - 1] == x[x.size() - 2]) {
    const std::string y = x.substr(0, x.size() - 1);
    if (grammar_form(y) || short_grammar_word(y)) return y;
  }
  std::string best;
  int best_fit = 0;
  for (const std::string& s : nlp::suggestions(x, 16)) {
    std::string low;
    bool ok = true;
    for (char c : s) {
      const unsigned char u = static_cast<unsigned char>(c);
      ok = ok && (std::isalpha(u) || c == ' ');
      low += static_cast<char>(std::tolower(u));
    }
    if (!ok || low.empty()) continue;
    const int f = fit(x, low);
    if (f > best_fit) {
      best = low;
      best_fit = f;
    }
  }
  return best;
}

// "lft the arm": the best-fitting suggestion that is a verb in its base form the grammar reads (an
// order starts with its verb), or "".
std::string corrected_as_verb(const std::string& x) {
  if (nlp::spelled_right(x) || known_word(x)) return "";
  std::string best;
  int best_fit = 0;
  for (const std::string& s : nlp::suggestions(x, 16)) {
    std::string low;
    for (char c : s) low += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    const auto bases = nlp::base_forms(low, nlp::Pos::kVerb);
    if (!grammar_form(low) || bases.empty() || bases[0] != low) continue;
    const int f = 2 * fit(x, low) + (low[0] == x[0] ? 1 : 0);  // of equal fits, the one starting as said
    if (f > best_fit) {
      best = low;
      best_fit = f;
    }
  }
  return best;
}

// corrected(), remembered per process: hunspell's suggestion search is the slowest step of a note,
// and a note read whole and then clause by clause asks for the same words again.
std::string corrected(const std::string& x) {
  static std::mutex mu;
  static std::map<std::string, std::string> cache;
  {
    std::lock_guard<std::mutex> lock(mu);
    const auto it = cache.find(x);
    if (it != cache.end()) return it->second;
  }
  std::string fix = corrected_uncached(x);
  std::lock_guard<std::mutex> lock(mu);
  if (cache.size() < 4096) cache[x] = fix;
  return fix;
}
}  // namespace meo::llm::detail
