// Training and evaluation samples for the residual in-betweener (docs/DIFFUSION.md, "Residual
// in-betweener"): a gap cut into a dataset window, its frames strictly inside unknown (except an
// optional key), and the engine's own spline fill of that gap (meo/core/engine/inbetween.hpp) as
// the model's input, so training sees exactly what `meo inbetween` gives the model at run time.
// Torch-free: the trainer and the tests share it.
#pragma once

#include <cstdint>
#include <random>
#include <vector>

#include "meo/core/engine/inbetween.hpp"
#include "meo/core/skeleton.hpp"
#include "meo/diffusion/dataset.hpp"

namespace meo::diffusion {

// Extra input channels beside the kChannels features: the mask (1 known), the phase inside the
// gap (0 at its start, 1 at its end, 0 outside) and the gap's length in seconds / 3 (0 outside).
constexpr int kGapExtraChannels = 3;

struct GapSampleOptions {
  int min_gap = 6, max_gap = 60;  // to - from, in samples (0.3-3 s at 20 fps)
  int min_context = 5;            // known samples kept before `from` and after `to`
  double key_share = 0.5;         // share of gaps with one key (the middle one in 3 of 4)
};

// A batch, all row-major: input and target are batch x frames x kChannels (normalised), extra is
// batch x frames x kGapExtraChannels, known is batch x frames (1 known, 0 to infill).
struct GapBatch {
  int batch = 0, frames = 0;
  std::vector<float> input, target, extra, known;
};

// A random gap of a window of `frames` samples.
GapFrames random_gap(int frames, const GapSampleOptions& options, std::mt19937* rng);

// The extra channels and the known mask of one gap over `frames` samples (appended).
void gap_channels(const GapFrames& gap, int frames, double fps, std::vector<float>* extra, std::vector<float>* known);

// The spline fill of `gap` in one normalised window (frames x kChannels), normalised again: decoded
// on `skeleton`, in-betweened by the spline infill at `fps`, re-encoded by window_features.
std::vector<float> spline_fill(const std::vector<float>& window, int frames, const GapFrames& gap,
                               const Skeleton& skeleton, double fps, const std::vector<float>& mean,
                               const std::vector<float>& std);

// A batch of the given windows of `data` with random gaps (one per window).
GapBatch make_gap_batch(const Dataset& data, const std::vector<int>& windows, const Skeleton& skeleton,
                        const GapSampleOptions& options, std::mt19937* rng);

}  // namespace meo::diffusion
