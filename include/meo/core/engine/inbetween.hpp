// In-betweening (docs/ENGINE.md, "In-betweening"): regenerate the frames strictly inside a gap
// (from, to) of a clip, the frames outside it and the user's keyed frames inside it kept exactly.
// The gap is infilled on the canonical body with any Infiller (spline or diffusion): the motion
// under the gap is unknown, so the infill starts from the straight line between the gap's two ends
// with the clip's own poses at the keys (the same constraint set mask_gap builds for the bench),
// and the result goes back onto the source rig the way edits do (transfer_to_source).
#pragma once

#include <vector>

#include "meo/core/engine/constraints.hpp"
#include "meo/core/motion.hpp"
#include "meo/core/rig/retarget.hpp"
#include "meo/core/status.hpp"

namespace meo {

// A gap in frames: `from` and `to` are the known ends, every frame strictly between them is
// regenerated except `keys` (sorted, unique, each strictly inside).
struct GapFrames {
  int from = 0, to = 0;
  std::vector<int> keys;
};

// Seconds to frames (rounded to the nearest frame) of a clip of `frames` frames at `fps`.
// kInvalidArgument, naming the option and the clip's range, for a time that is not finite, from
// >= to, a time outside the clip, a gap with no frame strictly inside, or a key outside the gap.
Expected<GapFrames> resolve_gap(double fps, int frames, double from_seconds, double to_seconds,
                                const std::vector<double>& key_seconds);

// The constraints of a gap on a canonical motion: `base` is the motion with the gap's frames
// replaced by the straight interpolation of its ends (slerp per joint, linear root), `keyed` is
// base with the clip's own poses at the keys. constraints() points at both (keep this alive).
struct InbetweenGap {
  Motion base, keyed;
  GapFrames gap;
  ConstraintSet constraints() const;
};
Expected<InbetweenGap> make_inbetween_gap(const Motion& motion, const GapFrames& gap);

// Infills the gap of a canonical motion. Frames <= from, >= to and the keys are copied from
// `motion` bit for bit.
Expected<Motion> inbetween_canonical(const Motion& motion, const GapFrames& gap, Infiller& infiller);

// The same on the user's rig: `canonical` is retarget_to_canonical(source) with its `binding`. The
// canonical result is written back as world-rotation deltas (transfer_to_source); source joints
// that are not mapped and drive no mapped joint (fingers, end bones) are slerped between the gap's
// ends and keys instead of keeping the old motion; frames outside the gap and the keys are copied
// from `source` bit for bit. `canonical_out`, when given, receives the canonical result.
Expected<Motion> inbetween_source(const Motion& source, const Motion& canonical, const RigBinding& binding,
                                  const GapFrames& gap, Infiller& infiller, Motion* canonical_out = nullptr);

// Baselines for the bench, on a canonical motion: hold the last known frame (the gap's start, or
// the last key passed) and the straight interpolation through the ends and keys.
Motion hold_last_frame(const Motion& motion, const GapFrames& gap);
Motion straight_interpolation(const Motion& motion, const GapFrames& gap);

}  // namespace meo
