// Known samples and the laid-back difference of a learned infill (docs/DIFFUSION.md, "How an edit
// is infilled").
#include "meo/diffusion/overlay.hpp"

#include <algorithm>
#include <cmath>

#include "meo/core/math/rotation.hpp"

namespace meo::diffusion {
namespace {

double smoothstep(double x) {
  x = std::clamp(x, 0.0, 1.0);
  return x * x * (3 - 2 * x);
}

}  // namespace

std::vector<char> known_samples(const ConstraintSet& c, double fps, double mfps, int N) {
  std::vector<char> known(static_cast<size_t>(N), 1);
  auto sample_of = [&](int frame) { return frame / fps * mfps; };
  for (const Window& w : c.windows) {
    const double a = w.open_start ? -1.0 : sample_of(w.first - 1), b = w.open_end ? N + 1.0 : sample_of(w.last + 1);
    for (int i = std::max(0, static_cast<int>(std::floor(a)) + 1); i < N && i < b; ++i)
      known[static_cast<size_t>(i)] = 0;
  }
  for (const auto* frames : {&c.keyframes, &c.preserved}) {
    for (int f : *frames) {
      const double u = sample_of(f);
      for (int i : {static_cast<int>(std::floor(u)), static_cast<int>(std::ceil(u))}) {
        if (i >= 0 && i < N) known[static_cast<size_t>(i)] = 1;
      }
    }
  }
  return known;
}

Motion lay_difference(const ConstraintSet& c, const Motion& S, const Motion& s20, const Motion& D, double mfps,
                      double ramp_seconds) {
  Motion result = S;
  const int joints = S.joint_count(), n = S.frame_count(), N = s20.frame_count();
  const double fps = S.fps();
  const double ramp = std::max(1.0, ramp_seconds * fps);
  for (const Window& w : c.windows) {
    std::vector<int> anchors;
    if (!w.open_start) anchors.push_back(w.first - 1);
    if (!w.open_end) anchors.push_back(w.last + 1);
    for (const auto* frames : {&c.keyframes, &c.preserved}) {
      for (int f : *frames) {
        if (f >= w.first && f <= w.last) anchors.push_back(f);
      }
    }
    for (int f = std::max(0, w.first); f <= std::min(n - 1, w.last); ++f) {
      double dist = 1e9;
      for (int a : anchors) dist = std::min(dist, std::abs(static_cast<double>(f - a)));
      const double weight = smoothstep(dist / ramp);
      if (weight <= 0) continue;
      const double u = std::clamp(f / fps * mfps, 0.0, N - 1.0);
      const int i0 = static_cast<int>(std::floor(u)), i1 = std::min(N - 1, i0 + 1);
      const double a = u - i0;
      for (int j = 0; j < joints; ++j) {
        const Quat r0 = s20.rotation(i0, j).conjugate() * D.rotation(i0, j);
        const Quat r1 = s20.rotation(i1, j).conjugate() * D.rotation(i1, j);
        const Quat r = slerp(Quat::Identity(), slerp(r0, r1, a), weight);
        result.rotation(f, j) = (S.rotation(f, j) * r).normalized();
      }
      const Vec3 d0 = D.root_translation(i0) - s20.root_translation(i0);
      const Vec3 d1 = D.root_translation(i1) - s20.root_translation(i1);
      result.set_root_translation(f, S.root_translation(f) + weight * ((1 - a) * d0 + a * d1));
    }
  }
  return result;
}

}  // namespace meo::diffusion
