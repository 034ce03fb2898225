// BVH writer: the skeleton's own hierarchy and channel layouts, rotations converted to Euler
// angles in each joint's channel order, lengths in the chosen unit.
#pragma once

#include <string>

#include "meo/core/motion.hpp"
#include "meo/core/status.hpp"

namespace meo {

struct BvhWriteOptions {
  // Metres per file unit. 0 = the unit the motion was read in (Motion::source_unit_scale()).
  double unit_scale = 0.0;
};

std::string write_bvh_string(const Motion& motion, const BvhWriteOptions& options = {});

// Writes to a temporary file next to `path` and renames it into place, so a failed write never
// leaves a half-written file where the user's file was. Errors: kIoError naming the path.
Status write_bvh_file(const Motion& motion, const std::string& path, const BvhWriteOptions& options = {});

}  // namespace meo
