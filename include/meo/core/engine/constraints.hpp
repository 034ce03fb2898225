// The constraint set an edit becomes (docs/ENGINE.md, "The pipeline", step 3) and the Infiller interface that
// turns it into the final motion. Frames outside every window are known: the infiller must return
// them bit-identical to the source. Keyframes carry the edited pose; preserved frames (significant
// extrema, frames edited earlier in the session) are pinned to the source and cut the windows.
#pragma once

#include <string>
#include <vector>

#include "meo/core/motion.hpp"
#include "meo/core/status.hpp"

namespace meo {

struct Window {
  int first = 0, last = 0;  // inclusive frames the infill may change
  bool open_start = false;  // the window reaches the clip start: the edit is held there, not faded
  bool open_end = false;
};

struct ConstraintSet {
  const Motion* source = nullptr;  // the loaded motion
  const Motion* keyed = nullptr;   // source with the edited poses at the keyframes
  std::vector<int> keyframes;      // sorted, unique
  std::vector<int> preserved;      // sorted, unique, never a keyframe
  std::vector<Window> windows;     // sorted, disjoint, each holding at least one keyframe
  // The motion under the windows is unknown (in-betweening, masked gaps; meo/core/engine/inbetween.hpp),
  // not the source of an edit: a learned infill regenerates the root and every limb there.
  bool motion_unknown = false;
  bool is_keyframe(int f) const;
  bool in_window(int f) const;
};

struct ConstraintOptions {
  double window_seconds = 0.75;          // transition length on each side of a run of keyframes
  double preserve_margin_seconds = 0.2;  // preserved candidates this close to a keyframe are dropped
};

// Builds windows around the keyframes, cut at preserved frames.
ConstraintSet build_constraints(const Motion& source, const Motion& keyed, std::vector<int> keyframes,
                                std::vector<int> preserve_candidates, const ConstraintOptions& options = {});

class Infiller {
 public:
  virtual ~Infiller() = default;
  virtual const char* name() const = 0;
  // Returns a motion with the source's skeleton, frame rate and frame count.
  virtual Expected<Motion> infill(const ConstraintSet& constraints) = 0;
};

}  // namespace meo
