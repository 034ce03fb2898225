// The notes reader's first stage (docs/NATURAL_LANGUAGE.md, "The notes reader"): the words of a
// note as the grammar reads them. Private to src/llm.
#pragma once

#include <string>
#include <vector>

namespace meo::llm::detail {

// Each word the grammar does not read, in order: a Snowball inflection of a grammar word
// ("hunching" -> "hunch"), hunspell's correction of a misspelling to a grammar word ("sholdr" ->
// "shoulder"), or WordNet's concept for an unseen word ("fold" -> "bend", "sword" -> "hand"). Every
// replacement other than an inflection is appended to `notes` as an assumption ("read "fold" as
// "bend" (WordNet: a sense of "bend")"). At most 64 words are looked up; the others stay.
// A noun with no meaning of its own here is tried in the sense the `context` words name
// ("the blade" in swordplay: the sword, the hand).
// "a slow dolly in": a speed said of a made thing that is no prop of the body is that thing's, not
// the motion's; the clause is left out (`notes` gets a line for it).
std::vector<std::string> without_things_speed(const std::vector<std::string>& words, std::vector<std::string>* notes);

std::vector<std::string> read_tokens(const std::vector<std::string>& words, std::vector<std::string>* notes,
                                     const std::vector<std::string>& context = {});

// Whether `x` is a function word, filler or a movement the MEOs cannot express ("twist", "spin"):
// words no library turns into something else.
bool keeps_its_word(const std::string& x);

}  // namespace meo::llm::detail
