#include "meo/core/rig/canonical_body.hpp"

namespace meo::canonical {

const std::array<int, kJointCount> kParents = {-1, 0, 0, 0, 1,  2,  3,  4,  5,  6,  7,
                                               8,  9, 9, 9, 12, 13, 14, 16, 17, 18, 19};

const std::array<const char*, kJointCount> kNames = {
    "pelvis",     "left_hip",    "right_hip",    "spine1",     "left_knee",     "right_knee",
    "spine2",     "left_ankle",  "right_ankle",  "spine3",     "left_foot",     "right_foot",
    "neck",       "left_collar", "right_collar", "head",       "left_shoulder", "right_shoulder",
    "left_elbow", "right_elbow", "left_wrist",   "right_wrist"};

Vec3 template_direction(int joint) {
  switch (joint) {
    case kPelvis:
      return Vec3::Zero();
    case kLeftHip:
      return Vec3(0.6, -1, 0).normalized();
    case kRightHip:
      return Vec3(-0.6, -1, 0).normalized();
    case kLeftKnee:
    case kRightKnee:
    case kLeftAnkle:
    case kRightAnkle:
      return Vec3(0, -1, 0);
    case kLeftFoot:
    case kRightFoot:
      return Vec3(0, -0.4, 1).normalized();
    case kLeftCollar:
      return Vec3(0.7, 1, 0).normalized();
    case kRightCollar:
      return Vec3(-0.7, 1, 0).normalized();
    case kLeftShoulder:
    case kLeftElbow:
    case kLeftWrist:
      return Vec3(1, 0, 0);
    case kRightShoulder:
    case kRightElbow:
    case kRightWrist:
      return Vec3(-1, 0, 0);
    default:
      return Vec3(0, 1, 0);  // spine, neck, head
  }
}

int find_joint(const std::string& name) {
  for (int j = 0; j < kJointCount; ++j) {
    if (name == kNames[static_cast<size_t>(j)]) return j;
  }
  return -1;
}

bool is_canonical_skeleton(const Skeleton& skeleton) {
  if (skeleton.joint_count() != kJointCount) return false;
  for (int j = 0; j < kJointCount; ++j) {
    if (skeleton.joint(j).name != kNames[static_cast<size_t>(j)]) return false;
  }
  return true;
}

int mirror(int joint) {
  const std::string n = kNames[static_cast<size_t>(joint)];
  if (n.rfind("left_", 0) == 0) return find_joint("right_" + n.substr(5));
  if (n.rfind("right_", 0) == 0) return find_joint("left_" + n.substr(6));
  return joint;
}

}  // namespace meo::canonical
