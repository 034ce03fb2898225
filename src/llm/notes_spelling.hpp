// The spelling step of the tokens stage (docs/NATURAL_LANGUAGE.md, "The notes reader"): which words
// stay as they are, and the hunspell correction of the rest, read against meo's vocabulary.
// Private to src/llm.
#pragma once

#include <map>
#include <string>
#include <vector>

namespace meo::llm::detail {

bool keep_as_is(const std::string& x);
bool is_limb_word(const std::string& x);
bool reads_as_is(const std::string& x);
bool letters_only(const std::string& x);
const std::map<std::string, std::string>& stems_of_grammar();
std::vector<std::string> split_words(const std::string& s);
// The word hunspell suggests that meo reads ("" when none): as a verb, or as any word.
std::string corrected_as_verb(const std::string& x);
std::string corrected(const std::string& x);

}  // namespace meo::llm::detail
