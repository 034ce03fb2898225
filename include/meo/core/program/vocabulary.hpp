// The words a program may use, and which combinations make sense. One table, used by the validator,
// the printer's docs, the LLM prompt and the engine, so they cannot disagree.
#pragma once

#include <string>
#include <vector>

#include "meo/core/program/program.hpp"

namespace meo::program {

// Joint names programs may use (docs/ARCHITECTURE.md, "Data model"), without "ground".
const std::vector<std::string>& joint_names();
// Joints each operator may edit, and the directions it accepts for a given joint.
const std::vector<std::string>& editable_joints(OpKind kind);
std::vector<std::string> directions_for(OpKind kind, const std::string& joint);
// Targets of relative_translate (joints + "ground") and locations of fix_joint (+ "in_place").
std::vector<std::string> targets_for(OpKind kind);
const std::vector<std::string>& speeds();
const std::vector<std::string>& amounts();
const std::vector<std::string>& global_moments();
const std::vector<std::string>& joint_moments();

bool contains(const std::vector<std::string>& list, const std::string& word);
// "a, b or c" for error messages.
std::string join_words(const std::vector<std::string>& words);

// The canonical body joint (canonical::JointId) an MEO joint name stands for, or -1.
int canonical_joint(const std::string& meo_joint);

}  // namespace meo::program
