// What one edit did (docs/ENGINE.md, "The pipeline", step 7): the resolved frames and result of every MEO, the
// windows and preserved frames, which fidelity checks passed, the distance to the loaded motion and
// where the time went. As a struct and as JSON (format "meo-edit-report", version 1).
#pragma once

#include <string>
#include <vector>

#include "meo/core/engine/constraints.hpp"
#include "meo/core/engine/operators.hpp"
#include "meo/core/metrics/plausibility.hpp"

namespace meo {

struct StageTimes {  // milliseconds
  double resolve_and_edit = 0, infill = 0, foot_cleanup = 0, retime = 0, metrics = 0, total = 0;
  double plausibility = 0;  // part of `metrics`: the plausibility report
};

struct EditReport {
  std::string instruction;  // set by a session when the edit came from text
  std::string program;      // canonical Python
  std::string load, save;
  std::string infiller;
  double fps = 0;
  int frames_in = 0, frames_out = 0;
  int edited_from = 0, edited_to = 0;  // the stretch of the loaded motion the edit worked on
  std::vector<OpOutcome> ops;
  std::vector<int> keyframes;
  std::vector<int> preserved;
  std::vector<Window> windows;
  int foot_cleanup_frames = 0;
  Plausibility plausibility;  // feet, penetration, skating, angular speed, jerk (metrics/plausibility.hpp)
  double g_mpjpe = 0;         // metres, to the loaded motion (time-corresponded after retiming)
  int fidelity_passed = 0, fidelity_total = 0;
  double fidelity_score() const { return fidelity_total ? static_cast<double>(fidelity_passed) / fidelity_total : 0.0; }
  std::vector<std::string> warnings;
  // How the instruction was translated (docs/NATURAL_LANGUAGE.md, "The edit report"): which
  // translator, its reading in one sentence, the assumptions it made (a side chosen from the motion,
  // what "it" refers to, ...) and what it tried (LLM tries, revisions). Empty for a program run as is.
  struct Translation {
    std::string translator;
    std::string reading;
    std::vector<std::string> assumptions;
    std::vector<std::string> tries;
  };
  Translation translation;
  StageTimes times;
};

std::string report_to_json(const EditReport& report, int indent = 2);

}  // namespace meo
