// Retiming for do_change_speed (docs/ENGINE.md, "The pipeline", step 6): a monotone cubic (Fritsch-Carlson) map
// from output time to source time, then slerp resampling. Outside the changed segment and its short
// ramps the map is the identity shifted by whole frames, so those frames are copied unchanged.
#pragma once

#include <string>
#include <vector>

#include "meo/core/motion.hpp"
#include "meo/core/program/typed_program.hpp"
#include "meo/core/status.hpp"

namespace meo {

class TimeWarp {
 public:
  // Knots (output seconds, source seconds), strictly increasing in output time, non-decreasing in source.
  explicit TimeWarp(std::vector<std::pair<double, double>> knots);
  double source_time(double output_time) const;
  double output_duration() const { return knots_.empty() ? 0 : knots_.back().first; }

 private:
  std::vector<std::pair<double, double>> knots_;
  std::vector<double> slopes_;
};

struct SpeedChange {
  program::Speed speed = program::Speed::kFast;
  double start = 0, end = 0;  // source seconds
  double factor = 1;          // segment duration multiplier (fast/slow)
  double hold = 0;            // seconds held (pause)
};

// The warp for one speed change on a clip of `duration` seconds at `fps`; segment lengths are rounded
// to whole frames.
TimeWarp make_speed_warp(const SpeedChange& change, double duration, double fps);

// Resamples `motion` through the warp: output frame i shows source time warp(i / fps). The output's
// size is checked against the frames and frame_joints limits before it is allocated (a program of
// many slow-downs would otherwise grow the motion geometrically; docs/LIMITS.md). Errors: kOutOfRange
// naming the limit.
Expected<Motion> apply_time_warp(const Motion& motion, const TimeWarp& warp);

// A per-frame time map (seconds of another motion, one entry per frame) read at fractional frame
// `frame`, linearly, clamped to its ends; whole frames are read exactly.
double interpolate_time_map(const std::vector<double>& table, double frame);

// Duration multiplier or hold length of a speed for an amount.
double speed_factor(program::Speed speed, program::Amount amount);
double pause_seconds(program::Amount amount);

}  // namespace meo
