// The JSON form an LLM answers in when the server supports structured output (issue 30;
// docs/NATURAL_LANGUAGE.md, "The LLM translator"): a JSON Schema generated from the vocabulary the validator
// checks against (meo/core/program/vocabulary.hpp), so the words a model may use and the words the
// validator accepts cannot disagree. One object:
//   {"reasoning": "...", "kind": "program" | "undo" | "restore" | "not_understood" | "question",
//    "message": "the reason or the question" | null, "load": "motion_N" | null,
//    "save": "motion_M" | null, "ops": [ one anyOf branch per operator ]}
// Ops and times are the program JSON of meo/core/program/program_json.hpp, with null for every
// optional field (strict schemas require every property).
#pragma once

#include <string>

namespace meo::llm {

// The schema itself (a JSON object, as text).
std::string program_schema_json();

// The request's "response_format": {"type":"json_schema","json_schema":{"name":"meo_edit",
// "strict":true,"schema":...}}.
std::string program_response_format_json();

// What the system message says about the JSON form when the schema is sent.
std::string program_schema_notes();

}  // namespace meo::llm
