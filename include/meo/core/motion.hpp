// A motion: a skeleton, a frame rate, and per frame the local rotation of every joint plus the
// local translation of every translating joint (the root, and any joint with position channels).
// Storage is frame-major and dense; end sites carry identity rotations.
#pragma once

#include <memory>
#include <string>
#include <unordered_set>
#include <vector>

#include "meo/core/skeleton.hpp"

namespace meo {

class Motion {
 public:
  Motion() = default;
  // Allocates `frames` frames: identity rotations and rest-offset translations.
  Motion(Skeleton skeleton, double fps, int frames);

  const Skeleton& skeleton() const { return skeleton_; }
  double fps() const { return fps_; }
  void set_fps(double fps) { fps_ = fps; }
  int frame_count() const { return frames_; }
  int joint_count() const { return skeleton_.joint_count(); }
  // Seconds from the first to the last frame.
  double duration() const { return frames_ > 1 ? (frames_ - 1) / fps_ : 0.0; }

  // Non-const access copies the frame's storage block first when another motion shares it.
  Quat& rotation(int frame, int joint) { return mutable_block(frame)->rotations[offset(frame, joint)]; }
  const Quat& rotation(int frame, int joint) const {
    return blocks_[static_cast<size_t>(frame / kBlockFrames)]->rotations[offset(frame, joint)];
  }

  // The frame's rotations, joint_count() of them in joint order, read-only: for loops over every
  // joint of a frame (forward kinematics, writers) without a block lookup per joint.
  const Quat* frame_rotations(int frame) const {
    return &blocks_[static_cast<size_t>(frame / kBlockFrames)]->rotations[offset(frame, 0)];
  }
  // The frame's translations, one per skeleton().translating_joints() entry (slot order); nullptr
  // when the skeleton has no translating joint.
  const Vec3* frame_translations(int frame) const;

  Vec3 translation(int frame, int joint) const;
  void set_translation(int frame, int joint, const Vec3& t);

  Vec3 root_translation(int frame) const { return translation(frame, 0); }
  void set_root_translation(int frame, const Vec3& t) { set_translation(frame, 0, t); }

  // True when `other` has as many joints and translating joints and `frame` (of both) holds the very
  // same values, bit for bit: at once when the two share the frame's storage block (an untouched
  // stretch of an edit), else by comparing the frame's values.
  bool same_frame(int frame, const Motion& other) const;

  // The unit scale the source file used (metres per file unit), kept so a writer can write the
  // same units back. 1 for motions built in code.
  double source_unit_scale() const { return source_unit_scale_; }
  void set_source_unit_scale(double s) { source_unit_scale_ = s; }

  // Bytes of frame storage. With `seen`, blocks already in it are not counted (and the others are added),
  // so a sum over motions that share storage (copies, untouched stretches of edits) counts each once.
  size_t storage_bytes(std::unordered_set<const void*>* seen = nullptr) const;

  // Where it came from (file path or a description); informative only.
  const std::string& source_name() const { return source_name_; }
  void set_source_name(std::string s) { source_name_ = std::move(s); }

 private:
  // Frames live in blocks shared between copies (copy-on-write): copying a motion is cheap, and an
  // edit of a few seconds of a long clip copies only the blocks it changes.
  static constexpr int kBlockFrames = 128;
  struct Block {
    std::vector<Quat> rotations;     // block frames x joints
    std::vector<Vec3> translations;  // block frames x translating joints
  };
  size_t offset(int frame, int joint) const {
    return static_cast<size_t>(frame % kBlockFrames) * static_cast<size_t>(joint_count()) + static_cast<size_t>(joint);
  }
  Block* mutable_block(int frame);

  Skeleton skeleton_;
  double fps_ = 30.0;
  int frames_ = 0;
  std::vector<std::shared_ptr<Block>> blocks_;
  double source_unit_scale_ = 1.0;
  std::string source_name_;
};

}  // namespace meo
