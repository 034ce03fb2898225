// Questions a program asks of a canonical motion: where a joint is highest, lowest, furthest from the
// body; when a foot touches or leaves the ground; which extremum a movement started at a given time
// leads to. Every answer is a frame of the analysed motion, computed from FK positions, valid at any
// frame rate (all thresholds are seconds and metres scaled to the body) and defined at the clip ends.
#pragma once

#include <array>
#include <limits>
#include <string>
#include <vector>

#include "meo/core/math/rotation.hpp"
#include "meo/core/motion.hpp"
#include "meo/core/program/typed_program.hpp"
#include "meo/core/status.hpp"

namespace meo {

// Body size: everything the engine moves or tests scales with `scale` = height / 1.75 m.
struct BodyMetrics {
  double height = 1.75;
  double scale = 1.0;
  double floor = 0.0;  // lowest ankle/toe height over the clip
};

struct ContactRun {
  int first = 0;  // inclusive frames
  int last = 0;
};

class MotionAnalysis {
 public:
  // `motion` must be canonical (22 joints). `height` <= 0 estimates it from the rest pose. `floor`
  // (NaN: the lowest ankle or toe of this motion) is the floor height, for parts of a longer clip.
  explicit MotionAnalysis(const Motion& motion, double height = 0.0,
                          double floor = std::numeric_limits<double>::quiet_NaN());

  const Motion& motion() const { return *motion_; }
  int frame_count() const { return frames_; }
  double fps() const { return motion_->fps(); }
  const BodyMetrics& body() const { return body_; }

  const Vec3& position(int frame, int joint) const { return positions_[index(frame, joint)]; }
  // The character's facing at a frame: forward (+Z at rest) and left (+X at rest), horizontal, unit.
  Vec3 forward(int frame) const;
  Vec3 left(int frame) const;

  double height_of(int frame, int joint) const { return position(frame, joint).y(); }
  // The lowest height `joint` reaches in the motion (for ankles: never above the floor + 15 cm x scale).
  double lowest(int joint) const { return lowest_[static_cast<size_t>(joint)]; }
  double distance_from_body(int frame, int joint) const;  // horizontal distance to the pelvis

  // Moments (vocabulary.hpp joint_moments()). Errors when a foot event never happens. The word form
  // reads the word through the vocabulary's table (typed_program.hpp).
  Expected<int> moment_frame(int joint, program::Moment moment) const;
  Expected<int> moment_frame(int joint, const std::string& moment) const;

  // Foot contacts (canonical ankle id; the toe below it counts too).
  const std::vector<bool>& contacts(int ankle) const;
  std::vector<ContactRun> contact_runs(int ankle) const;
  bool in_contact(int frame, int ankle) const { return contacts(ankle)[static_cast<size_t>(frame)]; }

  // The next significant extremum of `joint` 0.25-1.5 s after `frame` (is_verb=True): the earliest
  // frame where its displacement from its pose at `frame`, relative to the pelvis (height only for
  // the pelvis), peaks by at least 0.12 m x scale; else the largest displacement in the window; else
  // frame + 0.5 s. Clamped to the clip.
  int next_significant_extremum(int joint, int frame) const;

  // Frames to preserve: the highest/lowest and furthest/closest frames of each hand and foot whose
  // root-relative range is at least 0.3 m x scale.
  std::vector<int> important_frames() const;

  int seconds_to_frames(double s) const;
  int clamp_frame(long long f) const;

 private:
  size_t index(int f, int j) const { return static_cast<size_t>(f) * 22 + static_cast<size_t>(j); }
  void compute_contacts();

  const Motion* motion_;
  int frames_ = 0;
  BodyMetrics body_;
  std::vector<Vec3> positions_;
  std::vector<bool> contacts_left_, contacts_right_;
  std::array<double, 22> lowest_{};
};

// The frame of a height or distance moment (highest, lowest, midrange_height, furthest_from_body,
// closest_to_body) found by streaming FK over the clip, without storing positions: the same answer as
// MotionAnalysis::moment_frame, for long clips.
Expected<int> scan_moment(const Motion& canonical_motion, int joint, program::Moment moment);
Expected<int> scan_moment(const Motion& canonical_motion, int joint, const std::string& moment);

// Height estimate of a canonical skeleton in its rest pose: head height over the lowest foot + 0.12 m.
double estimate_body_height(const Skeleton& canonical_skeleton);

}  // namespace meo
