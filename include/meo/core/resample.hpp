// Frame-rate conversion and clip editing on motions. Rotations are slerped, translations lerped.
#pragma once

#include "meo/core/motion.hpp"
#include "meo/core/status.hpp"

namespace meo {

// The motion sampled at `fps` over the same duration: floor(duration * fps + 1e-9) + 1 frames.
// Errors: fps not finite or not positive.
Expected<Motion> resample(const Motion& motion, double fps);

// Pose at an arbitrary time in seconds (clamped to the clip), written into frame `dst_frame`
// of `dst` (same skeleton).
void sample_at_time(const Motion& motion, double seconds, Motion* dst, int dst_frame);

// Frames [first, first + count). Errors: the range is empty or outside the motion.
Expected<Motion> clip(const Motion& motion, int first, int count);

// `a` followed by `b`. Errors: different skeleton topology or frame rate.
Expected<Motion> concatenate(const Motion& a, const Motion& b);

}  // namespace meo
