#include "meo/core/motion.hpp"

#include <cassert>

namespace meo {

Motion::Motion(Skeleton skeleton, double fps, int frames) : skeleton_(std::move(skeleton)), fps_(fps), frames_(frames) {
  rotations_.assign(static_cast<size_t>(frames) * static_cast<size_t>(skeleton_.joint_count()), Quat::Identity());
  const auto& moving = skeleton_.translating_joints();
  translations_.resize(static_cast<size_t>(frames) * moving.size());
  for (int f = 0; f < frames; ++f) {
    for (size_t s = 0; s < moving.size(); ++s) {
      translations_[static_cast<size_t>(f) * moving.size() + s] = skeleton_.joint(moving[s]).offset;
    }
  }
}

Vec3 Motion::translation(int frame, int joint) const {
  const int slot = skeleton_.translation_slot(joint);
  if (slot < 0) return skeleton_.joint(joint).offset;
  return translations_[static_cast<size_t>(frame) * skeleton_.translating_joints().size() + static_cast<size_t>(slot)];
}

void Motion::set_translation(int frame, int joint, const Vec3& t) {
  const int slot = skeleton_.translation_slot(joint);
  assert(slot >= 0);
  translations_[static_cast<size_t>(frame) * skeleton_.translating_joints().size() + static_cast<size_t>(slot)] = t;
}

}  // namespace meo
