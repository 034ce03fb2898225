// The GBNF grammar of the program form (docs/NATURAL_LANGUAGE.md, "The LLM translator"), for servers that
// constrain output with a grammar rather than a JSON schema (llama.cpp's server takes it as the
// request's "grammar"). It is generated from the JSON schema of meo/llm/program_schema.hpp, itself
// generated from the vocabulary, so the three cannot disagree: the same object, its properties in
// the schema's order, every word an enum literal.
#pragma once

#include <string>

namespace meo::llm {

// A JSON schema of the subset program_schema_json() uses (objects with every property required and
// no others, anyOf, string enums, string, integer, boolean, null, arrays, "$ref" into "$defs") as
// GBNF, its start rule "root". Throws std::invalid_argument on a construct outside that subset.
std::string schema_to_gbnf(const std::string& schema_json);

// schema_to_gbnf(program_schema_json()), made once.
const std::string& program_grammar_gbnf();

}  // namespace meo::llm
