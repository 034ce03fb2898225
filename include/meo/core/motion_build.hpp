// Building a Motion from caller arrays (the in-memory motions of include/meo/meo_motion.h):
// validation of a skeleton description (names, parents, rest offsets, units, rest rotations) and
// of per-frame quaternions and root translations, then a Skeleton whose joints save as BVH.
// Every error is kInvalidArgument and names the array (as the C API calls it: "parents",
// "local_rotations", ...) and, for values, the frame and joint.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "meo/core/motion.hpp"
#include "meo/core/status.hpp"

namespace meo {

// The sizes of a built motion are bounded by the process-wide limits (include/meo/core/limits.hpp:
// joints, frames, frame_joints, min_fps/max_fps).
// A quaternion whose length is within this of 1 is normalised; further away it is rejected.
inline constexpr double kBuildUnitTolerance = 1e-3;

// Pointer + element count; `data` may be null only when `size` is 0.
template <typename T>
struct ArrayRef {
  const T* data = nullptr;
  size_t size = 0;
};

struct MotionArrays {
  int64_t joint_count = 0;
  const char* const* names = nullptr;      // joint_count names
  const int32_t* parents = nullptr;        // joint_count parents
  const double* rest_offsets = nullptr;    // joint_count * 3, source units
  const double* rest_rotations = nullptr;  // optional: joint_count * 4 (x, y, z, w)
  double unit_scale = 1.0;                 // metres per source unit; 0 = 1
  double fps = 30.0;
  int64_t frame_count = 0;
  ArrayRef<double> local_rotations;    // frame_count * joint_count * 4 (x, y, z, w)
  ArrayRef<double> root_translations;  // frame_count * 3, source units
};

// Validates `a` and builds the motion (lengths in metres, source_unit_scale = unit_scale).
// Channels: the root Xposition Yposition Zposition Zrotation Xrotation Yrotation, other joints
// Zrotation Xrotation Yrotation, except End Sites (see is_end_site_name below), which have none.
// Local rotation of joint j = rest_rotations[j] * local_rotations[f, j] (normalised).
Expected<Motion> build_motion(const MotionArrays& a);

// Reads a quaternion (x, y, z, w) from 4 doubles: finite and within kBuildUnitTolerance of unit
// length, normalised (kept bit for bit when its squared length is exactly 1). On failure returns
// false and `problem` says why ("is not finite", "has length 1.5, not 1").
bool unit_quaternion(const double* xyzw, Quat* out, std::string* problem);

// joint_count rest rotations (x, y, z, w) from `rest_rotations` (argument name in errors).
Expected<std::vector<Quat>> rest_rotations_from(const double* rest_rotations, int joint_count);

// The name meo's BVH reader gives the k-th (1-based) End Site of joint `parent_name`:
// "<parent>_End", then "<parent>_End2", "<parent>_End3", ...
std::string end_site_name(const std::string& parent_name, int k);

}  // namespace meo
