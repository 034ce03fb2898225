// Contact-aware foot clean-up after infill: where a foot was planted in the source, inside an edit
// window, two-bone IK puts the ankle back on its source position and orientation, with a 0.1 s blend
// into and out of each contact so no pop appears. Where an op moves a leg on purpose (a kick, a
// lifted foot, a jump), the edit windows holding those frames are left alone for that leg; its
// contacts in other windows are still kept.
#pragma once

#include <vector>

#include "meo/core/engine/constraints.hpp"
#include "meo/core/query/motion_query.hpp"

namespace meo {

struct FootCleanupOptions {
  bool left = true;
  bool right = true;
  double blend_seconds = 0.1;
  // Frames where an op moved that leg on purpose (see above).
  std::vector<int> left_moved, right_moved;
  // Of those, frames where an op placed the foot itself (foot moves, pins, jumps): the floor clamp
  // then lifts the ankle only, never re-angling the foot for its toe.
  std::vector<int> left_placed, right_placed;
};

// Per frame of `n`, whether a foot is left alone because an op moved its leg on purpose at `moved`
// frames: every edit window holding such a frame (the move and its transitions), and `blend` frames
// around a moved frame outside every window.
std::vector<bool> moved_on_purpose(int n, const std::vector<int>& moved, const std::vector<Window>& windows, int blend);

// `source` analyses c.source; `out` is the infilled motion. Returns the number of frames touched.
int clean_up_feet(const ConstraintSet& c, const MotionAnalysis& source, Motion* out, const FootCleanupOptions& options);

}  // namespace meo
