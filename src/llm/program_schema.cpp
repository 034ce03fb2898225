// The structured-output schema of meo/llm/program_schema.hpp, generated from the vocabulary.
#include "meo/llm/program_schema.hpp"

#include <algorithm>
#include <nlohmann/json.hpp>

#include "meo/core/program/vocabulary.hpp"

namespace meo::llm {
namespace {

// Ordered: the schema's property order is the order a constrained model writes in.
using json = nlohmann::ordered_json;
using program::OpKind;

json words(const std::vector<std::string>& list) { return {{"type", "string"}, {"enum", list}}; }

json nullable(json schema) { return {{"anyOf", json::array({std::move(schema), {{"type", "null"}}})}}; }

json object(const json& properties) {
  json required = json::array();
  for (auto it = properties.begin(); it != properties.end(); ++it) required.push_back(it.key());
  return {{"type", "object"}, {"properties", properties}, {"required", required}, {"additionalProperties", false}};
}

// Every direction the operator accepts for any of its joints.
std::vector<std::string> all_directions(OpKind kind) {
  std::vector<std::string> out;
  for (const std::string& joint : program::editable_joints(kind)) {
    for (const std::string& d : program::directions_for(kind, joint)) {
      if (std::find(out.begin(), out.end(), d) == out.end()) out.push_back(d);
    }
  }
  return out;
}

json time_schema() {
  json branches = json::array();
  // No "minimum" or "pattern" anywhere: OpenAI's strict mode refused them until 2025 and some
  // grammar back ends still do; the validator checks the values instead.
  branches.push_back(object({{"fn", words({"at_frame"})}, {"frame", {{"type", "integer"}}}}));
  branches.push_back(object({{"fn", words({"at_global_moment"})}, {"moment", words(program::global_moments())}}));
  branches.push_back(
      object({{"fn", words({"when_joint", "as_joint", "before_joint", "after_joint"})},
              {"joint", words(program::joint_names())},
              {"moment", words(program::joint_moments())},
              {"is_verb", nullable({{"type", "boolean"}})},
              // "all", "playhead" or the nth occurrence, 1-based.
              {"occurrence",
               {{"anyOf", json::array({words({"all", "playhead"}), {{"type", "integer"}}, {{"type", "null"}}})}}}}));
  branches.push_back(object({{"fn", words({"get_current_frame"})}}));
  return {{"anyOf", branches}};
}

json op_schema() {
  const json time = {{"$ref", "#/$defs/time"}};
  const json end = nullable(time);
  const json amount = nullable(words(program::amounts()));
  json branches = json::array();
  for (OpKind k : {OpKind::kRotate, OpKind::kTranslate}) {
    branches.push_back(object({{"op", words({k == OpKind::kRotate ? "rotate" : "translate"})},
                               {"joint", words(program::editable_joints(k))},
                               {"direction", words(all_directions(k))},
                               {"amount", amount},
                               {"time", time}}));
  }
  branches.push_back(object({{"op", words({"relative_translate"})},
                             {"joint", words(program::editable_joints(OpKind::kRelativeTranslate))},
                             {"target", words(program::targets_for(OpKind::kRelativeTranslate))},
                             {"direction", words(all_directions(OpKind::kRelativeTranslate))},
                             {"amount", amount},
                             {"start", time},
                             {"end", end}}));
  branches.push_back(object({{"op", words({"fix_joint"})},
                             {"joint", words(program::editable_joints(OpKind::kFixJoint))},
                             {"location", words(program::targets_for(OpKind::kFixJoint))},
                             {"start", time},
                             {"end", end}}));
  branches.push_back(object({{"op", words({"change_speed"})},
                             {"speed", words(program::speeds())},
                             {"amount", amount},
                             {"start", time},
                             {"end", end}}));
  return {{"anyOf", branches}};
}

}  // namespace

std::string program_schema_json() {
  const json motion = nullable({{"type", "string"}});  // "motion_N"
  // "reasoning" first: a model writing in schema order thinks before it commits to a program.
  json schema = object({{"reasoning", {{"type", "string"}}},
                        {"kind", words({"program", "undo", "restore", "not_understood", "question"})},
                        {"message", nullable({{"type", "string"}})},
                        {"load", motion},
                        {"save", motion},
                        {"ops", {{"type", "array"}, {"items", op_schema()}}}});
  schema["$defs"] = {{"time", time_schema()}};
  return schema.dump();
}

std::string program_response_format_json() {
  json rf = {{"type", "json_schema"},
             {"json_schema", {{"name", "meo_edit"}, {"strict", true}, {"schema", json::parse(program_schema_json())}}}};
  return rf.dump();
}

std::string program_schema_notes() {
  return "Answer with one JSON object (the response schema): \"reasoning\" first (restate the motion and the edit, "
         "the joints, the timing, whether the edit is a verb), then \"kind\". For an edit, kind \"program\" with "
         "\"load\", \"save\" and \"ops\", each op the JSON form of one do_ call: {\"op\":\"rotate\",\"joint\":..., "
         "\"direction\":...,\"amount\":...,\"time\":{\"fn\":\"when_joint\",\"joint\":...,\"moment\":..., "
         "\"is_verb\":false,\"occurrence\":null}}; interval ops (relative_translate, fix_joint, change_speed) take "
         "\"start\" and \"end\". For undo, or going back to an earlier motion, kind \"undo\" or \"restore\" with "
         "\"load\" the motion to go back to, \"save\" the next motion and no ops. If the instruction cannot be "
         "written with this API, kind \"not_understood\" with the reason in \"message\"; to ask the user, kind "
         "\"question\" with the question in \"message\".";
}

}  // namespace meo::llm
