#include "meo/core/engine/spline_infiller.hpp"

#include <algorithm>
#include <cmath>

namespace meo {
namespace {

using Offsets = std::vector<Vec3>;  // per joint rotation vector, then the root translation

Vec3 log_quat(const Quat& q0) {
  Quat q = canonical_sign(q0.normalized());
  const double s = q.vec().norm();
  if (s < 1e-12) return 2.0 * q.vec();
  return q.vec() * (2.0 * std::atan2(s, q.w()) / s);
}

Quat exp_vec(const Vec3& v) {
  const double a = v.norm();
  if (a < 1e-15) return Quat(1, 0.5 * v.x(), 0.5 * v.y(), 0.5 * v.z()).normalized();
  return Quat(Eigen::AngleAxisd(a, v / a));
}

Offsets offsets_at(const ConstraintSet& c, int f) {
  const int n = c.source->joint_count();
  Offsets o(static_cast<size_t>(n) + 1);
  for (int j = 0; j < n; ++j) {
    o[static_cast<size_t>(j)] = log_quat(c.keyed->rotation(f, j) * c.source->rotation(f, j).conjugate());
  }
  o[static_cast<size_t>(n)] = c.keyed->root_translation(f) - c.source->root_translation(f);
  return o;
}

struct ControlPoint {
  int frame;
  Offsets value;
  Offsets slope;  // per frame
};

// Limits `slope`, the tangent at one end of the segment p..q, to what keeps the cubic on that
// segment between its end values (Fritsch and Carlson's monotone condition, per component): zero
// where the slope points away from the other end, at most three times the secant otherwise. Two
// keyframes of different ops one frame apart can differ by much more than a frame's motion; their
// difference taken as a slope over a 30-frame blend put the pelvis a metre through the floor.
void limit_slope(Offsets& slope, const ControlPoint& p, const ControlPoint& q) {
  const double len = q.frame - p.frame;
  if (len <= 1) return;
  for (size_t k = 0; k < slope.size(); ++k) {
    for (int a = 0; a < 3; ++a) {
      const double secant = (q.value[k][a] - p.value[k][a]) / len;
      double& m = slope[k][a];
      if (m * secant <= 0.0)
        m = 0.0;
      else if (std::abs(m) > 3.0 * std::abs(secant))
        m = 3.0 * secant;
    }
  }
}

}  // namespace

Expected<Motion> SplineInfiller::infill(const ConstraintSet& c) {
  if (!c.source || !c.keyed) return InvalidArgument("spline infill: constraint set has no motion");
  if (c.keyed->frame_count() != c.source->frame_count() || c.keyed->joint_count() != c.source->joint_count()) {
    return InvalidArgument("spline infill: keyed and source motions differ in shape");
  }
  Motion out = *c.source;
  const int n = c.source->joint_count();
  const size_t width = static_cast<size_t>(n) + 1;
  const Offsets zero(width, Vec3::Zero());
  for (const Window& w : c.windows) {
    // Control points: window ends (zero unless open), preserved frames inside (zero), keyframes.
    std::vector<ControlPoint> cps;
    std::vector<int> keys;
    for (int k : c.keyframes) {
      if (k >= w.first && k <= w.last) keys.push_back(k);
    }
    if (keys.empty()) continue;
    if (!w.open_start) cps.push_back({w.first, zero, zero});
    for (int f = w.first + 1; f < w.last; ++f) {
      if (std::binary_search(c.preserved.begin(), c.preserved.end(), f)) cps.push_back({f, zero, zero});
      if (c.is_keyframe(f)) cps.push_back({f, offsets_at(c, f), zero});
    }
    if (c.is_keyframe(w.first) && !w.open_start) cps.front().value = offsets_at(c, w.first);
    if (w.open_start && (cps.empty() || cps.front().frame != w.first)) {
      // Hold the first keyframe's offset back to the clip start.
      cps.insert(cps.begin(), {w.first, offsets_at(c, keys.front()), zero});
    }
    if (!w.open_end) {
      cps.push_back({w.last, c.is_keyframe(w.last) ? offsets_at(c, w.last) : zero, zero});
    } else if (cps.back().frame != w.last) {
      cps.push_back({w.last, offsets_at(c, keys.back()), zero});
    }
    std::sort(cps.begin(), cps.end(), [](const ControlPoint& x, const ControlPoint& y) { return x.frame < y.frame; });
    // Slopes: finite differences between neighbouring keyframes one frame apart (dense runs keep their
    // own motion), limited at a run's end so the longer segment it starts does not overshoot; zero at
    // anchors and isolated keyframes, which keeps every seam C1.
    for (size_t i = 0; i < cps.size(); ++i) {
      const bool key = c.is_keyframe(cps[i].frame);
      if (!key) continue;
      const bool prev_dense = i > 0 && cps[i - 1].frame == cps[i].frame - 1 && c.is_keyframe(cps[i - 1].frame);
      const bool next_dense =
          i + 1 < cps.size() && cps[i + 1].frame == cps[i].frame + 1 && c.is_keyframe(cps[i + 1].frame);
      if (!prev_dense && !next_dense) continue;
      const ControlPoint& p = prev_dense ? cps[i - 1] : cps[i];
      const ControlPoint& q = next_dense ? cps[i + 1] : cps[i];
      const double span = q.frame - p.frame;
      for (size_t k = 0; k < width; ++k) cps[i].slope[k] = (q.value[k] - p.value[k]) / span;
      // The end of a dense run starts a longer segment: its slope may not overshoot that segment.
      if (!prev_dense && i > 0) limit_slope(cps[i].slope, cps[i - 1], cps[i]);
      if (!next_dense && i + 1 < cps.size()) limit_slope(cps[i].slope, cps[i], cps[i + 1]);
    }
    for (size_t i = 0; i + 1 < cps.size(); ++i) {
      const ControlPoint& p = cps[i];
      const ControlPoint& q = cps[i + 1];
      const double len = q.frame - p.frame;
      for (int f = p.frame; f <= q.frame; ++f) {
        if (c.is_keyframe(f)) {
          for (int j = 0; j < n; ++j) out.rotation(f, j) = c.keyed->rotation(f, j);
          out.set_root_translation(f, c.keyed->root_translation(f));
          continue;
        }
        const double t = len > 0 ? (f - p.frame) / len : 0.0;
        const double h00 = 2 * t * t * t - 3 * t * t + 1, h10 = t * t * t - 2 * t * t + t;
        const double h01 = -2 * t * t * t + 3 * t * t, h11 = t * t * t - t * t;
        bool all_zero = true;
        Offsets v(width);
        for (size_t k = 0; k < width; ++k) {
          v[k] = h00 * p.value[k] + h10 * len * p.slope[k] + h01 * q.value[k] + h11 * len * q.slope[k];
          all_zero = all_zero && v[k].squaredNorm() == 0.0;
        }
        if (all_zero) continue;  // anchors and untouched frames stay bit-identical
        for (int j = 0; j < n; ++j) {
          out.rotation(f, j) = (exp_vec(v[static_cast<size_t>(j)]) * c.source->rotation(f, j)).normalized();
        }
        out.set_root_translation(f, c.source->root_translation(f) + v[static_cast<size_t>(n)]);
      }
    }
  }
  return out;
}

}  // namespace meo
