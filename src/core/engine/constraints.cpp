#include "meo/core/engine/constraints.hpp"

#include <algorithm>
#include <cmath>

namespace meo {

bool ConstraintSet::is_keyframe(int f) const { return std::binary_search(keyframes.begin(), keyframes.end(), f); }

bool ConstraintSet::in_window(int f) const {
  for (const Window& w : windows) {
    if (f >= w.first && f <= w.last) return true;
  }
  return false;
}

ConstraintSet build_constraints(const Motion& source, const Motion& keyed, std::vector<int> keyframes,
                                std::vector<int> candidates, const ConstraintOptions& options) {
  ConstraintSet c;
  c.source = &source;
  c.keyed = &keyed;
  const int n = source.frame_count();
  std::sort(keyframes.begin(), keyframes.end());
  keyframes.erase(std::unique(keyframes.begin(), keyframes.end()), keyframes.end());
  keyframes.erase(std::remove_if(keyframes.begin(), keyframes.end(), [n](int f) { return f < 0 || f >= n; }),
                  keyframes.end());
  c.keyframes = keyframes;
  const int margin = static_cast<int>(std::lround(options.preserve_margin_seconds * source.fps()));
  const int w = std::max(1, static_cast<int>(std::lround(options.window_seconds * source.fps())));
  std::sort(candidates.begin(), candidates.end());
  candidates.erase(std::unique(candidates.begin(), candidates.end()), candidates.end());
  for (int p : candidates) {
    if (p < 0 || p >= n) continue;
    bool near = false;
    for (int k : keyframes) near = near || std::abs(p - k) <= margin;
    if (!near) c.preserved.push_back(p);
  }
  // Runs of consecutive keyframes, each widened by w on both sides and cut at preserved frames.
  size_t i = 0;
  std::vector<Window> raw;
  while (i < keyframes.size()) {
    size_t j = i;
    while (j + 1 < keyframes.size() && keyframes[j + 1] == keyframes[j] + 1) ++j;
    Window win;
    const int a = keyframes[i], b = keyframes[j];
    int lo = a - w, hi = b + w;
    for (int p : c.preserved) {
      if (p < a && p >= lo) lo = p;
      if (p > b && p <= hi) hi = p;
    }
    // An edit close to a clip end (within a third of the window) is held to that end; one further
    // in fades out at the end frame like anywhere else.
    const int near_end = std::max(1, w / 3);
    win.open_start = lo <= 0 && a < near_end && !std::binary_search(c.preserved.begin(), c.preserved.end(), 0);
    win.open_end =
        hi >= n - 1 && b > n - 1 - near_end && !std::binary_search(c.preserved.begin(), c.preserved.end(), n - 1);
    win.first = std::max(0, lo);
    win.last = std::min(n - 1, hi);
    raw.push_back(win);
    i = j + 1;
  }
  // Merge overlapping windows; a preserved frame between two runs stays an anchor inside the merge.
  for (const Window& win : raw) {
    if (!c.windows.empty() && win.first <= c.windows.back().last) {
      c.windows.back().last = std::max(c.windows.back().last, win.last);
      c.windows.back().open_end = win.open_end;
    } else {
      c.windows.push_back(win);
    }
  }
  return c;
}

}  // namespace meo
