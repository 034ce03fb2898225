// Too much and too little (docs/NATURAL_LANGUAGE.md, "The notes reader"): "too <word>" read as the
// opposite of the word's WordNet concept, "not enough" as more, a lean that goes too far, an early
// change. Private to src/llm; the negation and description stages use them.
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace meo::llm::detail {

bool not_enough(const std::vector<std::string>& clause, std::vector<std::string>* out);
void read_excess(std::vector<std::string>* words, std::vector<std::string>* said);
std::optional<std::vector<std::string>> read_early(const std::vector<std::string>& w, std::vector<std::string>* said);
void drop_degree(std::vector<std::string>* out, size_t i);

}  // namespace meo::llm::detail
