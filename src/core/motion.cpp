#include "meo/core/motion.hpp"

#include <algorithm>
#include <cassert>

namespace meo {

Motion::Motion(Skeleton skeleton, double fps, int frames) : skeleton_(std::move(skeleton)), fps_(fps), frames_(frames) {
  const auto& moving = skeleton_.translating_joints();
  const size_t joints = static_cast<size_t>(skeleton_.joint_count());
  for (int first = 0; first < frames; first += kBlockFrames) {
    const size_t count = static_cast<size_t>(std::min(kBlockFrames, frames - first));
    auto b = std::make_shared<Block>();
    b->rotations.assign(count * joints, Quat::Identity());
    b->translations.resize(count * moving.size());
    for (size_t f = 0; f < count; ++f) {
      for (size_t s = 0; s < moving.size(); ++s)
        b->translations[f * moving.size() + s] = skeleton_.joint(moving[s]).offset;
    }
    blocks_.push_back(std::move(b));
  }
}

Motion::Block* Motion::mutable_block(int frame) {
  std::shared_ptr<Block>& b = blocks_[static_cast<size_t>(frame / kBlockFrames)];
  if (b.use_count() > 1) b = std::make_shared<Block>(*b);
  return b.get();
}

Vec3 Motion::translation(int frame, int joint) const {
  const int slot = skeleton_.translation_slot(joint);
  if (slot < 0) return skeleton_.joint(joint).offset;
  const Block& b = *blocks_[static_cast<size_t>(frame / kBlockFrames)];
  return b.translations[static_cast<size_t>(frame % kBlockFrames) * skeleton_.translating_joints().size() +
                        static_cast<size_t>(slot)];
}

void Motion::set_translation(int frame, int joint, const Vec3& t) {
  const int slot = skeleton_.translation_slot(joint);
  assert(slot >= 0);
  mutable_block(frame)->translations[static_cast<size_t>(frame % kBlockFrames) * skeleton_.translating_joints().size() +
                                     static_cast<size_t>(slot)] = t;
}

size_t Motion::storage_bytes(std::unordered_set<const void*>* seen) const {
  size_t bytes = 0;
  for (const auto& b : blocks_) {
    if (seen && !seen->insert(b.get()).second) continue;
    bytes += sizeof(Block) + b->rotations.capacity() * sizeof(Quat) + b->translations.capacity() * sizeof(Vec3);
  }
  return bytes;
}

}  // namespace meo
