#include "meo/core/engine/time_warp.hpp"

#include <algorithm>
#include <cmath>

#include "meo/core/limits.hpp"
#include "meo/core/resample.hpp"

namespace meo {
using program::Amount;
using program::Speed;

TimeWarp::TimeWarp(std::vector<std::pair<double, double>> knots) : knots_(std::move(knots)) {
  const size_t n = knots_.size();
  slopes_.assign(n, 1.0);
  if (n < 2) return;
  std::vector<double> secant(n - 1);
  for (size_t i = 0; i + 1 < n; ++i) {
    secant[i] = (knots_[i + 1].second - knots_[i].second) / (knots_[i + 1].first - knots_[i].first);
  }
  slopes_[0] = secant[0];
  slopes_[n - 1] = secant[n - 2];
  for (size_t i = 1; i + 1 < n; ++i) {
    const double a = secant[i - 1], b = secant[i];
    // Fritsch-Carlson: harmonic mean of the secants, zero at a flat segment, which keeps it monotone.
    slopes_[i] = (a <= 0 || b <= 0) ? 0.0 : 2.0 * a * b / (a + b);
  }
}

double TimeWarp::source_time(double t) const {
  if (knots_.empty()) return t;
  if (t <= knots_.front().first) return knots_.front().second;
  if (t >= knots_.back().first) return knots_.back().second;
  size_t i =
      static_cast<size_t>(std::upper_bound(knots_.begin(), knots_.end(), std::make_pair(t, 1e300)) - knots_.begin()) -
      1;
  i = std::min(i, knots_.size() - 2);
  const auto [x0, y0] = knots_[i];
  const auto [x1, y1] = knots_[i + 1];
  const double h = x1 - x0, u = (t - x0) / h;
  const double h00 = 2 * u * u * u - 3 * u * u + 1, h10 = u * u * u - 2 * u * u + u;
  const double h01 = -2 * u * u * u + 3 * u * u, h11 = u * u * u - u * u;
  return h00 * y0 + h10 * h * slopes_[i] + h01 * y1 + h11 * h * slopes_[i + 1];
}

double interpolate_time_map(const std::vector<double>& table, double x) {
  if (table.empty()) return 0;
  if (std::fabs(x - std::round(x)) < 1e-9) x = std::round(x);
  if (x <= 0) return table.front();
  const double last = static_cast<double>(table.size() - 1);
  if (x >= last) return table.back();
  const size_t i = static_cast<size_t>(std::floor(x));
  const double t = x - static_cast<double>(i);
  return table[i] + t * (table[i + 1] - table[i]);
}

double speed_factor(Speed speed, Amount amount) {
  if (speed == Speed::kFast) return amount == Amount::kSlightly ? 0.75 : amount == Amount::kALot ? 0.35 : 0.5;
  if (speed == Speed::kSlow) return amount == Amount::kSlightly ? 1.35 : amount == Amount::kALot ? 3.0 : 2.0;
  return 1.0;
}

double pause_seconds(Amount amount) { return amount == Amount::kSlightly ? 0.5 : amount == Amount::kALot ? 2.0 : 1.0; }

TimeWarp make_speed_warp(const SpeedChange& c, double duration, double fps) {
  auto whole = [fps](double s) { return std::round(s * fps) / fps; };
  const double s = whole(std::clamp(c.start, 0.0, duration));
  const double e = whole(std::clamp(c.end, s, duration));
  const double ramp = whole(0.15);
  std::vector<std::pair<double, double>> k;
  const double before = std::min(ramp, s);
  k.emplace_back(0.0, 0.0);
  if (s - before > 0) k.emplace_back(s - before, s - before);
  double out_end = 0;
  if (c.speed == Speed::kPause) {
    const double hold = std::max(whole(c.hold), 1.0 / fps);
    if (s > 0 || s - before > 0) k.emplace_back(s, s);
    k.emplace_back(s + hold, s);
    out_end = s + hold;
    const double after = std::min(ramp, duration - s);
    if (after > 0) k.emplace_back(out_end + after, s + after);
    if (duration - s - after > 0) k.emplace_back(out_end + (duration - s), duration);
  } else {
    const double len = std::max(whole((e - s) * c.factor), 1.0 / fps);
    if (s > 0) k.emplace_back(s, s);
    out_end = s + len;
    k.emplace_back(out_end, e);
    const double after = std::min(ramp, duration - e);
    if (after > 0) k.emplace_back(out_end + after, e + after);
    if (duration - e - after > 0) k.emplace_back(out_end + (duration - e), duration);
  }
  // Drop duplicate output times (a segment at the clip start, ramps of zero length).
  std::vector<std::pair<double, double>> clean;
  for (const auto& p : k) {
    if (clean.empty() || p.first > clean.back().first + 1e-9) clean.push_back(p);
  }
  return TimeWarp(std::move(clean));
}

Expected<Motion> apply_time_warp(const Motion& motion, const TimeWarp& warp) {
  const double fps = motion.fps();
  const double frames_d = std::round(warp.output_duration() * fps) + 1;
  if (Status s = check_motion_size(frames_d, motion.joint_count(), "the retimed motion"); !s.ok()) return s;
  const int frames = static_cast<int>(frames_d);
  Motion out(motion.skeleton(), fps, std::max(frames, 1));
  out.set_source_unit_scale(motion.source_unit_scale());
  out.set_source_name(motion.source_name());
  for (int i = 0; i < out.frame_count(); ++i) {
    double t = warp.source_time(i / fps);
    const double x = t * fps;
    if (std::fabs(x - std::round(x)) < 1e-6) t = std::round(x) / fps;  // whole source frames are copied
    sample_at_time(motion, t, &out, i);
  }
  return out;
}

}  // namespace meo
