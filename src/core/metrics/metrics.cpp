#include "meo/core/metrics/metrics.hpp"

#include "meo/core/fk.hpp"
#include "meo/core/resample.hpp"

namespace meo {

Expected<double> g_mpjpe(const Motion& a, const Motion& b) {
  if (!a.skeleton().same_topology(b.skeleton()))
    return InvalidArgument("g_mpjpe: the motions have different skeletons");
  if (a.frame_count() != b.frame_count()) {
    return InvalidArgument("g_mpjpe: frame counts differ (" + std::to_string(a.frame_count()) + " and " +
                           std::to_string(b.frame_count()) + ")");
  }
  if (a.frame_count() == 0) return InvalidArgument("g_mpjpe: the motions have no frames");
  WorldPose pa, pb;
  double sum = 0;
  for (int f = 0; f < a.frame_count(); ++f) {
    compute_world_pose(a, f, &pa);
    compute_world_pose(b, f, &pb);
    for (size_t j = 0; j < pa.positions.size(); ++j) sum += (pa.positions[j] - pb.positions[j]).norm();
  }
  return sum / (static_cast<double>(a.frame_count()) * static_cast<double>(a.joint_count()));
}

Motion sample_at_times(const Motion& reference, const std::vector<double>& times) {
  Motion out(reference.skeleton(), reference.fps(), static_cast<int>(times.size()));
  for (size_t i = 0; i < times.size(); ++i) sample_at_time(reference, times[i], &out, static_cast<int>(i));
  return out;
}

}  // namespace meo
