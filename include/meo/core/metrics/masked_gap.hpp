// A gap cut into a real clip, for measuring an infill where the truth is known (the shipped model's
// test, bench/diffusion_bench's gap table): the frames strictly inside the gap are replaced by an
// interpolation of its two ends (the motion there is unknown), and the real pose is keyed at the
// frame in its middle. An infill of the constraints should bring back something like the truth.
#pragma once

#include <vector>

#include "meo/core/engine/constraints.hpp"
#include "meo/core/motion.hpp"

namespace meo {

struct MaskedGap {
  Motion source;  // the truth with the gap's frames interpolated
  Motion keyed;   // source with the truth's pose at the keyframe
  int keyframe = 0;
  ConstraintOptions options;  // one window of `half` frames on each side of the keyframe
  // Built on demand: a ConstraintSet points at source and keyed, so it must not outlive this object
  // or survive a copy of it.
  ConstraintSet constraints() const;
};

// The window is [key - half, key + half]; its neighbours key - half - 1 and key + half + 1 are the
// known ends and must lie inside the clip (kInvalidArgument otherwise).
Expected<MaskedGap> mask_gap(const Motion& truth, int key, int half);

// How far an infill is from the truth over a window's frames: the mean world joint position error
// (metres, every joint) and the mean local rotation error (radians, the joints below the root).
double gap_joint_error(const Motion& truth, const Motion& filled, const Window& window);
double gap_rotation_error(const Motion& truth, const Motion& filled, const Window& window);

}  // namespace meo
