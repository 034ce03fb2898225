#include "meo/core/fk.hpp"

namespace meo {

void compute_world_pose(const Motion& motion, int frame, WorldPose* out) {
  const Skeleton& sk = motion.skeleton();
  const int n = sk.joint_count();
  out->positions.resize(static_cast<size_t>(n));
  out->rotations.resize(static_cast<size_t>(n));
  for (int j = 0; j < n; ++j) {
    const int p = sk.parent(j);
    const Quat& local = motion.rotation(frame, j);
    const Vec3 t = motion.translation(frame, j);
    if (p < 0) {
      out->rotations[0] = local;
      out->positions[0] = t;
    } else {
      const Quat& pr = out->rotations[static_cast<size_t>(p)];
      out->positions[static_cast<size_t>(j)] = out->positions[static_cast<size_t>(p)] + pr * t;
      out->rotations[static_cast<size_t>(j)] = pr * local;
    }
  }
}

std::vector<Vec3> compute_world_positions(const Motion& motion, int first, int count) {
  std::vector<Vec3> out;
  out.reserve(static_cast<size_t>(count) * static_cast<size_t>(motion.joint_count()));
  WorldPose pose;
  for (int f = first; f < first + count; ++f) {
    compute_world_pose(motion, f, &pose);
    out.insert(out.end(), pose.positions.begin(), pose.positions.end());
  }
  return out;
}

WorldPose rest_pose(const Skeleton& skeleton) {
  Motion m(skeleton, 30.0, 1);
  WorldPose pose;
  compute_world_pose(m, 0, &pose);
  return pose;
}

}  // namespace meo
