// The two steps a learned infill shares around its network (docs/DIFFUSION.md, "How an edit is
// infilled", steps 2 and 5): which samples of the spline solution resampled to the model's rate are
// known, and laying the model's difference from the spline at that rate back over the spline
// solution at the clip's own rate, faded in over 0.1 s from every known frame, so frames outside
// the windows, keyframes and preserved frames stay exactly the spline's and seams stay smooth.
#pragma once

#include <vector>

#include "meo/core/engine/constraints.hpp"
#include "meo/core/motion.hpp"

namespace meo::diffusion {

// Samples 0..samples-1 at `model_fps` of a clip at `fps`: 1 outside every window and for the two
// samples around each keyframe and preserved frame, 0 elsewhere.
std::vector<char> known_samples(const ConstraintSet& c, double fps, double model_fps, int samples);

// `spline` at the clip's rate, `spline_resampled` its resampling to `model_fps`, `filled` that
// with the model's samples: the spline with the difference laid over it inside the windows, faded
// in over `ramp_seconds` from every known frame (at least one frame: the known frames themselves
// are never changed).
Motion lay_difference(const ConstraintSet& c, const Motion& spline, const Motion& spline_resampled,
                      const Motion& filled, double model_fps, double ramp_seconds = 0.1);

}  // namespace meo::diffusion
