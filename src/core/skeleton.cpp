#include "meo/core/skeleton.hpp"

#include <algorithm>
#include <cassert>

namespace meo {

bool Joint::has_translation() const {
  return std::any_of(channels.begin(), channels.end(), [](Channel c) { return c <= Channel::kZpos; });
}

bool Joint::has_rotation() const {
  return std::any_of(channels.begin(), channels.end(), [](Channel c) { return c >= Channel::kXrot; });
}

int Skeleton::add_joint(Joint joint) {
  assert(joint.parent < joint_count());
  assert(joints_.empty() == (joint.parent < 0));
  const int index = joint_count();
  const bool translates = joint.has_translation();
  joints_.push_back(std::move(joint));
  translation_slot_.push_back(translates ? static_cast<int>(translating_.size()) : -1);
  if (translates) translating_.push_back(index);
  return index;
}

int Skeleton::find(const std::string& name) const {
  for (int i = 0; i < joint_count(); ++i) {
    if (joints_[static_cast<size_t>(i)].name == name) return i;
  }
  return -1;
}

bool Skeleton::same_topology(const Skeleton& other) const {
  if (other.joint_count() != joint_count()) return false;
  for (int i = 0; i < joint_count(); ++i) {
    const Joint& a = joint(i);
    const Joint& b = other.joint(i);
    if (a.name != b.name || a.parent != b.parent || a.channels != b.channels || a.end_site != b.end_site) {
      return false;
    }
  }
  return true;
}

}  // namespace meo
