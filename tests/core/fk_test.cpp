// Forward kinematics on real clips: the per-frame pass, and the subtree update PoseEditor uses after
// changing one joint, which must agree with a full pass bit for bit.
#include "meo/core/fk.hpp"

#include <gtest/gtest.h>

#include <cstring>
#include <random>

#include "clips.hpp"
#include "meo/core/bvh/bvh_reader.hpp"

namespace meo {
namespace {

void expect_same_pose(const WorldPose& a, const WorldPose& b, int joint) {
  ASSERT_EQ(a.positions.size(), b.positions.size());
  for (size_t j = 0; j < a.positions.size(); ++j) {
    ASSERT_EQ(std::memcmp(&a.positions[j], &b.positions[j], sizeof(Vec3)), 0) << "joint " << j << " after " << joint;
    ASSERT_EQ(std::memcmp(&a.rotations[j], &b.rotations[j], sizeof(Quat)), 0) << "joint " << j << " after " << joint;
  }
}

// Changes one joint after another on a copy and keeps a pose up to date with the subtree update.
void check_updates(Motion motion) {
  std::mt19937 g(3);
  std::uniform_int_distribution<int> joint(0, motion.joint_count() - 1), frame(0, motion.frame_count() - 1);
  for (int trial = 0; trial < 40; ++trial) {
    const int f = frame(g);
    WorldPose pose;
    compute_world_pose(motion, f, &pose);
    for (int change = 0; change < 6; ++change) {
      const int j = joint(g);
      motion.rotation(f, j) =
          (motion.rotation(f, j) * Quat(Eigen::AngleAxisd(0.3, Vec3(1, 2, 3).normalized()))).normalized();
      if (j == 0) motion.set_root_translation(f, motion.root_translation(f) + Vec3(0.01, 0, 0.02));
      update_world_pose_below(motion, f, j, &pose);
      WorldPose full;
      compute_world_pose(motion, f, &full);
      expect_same_pose(pose, full, j);
    }
  }
}

TEST(Fk, SubtreeUpdateMatchesAFullPassOnTheCanonicalBody) { check_updates(test::walk_clip().canonical); }

TEST(Fk, SubtreeUpdateMatchesAFullPassOnASourceRig) {
  auto source = read_bvh_file(std::string(MEO_MOCAP_DIR) + "/cmu-cc/007_01.bvh");
  ASSERT_TRUE(source.ok()) << source.status().message();
  check_updates(*source);
}

TEST(Fk, WorldPositionsAreTheFramesPoses) {
  const Motion m = test::kick_clip().canonical;
  const std::vector<Vec3> all = compute_world_positions(m, 3, 5);
  ASSERT_EQ(all.size(), static_cast<size_t>(5 * m.joint_count()));
  WorldPose pose;
  compute_world_pose(m, 6, &pose);
  for (int j = 0; j < m.joint_count(); ++j)
    EXPECT_EQ(all[static_cast<size_t>(3 * m.joint_count() + j)], pose.positions[j]);
  // The root is placed at its translation, and a child at its parent plus the rotated offset.
  EXPECT_EQ(pose.positions[0], m.root_translation(6));
  const int child = 1, parent = m.skeleton().parent(child);
  EXPECT_TRUE(
      pose.positions[child].isApprox(pose.positions[parent] + pose.rotations[parent] * m.translation(6, child)));
}

}  // namespace
}  // namespace meo
