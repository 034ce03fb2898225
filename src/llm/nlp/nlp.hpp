// The notes reader's language libraries (docs/NATURAL_LANGUAGE.md, "The language libraries"):
// hunspell for misspellings, Snowball for inflections, WordNet 3.0 for words outside the grammar's
// lists. Each is opened on first use with dlopen (or, for WordNet, by reading its database files),
// once per process, never at start-up and never as a link-time dependency of libmeo.so or the CLI.
// A missing library or data file leaves that piece out: its function returns "nothing found" and
// the log says so once. Every function is thread-safe and deterministic. Private to src/llm.
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace meo::llm::nlp {

// ---- hunspell (hunspell_lib.cpp) ----
// True when hunspell and the en_US dictionary loaded (meo's vocabulary is added as its own
// dictionary on first use: every word of `extra`, given by the first caller).
bool speller_ready(const std::vector<std::string>& extra);
// Gives meo's vocabulary (the first call wins) without opening hunspell: the first spelled_right()
// or suggestions() opens it then, with these words added.
void set_speller_vocabulary(const std::vector<std::string>& extra);
// Whether hunspell knows `word` (false when it is not loaded).
bool spelled_right(const std::string& word);
// hunspell's suggestions for `word`, best first, at most `max` (none when it is not loaded).
std::vector<std::string> suggestions(const std::string& word, size_t max = 8);

// ---- Snowball (stemmer_lib.cpp) ----
// The English (Porter 2) stem of a lower-case word; the word itself when Snowball is missing.
std::string stem(const std::string& word);
bool stemmer_ready();

// ---- WordNet 3.0 (wordnet.cpp) ----
enum class Pos { kNoun, kVerb, kAdj, kAdv };
struct Synset {
  Pos pos = Pos::kNoun;
  long offset = -1;
  std::vector<std::string> words;  // lemmas, lower case, '_' between words of a collocation
  // Pointers: '@' hypernym, '!' antonym (of a lemma), '&' similar to, '+' derivation, '^' also see,
  // '\\' pertainym / derived from; each with its target synset.
  struct Pointer {
    std::string symbol;
    Pos pos = Pos::kNoun;
    long offset = -1;
  };
  std::vector<Pointer> pointers;
  std::string gloss;
};
bool wordnet_ready();
// The base forms of `word` as `pos` (WordNet's morphy: the exception lists, then the detachment
// rules), each one WordNet has; the word itself first when it is a lemma.
std::vector<std::string> base_forms(const std::string& word, Pos pos);
// The synsets of lemma `lemma` as `pos`, most frequent sense first, at most `max`.
std::vector<Synset> synsets(const std::string& lemma, Pos pos, size_t max = 6);
// The synset at `offset` of `pos`' data file (an empty one when it cannot be read).
Synset synset_at(Pos pos, long offset);
// Whether a sense of `lemma` is a kind of `ancestor`: among its first `senses` senses and their
// hypernyms up to `max_steps` steps (at most `breadth` synsets a step), one whose words hold
// `ancestor`; steps below `min_step` do not count ("stare" -> "look" is one step).
bool reaches_hypernym(const std::string& lemma, Pos pos, const std::string& ancestor, size_t senses, int max_steps,
                      size_t breadth, int min_step = 0);

// ---- link-grammar (link_grammar_lib.cpp) ----
// One parsed word: its text without link-grammar's subscript ("looks.v" -> "looks") and the
// subscript's first letter ('v' verb, 'n' noun, 'a' adjective, 'e' adverb, 'g' gerund, 0 none, '?'
// a word the parse left out). Index 0 is LEFT-WALL, the last may be RIGHT-WALL.
struct ParsedWord {
  std::string word;
  char tag = 0;
};
struct ParsedLink {
  std::string label;  // "Ss", "Pa", "I*d", "MVa", ...
  int left = 0, right = 0;
};
struct Parse {
  std::vector<ParsedWord> words;
  std::vector<ParsedLink> links;
};
// True when link-grammar and its English dictionary loaded.
bool parser_ready();
// The first linkage of `sentence` (words separated by single spaces), or nothing: over
// `max_words` words, no parse with at most `max_null` words left out, or the parser missing.
std::optional<Parse> parse_sentence(const std::string& sentence, size_t max_words = 12, int max_null = 1);

// What the libraries here loaded: "hunspell 1.7 (en_US + meo), Snowball english, WordNet 3.0" or
// which are missing.
std::string libraries_summary();

}  // namespace meo::llm::nlp
