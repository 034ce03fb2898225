// A motion: a skeleton, a frame rate, and per frame the local rotation of every joint plus the
// local translation of every translating joint (the root, and any joint with position channels).
// Storage is frame-major and dense; end sites carry identity rotations.
#pragma once

#include <string>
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

  Quat& rotation(int frame, int joint) { return rotations_[index(frame, joint)]; }
  const Quat& rotation(int frame, int joint) const { return rotations_[index(frame, joint)]; }

  // Local translation of `joint` at `frame`: the animated value for translating joints, the rest
  // offset otherwise.
  Vec3 translation(int frame, int joint) const;
  // Sets the animated translation; `joint` must be a translating joint.
  void set_translation(int frame, int joint, const Vec3& t);

  // Root translation (joint 0) in metres.
  Vec3 root_translation(int frame) const { return translation(frame, 0); }
  void set_root_translation(int frame, const Vec3& t) { set_translation(frame, 0, t); }

  // The unit scale the source file used (metres per file unit), kept so a writer can write the
  // same units back. 1 for motions built in code.
  double source_unit_scale() const { return source_unit_scale_; }
  void set_source_unit_scale(double s) { source_unit_scale_ = s; }

  // Where it came from (file path or a description); informative only.
  const std::string& source_name() const { return source_name_; }
  void set_source_name(std::string s) { source_name_ = std::move(s); }

 private:
  size_t index(int frame, int joint) const {
    return static_cast<size_t>(frame) * static_cast<size_t>(joint_count()) + static_cast<size_t>(joint);
  }

  Skeleton skeleton_;
  double fps_ = 30.0;
  int frames_ = 0;
  std::vector<Quat> rotations_;     // frames x joints
  std::vector<Vec3> translations_;  // frames x translating joints
  double source_unit_scale_ = 1.0;
  std::string source_name_;
};

}  // namespace meo
