// Rig maps: which joint of a source skeleton plays each canonical joint. Built-in maps cover the
// rigs in the CMU data (cc, daz, cmu31), the Bandai rig, Mixamo and SMPL names; anything else
// can be described in a small JSON file. Names are matched case-insensitively after dropping a
// namespace prefix ("mixamorig:Hips" matches "Hips").
#pragma once

#include <array>
#include <string>
#include <vector>

#include "meo/core/rig/canonical_body.hpp"
#include "meo/core/skeleton.hpp"
#include "meo/core/status.hpp"

namespace meo {

struct RigMap {
  std::string name;
  // Candidate source names per canonical joint, first match wins; empty = not provided by the
  // rig (its position is interpolated between mapped neighbours).
  std::array<std::vector<std::string>, canonical::kJointCount> candidates;
};

// A map resolved against one skeleton.
struct ResolvedRigMap {
  std::string name;
  std::array<int, canonical::kJointCount> source_joint{};  // -1 = not mapped
  int mapped_count() const;
};

// Canonical joints a rig must provide for retargeting to be possible.
const std::vector<int>& required_canonical_joints();

const std::vector<RigMap>& builtin_rig_maps();

// Finds a built-in map by name ("cc", "daz", "cmu31", "bandai", "mixamo", "smpl").
// Errors: kInvalidArgument listing the known names.
Expected<RigMap> builtin_rig_map(const std::string& name);

// Reads a JSON rig map:
//   {"format": "meo-rig-map", "version": 1, "name": "my_rig",
//    "joints": {"pelvis": "Hips", "left_hip": ["LeftUpLeg", "L_Thigh"], ...}}
// Errors name the file and the bad field.
Expected<RigMap> read_rig_map_json(const std::string& path);
Expected<RigMap> parse_rig_map_json(const std::string& text, const std::string& name = "<memory>");

// Resolves `map` against `skeleton`. Errors: kRigError naming the required canonical joints
// that could not be found.
Expected<ResolvedRigMap> resolve_rig_map(const RigMap& map, const Skeleton& skeleton);

// Tries every built-in map and returns the one that resolves with the most joints. Errors:
// kRigError naming the canonical joints the closest map could not find and some of the
// skeleton's joint names, so the user can write a JSON map.
Expected<ResolvedRigMap> detect_rig(const Skeleton& skeleton);

}  // namespace meo
