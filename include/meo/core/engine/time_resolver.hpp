// Turns the time expressions of a program into frames of the loaded motion (DESIGN.md section 4,
// step 1; the rules are listed in docs/MEO_LANGUAGE.md):
//   at_frame(n)                 frame n (an error past the last frame)
//   at_global_moment(...)       start 0, middle (N-1)/2, end N-1, entire_motion = every frame
//   when_joint / as_joint       the frame of the joint's moment (highest, lowest, ...)
//   before_joint / after_joint  0.4 s before / after that frame, clamped to the clip
//   get_current_frame()         the session's playhead, clamped
//   is_verb=True                (rotate/translate) the next significant extremum of the edited limb
//                               0.25-1.5 s later (MotionAnalysis::next_significant_extremum)
#pragma once

#include "meo/core/program/program.hpp"
#include "meo/core/query/motion_query.hpp"
#include "meo/core/status.hpp"

namespace meo {

constexpr int kEntireMotion = -1;

struct TimeContext {
  const MotionAnalysis* analysis = nullptr;
  int playhead = 0;
  std::string motion_name = "the motion";  // for messages
};

// A frame, or kEntireMotion. `verb_joint` is the canonical joint whose extremum is_verb looks for
// (-1: is_verb is ignored).
Expected<int> resolve_time(const program::TimeExpr& time, const TimeContext& ctx, int verb_joint);

// The limb end that moves when `meo_joint` is edited (wrist for shoulder/elbow, ankle for hip/knee, ...).
int moving_joint(const std::string& meo_joint);

}  // namespace meo
