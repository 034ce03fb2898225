// Contact-aware foot clean-up after infill: where a foot was planted in the source, inside an edit
// window, two-bone IK puts the ankle back on its source position and orientation, with a 0.1 s blend
// into and out of each contact so no pop appears. Legs an op moves on purpose are left alone.
#pragma once

#include "meo/core/engine/constraints.hpp"
#include "meo/core/query/motion_query.hpp"

namespace meo {

struct FootCleanupOptions {
  bool left = true;
  bool right = true;
  double blend_seconds = 0.1;
};

// `source` analyses c.source; `out` is the infilled motion. Returns the number of frames touched.
int clean_up_feet(const ConstraintSet& c, const MotionAnalysis& source, Motion* out, const FootCleanupOptions& options);

}  // namespace meo
