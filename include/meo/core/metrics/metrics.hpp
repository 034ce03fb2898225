// Distances between motions (docs/ENGINE.md, "Metrics").
#pragma once

#include <vector>

#include "meo/core/motion.hpp"
#include "meo/core/status.hpp"

namespace meo {

// G-MPJPE: mean over frames and joints of the world-space distance (metres) between corresponding
// joints. Both motions need the same skeleton topology and frame count.
Expected<double> g_mpjpe(const Motion& a, const Motion& b);

// `reference` sampled at the given times (seconds), one frame per time: the frame correspondence of
// a retimed edit (EditResult::time_map), so G-MPJPE measures pose change, not retiming.
Motion sample_at_times(const Motion& reference, const std::vector<double>& times);

}  // namespace meo
