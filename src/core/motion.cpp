#include "meo/core/motion.hpp"

#include <algorithm>
#include <cassert>
#include <cstring>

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

const Vec3* Motion::frame_translations(int frame) const {
  const size_t moving = skeleton_.translating_joints().size();
  if (moving == 0) return nullptr;
  return &blocks_[static_cast<size_t>(frame / kBlockFrames)]
              ->translations[static_cast<size_t>(frame % kBlockFrames) * moving];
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

bool Motion::same_frame(int frame, const Motion& other) const {
  if (frame < 0 || frame >= frames_ || frame >= other.frames_ || joint_count() != other.joint_count() ||
      skeleton_.translating_joints().size() != other.skeleton_.translating_joints().size())
    return false;
  const Block& a = *blocks_[static_cast<size_t>(frame / kBlockFrames)];
  const Block& b = *other.blocks_[static_cast<size_t>(frame / kBlockFrames)];
  if (&a == &b) return true;
  const size_t j = static_cast<size_t>(joint_count()), t = skeleton_.translating_joints().size();
  const size_t r0 = static_cast<size_t>(frame % kBlockFrames) * j, t0 = static_cast<size_t>(frame % kBlockFrames) * t;
  return std::memcmp(&a.rotations[r0], &b.rotations[r0], j * sizeof(Quat)) == 0 &&
         (t == 0 || std::memcmp(&a.translations[t0], &b.translations[t0], t * sizeof(Vec3)) == 0);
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
