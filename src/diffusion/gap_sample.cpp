// Gap samples for the residual in-betweener (docs/DIFFUSION.md, "Residual in-betweener").
#include "meo/diffusion/gap_sample.hpp"

#include <algorithm>

#include "meo/core/engine/spline_infiller.hpp"

namespace meo::diffusion {

GapFrames random_gap(int frames, const GapSampleOptions& o, std::mt19937* rng) {
  const int longest = std::max(o.min_gap, std::min(o.max_gap, frames - 1 - 2 * o.min_context));
  std::uniform_int_distribution<int> length(std::min(o.min_gap, longest), longest);
  GapFrames g;
  const int span = length(*rng);
  std::uniform_int_distribution<int> start(o.min_context, std::max(o.min_context, frames - 1 - o.min_context - span));
  g.from = start(*rng);
  g.to = std::min(frames - 1, g.from + span);
  std::uniform_real_distribution<double> u(0, 1);
  if (u(*rng) < o.key_share && g.to - g.from >= 4) {
    int key = (g.from + g.to) / 2;
    if (u(*rng) < 0.25) key = std::uniform_int_distribution<int>(g.from + 2, g.to - 2)(*rng);
    g.keys = {key};
  }
  return g;
}

void gap_channels(const GapFrames& g, int frames, double fps, std::vector<float>* extra, std::vector<float>* known) {
  const float length = static_cast<float>((g.to - g.from) / fps / 3.0);
  for (int f = 0; f < frames; ++f) {
    const bool inside = f > g.from && f < g.to;
    const bool is_key = std::binary_search(g.keys.begin(), g.keys.end(), f);
    const float k = inside && !is_key ? 0.0f : 1.0f;
    known->push_back(k);
    extra->push_back(k);
    extra->push_back(inside ? static_cast<float>(f - g.from) / static_cast<float>(g.to - g.from) : 0.0f);
    extra->push_back(inside ? length : 0.0f);
  }
}

std::vector<float> spline_fill(const std::vector<float>& window, int frames, const GapFrames& gap,
                               const Skeleton& skeleton, double fps, const std::vector<float>& mean,
                               const std::vector<float>& std) {
  std::vector<float> raw(window);
  for (size_t i = 0; i < raw.size(); ++i) raw[i] = raw[i] * std[i % kChannels] + mean[i % kChannels];
  const Motion truth = motion_from_features(raw, frames, skeleton, fps);
  SplineInfiller spline;
  auto filled = inbetween_canonical(truth, gap, spline);
  std::vector<float> out = window_features(filled.ok() ? *filled : truth, 0, frames, false);
  for (size_t i = 0; i < out.size(); ++i) out[i] = (out[i] - mean[i % kChannels]) / std[i % kChannels];
  // Known frames as the data has them (re-encoding recomputes contacts), so the truth is exact there.
  for (int f = 0; f < frames; ++f) {
    const bool inside = f > gap.from && f < gap.to && !std::binary_search(gap.keys.begin(), gap.keys.end(), f);
    if (inside) continue;
    const size_t at = static_cast<size_t>(f) * kChannels;
    std::copy(window.begin() + static_cast<std::ptrdiff_t>(at),
              window.begin() + static_cast<std::ptrdiff_t>(at + kChannels),
              out.begin() + static_cast<std::ptrdiff_t>(at));
  }
  return out;
}

GapBatch make_gap_batch(const Dataset& data, const std::vector<int>& windows, const Skeleton& skeleton,
                        const GapSampleOptions& options, std::mt19937* rng) {
  GapBatch b;
  b.batch = static_cast<int>(windows.size());
  b.frames = data.frames;
  const size_t per = static_cast<size_t>(data.frames) * kChannels;
  for (int w : windows) {
    const auto first = data.data.begin() + static_cast<std::ptrdiff_t>(static_cast<size_t>(w) * per);
    std::vector<float> window(first, first + static_cast<std::ptrdiff_t>(per));
    const GapFrames gap = random_gap(data.frames, options, rng);
    const std::vector<float> in = spline_fill(window, data.frames, gap, skeleton, data.fps, data.mean, data.std);
    b.input.insert(b.input.end(), in.begin(), in.end());
    b.target.insert(b.target.end(), window.begin(), window.end());
    gap_channels(gap, data.frames, data.fps, &b.extra, &b.known);
  }
  return b;
}

}  // namespace meo::diffusion
