// The canonical 22-joint body every rig is mapped to: SMPL topology and joint order, Y up,
// facing +Z, +X is the character's left, T-pose rest, this character's own bone lengths.
#pragma once

#include <array>
#include <string>

#include "meo/core/math/rotation.hpp"
#include "meo/core/skeleton.hpp"

namespace meo::canonical {

enum JointId : int {
  kPelvis = 0,
  kLeftHip,
  kRightHip,
  kSpine1,
  kLeftKnee,
  kRightKnee,
  kSpine2,
  kLeftAnkle,
  kRightAnkle,
  kSpine3,
  kLeftFoot,
  kRightFoot,
  kNeck,
  kLeftCollar,
  kRightCollar,
  kHead,
  kLeftShoulder,
  kRightShoulder,
  kLeftElbow,
  kRightElbow,
  kLeftWrist,
  kRightWrist,
};

constexpr int kJointCount = 22;

// Parent of each joint (-1 for the pelvis); parents precede children.
extern const std::array<int, kJointCount> kParents;
// snake_case names, e.g. "left_knee".
extern const std::array<const char*, kJointCount> kNames;

// Direction of the bone from the parent to this joint in the T-pose rest (unit length; zero
// for the pelvis).
Vec3 template_direction(int joint);

// Index of a canonical joint name, or -1.
int find_joint(const std::string& name);

// Whether `skeleton` is the canonical body's: its 22 joints, named and ordered as kNames (a motion
// meo retargeted and saved, read back). Hosts open a session on such a motion as canonical.
bool is_canonical_skeleton(const Skeleton& skeleton);

// The joint on the other side (left <-> right); the joint itself for the spine and head.
int mirror(int joint);

}  // namespace meo::canonical
