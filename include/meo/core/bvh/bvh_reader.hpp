// BVH reader. Accepts any channel order per joint, position channels on any joint (their values
// replace the rest offset, as the Bandai rig needs), End Sites (kept as channel-less joints named
// "<parent>_End"), and converts lengths to metres. Every problem is reported with the file name,
// the line and what was expected; nothing is silently zeroed.
#pragma once

#include <string>
#include <string_view>

#include "meo/core/motion.hpp"
#include "meo/core/status.hpp"

namespace meo {

// Every size the file declares is checked against the process-wide limits (meo/core/limits.hpp,
// docs/LIMITS.md) before anything is allocated: frames, joints, channels, frames x joints; numbers
// must be finite and within the bvh_value limit, the frame rate within [min_fps, max_fps].
struct BvhReadOptions {
  // Metres per file unit. 0 = detect from the skeleton's size (see detect_unit_scale); otherwise
  // within [min_unit_scale, max_unit_scale].
  double unit_scale = 0.0;
  // Frame rate to use instead of the header's Frame Time (some files state it wrongly).
  // 0 = use the header.
  double fps_override = 0.0;
  // Files declaring more frames than this are rejected before anything is allocated.
  // 0 = the process-wide frames limit (limits().frames).
  int max_frames = 0;
};

// Reads a BVH file. Errors name the file and line: kIoError when it cannot be read, kParseError
// for malformed content.
Expected<Motion> read_bvh_file(const std::string& path, const BvhReadOptions& options = {});

// Same, from text in memory; `name` is used in messages.
Expected<Motion> read_bvh_string(std::string_view text, const BvhReadOptions& options = {},
                                 const std::string& name = "<memory>");

// Metres per unit for a skeleton whose offsets are in file units. It picks, among metres,
// centimetres, millimetres, inches and CMU units (0.056444 m), the one that makes the skeleton's
// longest leaf-to-leaf path (a pose-independent size, about 1.9 m for an adult) most plausible.
double detect_unit_scale(const Skeleton& skeleton_in_file_units);

// Parses a unit name ("m", "cm", "mm", "inch", "cmu") or a positive number of metres per unit.
// Returns 0 for anything else.
double parse_unit_scale(const std::string& text);

}  // namespace meo
