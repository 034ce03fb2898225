// Turns the time expressions of a program into frames of the loaded motion (docs/ENGINE.md, "The pipeline",
// step 1; docs/MEO_LANGUAGE.md section 2 lists the rules):
//   at_frame(n)                 frame n (an error past the last frame)
//   at_global_moment(...)       start 0, middle (N-1)/2, end N-1, entire_motion = every frame
//   when_joint / as_joint       the frame of the joint's moment (highest, lowest, ...)
//   before_joint / after_joint  0.4 s before / after that frame, clamped to the clip
//   get_current_frame()         the session's playhead, clamped
//   is_verb=True                (rotate/translate) the next significant extremum of the edited limb
//                               0.25-1.5 s later (MotionAnalysis::next_significant_extremum)
// With an analysis of the motion at hand it answers from it; without one it computes only what each
// question needs (a streaming scan for heights and distances, the 1.5 s after a frame for is_verb),
// so resolving a local edit of a long clip stays cheap.
#pragma once

#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "meo/core/program/program.hpp"
#include "meo/core/program/typed_program.hpp"
#include "meo/core/query/motion_query.hpp"
#include "meo/core/status.hpp"

namespace meo {

constexpr int kEntireMotion = -1;

struct TimeContext {
  const Motion* motion = nullptr;            // canonical; the frames answered are its frames
  const MotionAnalysis* analysis = nullptr;  // optional analysis of `motion`
  double body_height = 0;
  double floor = std::numeric_limits<double>::quiet_NaN();
  int playhead = 0;
  std::string motion_name = "the motion";  // for messages
};

class TimeResolver {
 public:
  explicit TimeResolver(TimeContext ctx);
  ~TimeResolver();

  // A frame, or kEntireMotion. `verb_joint` is the canonical joint whose extremum is_verb looks
  // for (-1: is_verb is ignored).
  Expected<int> resolve(const program::TypedTime& time, int verb_joint);
  // Every frame a time names: the occurrences of occurrence="all" (each shifted and is_verb'd as
  // resolve() does one), else resolve()'s one frame (kEntireMotion for entire_motion).
  Expected<std::vector<int>> resolve_all(const program::TypedTime& time, int verb_joint);
  // An interval: entire_motion is the whole clip, a missing end is the start, ends come in order.
  Status resolve_interval(const program::TypedTime& start, const std::optional<program::TypedTime>& end, int* first,
                          int* last);
  // The floor height: the context's, else the motion's lowest ankle or toe.
  double floor();

 private:
  const MotionAnalysis& full();
  // The raw moment frames occurrence= selects (before the before/after shift and is_verb).
  Expected<std::vector<int>> occurrence_frames(const program::TypedTime& t, const std::string& where);

  TimeContext ctx_;
  std::unique_ptr<MotionAnalysis> own_;
};

// The limb end that moves when canonical joint `joint` is edited (wrist for shoulder/elbow, ankle
// for hip/knee, ...; the pelvis for -1, a speed change).
int moving_joint(int joint);

}  // namespace meo
