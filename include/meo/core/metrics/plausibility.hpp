// Is the edit physically plausible? (docs/ENGINE.md, "Plausibility"). Measured on the edited
// stretch against the loaded motion, frame for frame (before any retiming): planted feet kept or
// lost, the worst rise of a planted foot and the worst ground penetration, foot skating, joint
// angular velocity and acceleration, and the jerk at the edges of each edit window. The source's own
// numbers are given beside the edit's, so "more than the source" can be read off.
#pragma once

#include <string>
#include <vector>

#include "meo/core/engine/constraints.hpp"
#include "meo/core/query/motion_query.hpp"

namespace meo {

struct Plausibility {
  // Foot-frames planted in the source (left and right ankles counted apart), and of those the ones
  // whose ankle ended more than kPlantedTolerance from its source place. Frames where an op moves
  // that foot on purpose (a kick, a step, a jump: foot_cleanup.hpp) are left out of both counts.
  int planted_frames = 0;
  int planted_lost = 0;
  double worst_rise = 0;  // m: the highest a planted ankle rose above its source place
  double worst_penetration =
      0;  // m: the deepest an ankle or toe went below its lowest point in the source (in the windows)
  double skating = 0, skating_source = 0;  // m/s: mean horizontal speed of the planted feet
  // deg/s and deg/s^2, any joint, inside the edit windows (and 2 frames around them), where the edit
  // differs from the source
  double max_angular_velocity = 0, max_angular_velocity_source = 0;
  double max_angular_acceleration = 0, max_angular_acceleration_source = 0;
  double edge_jerk = 0, edge_jerk_source = 0;  // m/s^3: the largest joint jerk within 2 frames of a window edge
  std::string problem;  // what breaks plausibility, in words ("" when nothing: no lost contact, no penetration)
  bool plausible() const { return problem.empty(); }
  double lost_fraction() const { return planted_frames ? static_cast<double>(planted_lost) / planted_frames : 0.0; }
};

constexpr double kPlantedTolerance = 0.02;      // m: a planted foot within 2 cm of its place is kept
constexpr double kPenetrationTolerance = 0.02;  // m

// `before` analyses the loaded motion, `after` the edited one (same frame count). `left_moved` /
// `right_moved`: per frame, that foot was asked to move there (empty: never). `windows` are the edit
// windows (frames).
Plausibility measure_plausibility(const MotionAnalysis& before, const MotionAnalysis& after,
                                  const std::vector<bool>& left_moved, const std::vector<bool>& right_moved,
                                  const std::vector<Window>& windows);

}  // namespace meo
