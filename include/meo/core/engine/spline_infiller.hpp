// Spline infill: a displacement map (motion warping, Witkin & Popovic 1995). At each keyframe the
// edit is an offset from the source (a rotation vector per joint, a vector for the root); inside a
// window the offsets follow a C1 cubic Hermite curve that is zero, with zero slope, at the window
// ends and at preserved frames, and is applied on top of the source by quaternion multiplication.
// So the edit is met exactly at keyframes, frames outside windows are copied, and seams carry no
// velocity jump.
#pragma once

#include "meo/core/engine/constraints.hpp"

namespace meo {

class SplineInfiller : public Infiller {
 public:
  const char* name() const override { return "spline"; }
  Expected<Motion> infill(const ConstraintSet& constraints) override;
};

}  // namespace meo
