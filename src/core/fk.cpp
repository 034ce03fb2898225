#include "meo/core/fk.hpp"

namespace meo {

namespace {

// Joint j's world position and rotation from its parent's (already in pos/rot) and its local values.
inline void place_joint(const Skeleton& sk, const Quat* local, const Vec3* moved, int j, Vec3* pos, Quat* rot) {
  const Joint& joint = sk.joint(j);
  const int slot = sk.translation_slot(j);
  const Vec3& t = slot >= 0 ? moved[slot] : joint.offset;
  const int p = joint.parent;
  if (p < 0) {
    rot[j] = local[j];
    pos[j] = t;
  } else {
    const Quat& pr = rot[p];
    pos[j] = pos[p] + pr * t;
    rot[j] = pr * local[j];
  }
}

}  // namespace

void compute_world_pose(const Motion& motion, int frame, WorldPose* out) {
  const Skeleton& sk = motion.skeleton();
  const int n = sk.joint_count();
  out->positions.resize(static_cast<size_t>(n));
  out->rotations.resize(static_cast<size_t>(n));
  // One block lookup per frame, not per joint (docs/ARCHITECTURE.md, "Forward kinematics, once per stage").
  const Quat* local = motion.frame_rotations(frame);
  const Vec3* moved = motion.frame_translations(frame);
  for (int j = 0; j < n; ++j) place_joint(sk, local, moved, j, out->positions.data(), out->rotations.data());
}

void update_world_pose_below(const Motion& motion, int frame, int joint, WorldPose* pose) {
  const Skeleton& sk = motion.skeleton();
  const int n = sk.joint_count();
  if (joint <= 0 || static_cast<int>(pose->positions.size()) != n || static_cast<int>(pose->rotations.size()) != n) {
    compute_world_pose(motion, frame, pose);
    return;
  }
  const Quat* local = motion.frame_rotations(frame);
  const Vec3* moved = motion.frame_translations(frame);
  // Parents come before children, so one pass in index order from `joint` finds its subtree: a
  // joint is below `joint` when its parent was placed again in this pass.
  std::vector<bool> below(static_cast<size_t>(n - joint), false);
  for (int j = joint; j < n; ++j) {
    const int p = sk.parent(j);
    if (j != joint && (p < joint || !below[static_cast<size_t>(p - joint)])) continue;
    below[static_cast<size_t>(j - joint)] = true;
    place_joint(sk, local, moved, j, pose->positions.data(), pose->rotations.data());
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
