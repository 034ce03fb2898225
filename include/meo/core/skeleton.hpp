// A skeleton: joint names, parents in depth-first order (a parent always precedes its children,
// so forward kinematics is one forward loop), rest offsets in metres, and the channel layout each
// joint had in its source file (kept so a BVH writes back the way it was read).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "meo/core/math/rotation.hpp"

namespace meo {

enum class Channel : uint8_t { kXpos, kYpos, kZpos, kXrot, kYrot, kZrot };

struct Joint {
  std::string name;
  int parent = -1;             // -1 only for the root (index 0)
  Vec3 offset = Vec3::Zero();  // rest translation from the parent, metres
  std::vector<Channel> channels;
  bool end_site = false;  // a BVH "End Site": a position only, no channels

  bool has_translation() const;
  bool has_rotation() const;
};

class Skeleton {
 public:
  Skeleton() = default;

  // Appends a joint; its parent must already exist (or be -1 for the first joint).
  // Returns the new index.
  int add_joint(Joint joint);

  int joint_count() const { return static_cast<int>(joints_.size()); }
  const Joint& joint(int i) const { return joints_[static_cast<size_t>(i)]; }
  Joint& joint(int i) { return joints_[static_cast<size_t>(i)]; }
  const std::vector<Joint>& joints() const { return joints_; }
  int parent(int i) const { return joints_[static_cast<size_t>(i)].parent; }

  // Index of the joint with this exact name, or -1.
  int find(const std::string& name) const;

  // Joints whose local translation is animated (position channels), in joint order. The root is
  // always first when it has position channels.
  const std::vector<int>& translating_joints() const { return translating_; }
  // Slot of joint i in translating_joints(), or -1.
  int translation_slot(int i) const { return translation_slot_[static_cast<size_t>(i)]; }

  // True when joints, parents and channel layouts are the same (offsets may differ).
  bool same_topology(const Skeleton& other) const;

 private:
  std::vector<Joint> joints_;
  std::vector<int> translating_;
  std::vector<int> translation_slot_;
};

}  // namespace meo
