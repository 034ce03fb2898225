// BVH writer: the skeleton's own hierarchy and channel layouts, rotations converted to Euler
// angles in each joint's channel order, lengths in the chosen unit.
#pragma once

#include <string>

#include "meo/core/motion.hpp"
#include "meo/core/status.hpp"

namespace meo {

struct BvhWriteOptions {
  // Metres per file unit. 0 = the unit the motion was read in (Motion::source_unit_scale()); otherwise
  // within [min_unit_scale, max_unit_scale] (meo/core/limits.hpp).
  double unit_scale = 0.0;
};

// The BVH text. Refuses (nothing is written) a value that is not finite in the chosen unit (kInvalidArgument
// naming the frame, joint and channel), a unit scale or frame rate outside its limits, and a text past the
// bvh_output_bytes limit (kOutOfRange; docs/LIMITS.md). The hierarchy is written without recursion and its
// indentation stops growing at depth 32, so any depth of chain writes in linear time and space.
Expected<std::string> write_bvh_text(const Motion& motion, const BvhWriteOptions& options = {});

// write_bvh_text's text, or "" when it refuses (call write_bvh_text for the reason).
std::string write_bvh_string(const Motion& motion, const BvhWriteOptions& options = {});

// Writes to a temporary file next to `path` and renames it into place, so a failed write never
// leaves a half-written file where the user's file was. Errors: kIoError naming the path, and
// write_bvh_text's refusals (then no file is touched).
Status write_bvh_file(const Motion& motion, const std::string& path, const BvhWriteOptions& options = {});

}  // namespace meo
