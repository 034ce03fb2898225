// Runs one MEO program on a canonical motion (docs/ENGINE.md, "The pipeline"): resolve times, edit keyframes,
// build constraints, infill, clean up feet, retime, check fidelity, report. The loaded motion is never
// modified; the result is a new motion. Times are resolved on the whole clip; the edit itself runs
// on the stretch it can reach (the resolved frames, +- the window and 0.75 s), so its cost follows
// the edit, not the clip length. Searching time functions (when_joint, ...) and entire_motion scan
// the whole clip.
#pragma once

#include <limits>
#include <vector>

#include "meo/core/engine/constraints.hpp"
#include "meo/core/engine/edit_report.hpp"
#include "meo/core/motion.hpp"
#include "meo/core/program/program.hpp"

namespace meo {

// The transition window on each side of an edit is in (0, kMaxWindowSeconds] seconds: one rule for
// the engine, the C ABI (meo_session_options.window_seconds) and the CLI (--window).
constexpr double kMaxWindowSeconds = 10;
// Ok for a window in that range; else kInvalidArgument saying the range and the value.
Status check_window_seconds(double seconds);

struct EngineOptions {
  double window_seconds = 0.75;  // check_window_seconds
  bool foot_cleanup = true;
  bool preserve_extrema = true;  // pin significant hand/foot extrema outside the edit
  // Fold the plausibility report into Fidelity-Auto: a lost planted foot or a foot through the floor
  // fails the ops' checks, unless an op moved that foot on purpose (docs/ENGINE.md, "Plausibility").
  // On by default; false gives the ops' own checks alone (the tables print both rates).
  bool plausibility_rule = true;
  Infiller* infiller = nullptr;  // nullptr: SplineInfiller
};

struct EditInput {
  const Motion* loaded = nullptr;  // canonical
  std::string loaded_name = "motion_0";
  double body_height = 0;                                   // metres; <= 0 estimates it from the skeleton
  double floor = std::numeric_limits<double>::quiet_NaN();  // floor height; NaN: found from the motion
  int playhead = 0;                                         // get_current_frame()
  std::vector<int> earlier_edits;  // frames of `loaded` edited earlier in the session (preserved)
};

struct EditResult {
  Motion motion;
  EditReport report;
  std::vector<int> edited_frames;  // frames of `motion` this and earlier edits set (to preserve next time)
  std::vector<double> time_map;    // per output frame, the time (seconds) of `loaded` it shows
};

Expected<EditResult> run_program(const program::Program& program, const EditInput& input,
                                 const EngineOptions& options = {});

}  // namespace meo
