// Skeleton, Motion, FK and resampling / clip editing.
#include <gtest/gtest.h>

#include "manifest.hpp"
#include "meo/core/bvh/bvh_reader.hpp"
#include "meo/core/fk.hpp"
#include "meo/core/resample.hpp"

namespace meo {
namespace {

// A two-bone arm: root translates, elbow rotates.
Motion make_arm(int frames, double fps) {
  Skeleton sk;
  Joint root;
  root.name = "root";
  root.channels = {Channel::kXpos, Channel::kYpos, Channel::kZpos, Channel::kZrot, Channel::kYrot, Channel::kXrot};
  sk.add_joint(root);
  Joint elbow;
  elbow.name = "elbow";
  elbow.parent = 0;
  elbow.offset = Vec3(1, 0, 0);
  elbow.channels = {Channel::kZrot, Channel::kYrot, Channel::kXrot};
  sk.add_joint(elbow);
  Joint hand;
  hand.name = "elbow_End";
  hand.parent = 1;
  hand.offset = Vec3(1, 0, 0);
  hand.end_site = true;
  sk.add_joint(hand);
  Motion m(sk, fps, frames);
  for (int f = 0; f < frames; ++f) {
    m.set_root_translation(f, Vec3(f * 0.1, 0, 0));
    m.rotation(f, 1) = Quat(Eigen::AngleAxisd(0.5 * kPi * f / std::max(1, frames - 1), Vec3::UnitZ()));
  }
  return m;
}

TEST(Motion, InvalidInputs) {
  const Motion m = make_arm(5, 30);
  EXPECT_EQ(resample(m, 0).status().code(), StatusCode::kInvalidArgument);
  EXPECT_EQ(resample(m, -5).status().code(), StatusCode::kInvalidArgument);
  EXPECT_EQ(resample(m, std::nan("")).status().code(), StatusCode::kInvalidArgument);
  EXPECT_EQ(clip(m, 3, 5).status().code(), StatusCode::kOutOfRange);
  EXPECT_EQ(clip(m, -1, 2).status().code(), StatusCode::kOutOfRange);
  EXPECT_EQ(clip(m, 0, 0).status().code(), StatusCode::kOutOfRange);
  EXPECT_EQ(concatenate(m, make_arm(5, 60)).status().code(), StatusCode::kInvalidArgument);
}

TEST(Motion, ForwardKinematics) {
  const Motion m = make_arm(3, 30);
  WorldPose p;
  compute_world_pose(m, 2, &p);  // elbow bent 90 degrees, root at x = 0.2
  EXPECT_LT((p.positions[1] - Vec3(1.2, 0, 0)).norm(), 1e-12);
  EXPECT_LT((p.positions[2] - Vec3(1.2, 1, 0)).norm(), 1e-12);
  const auto all = compute_world_positions(m, 1, 2);
  ASSERT_EQ(all.size(), 6u);
  EXPECT_LT((all[5] - p.positions[2]).norm(), 1e-12);
}

TEST(Motion, ResampleKeepsDurationAndInterpolates) {
  const Motion m = make_arm(31, 30);  // 1 s
  auto r = resample(m, 20);
  ASSERT_TRUE(r.ok());
  EXPECT_EQ(r->frame_count(), 21);
  EXPECT_DOUBLE_EQ(r->duration(), 1.0);
  // Frame 10 at 20 fps is t = 0.5 s: exactly frame 15 of the source.
  EXPECT_LT(r->rotation(10, 1).angularDistance(m.rotation(15, 1)), 1e-12);
  // Frame 1 at 20 fps is t = 0.05 s, between source frames 1 and 2: slerp.
  const double expect_angle = 0.5 * kPi * 1.5 / 30;
  EXPECT_NEAR(r->rotation(1, 1).angularDistance(Quat::Identity()), expect_angle, 1e-9);
  EXPECT_NEAR(r->root_translation(1).x(), 0.15, 1e-12);
}

TEST(Motion, ClipAndConcatenate) {
  const Motion m = make_arm(10, 30);
  auto a = clip(m, 0, 4);
  auto b = clip(m, 4, 6);
  ASSERT_TRUE(a.ok() && b.ok());
  auto c = concatenate(*a, *b);
  ASSERT_TRUE(c.ok());
  ASSERT_EQ(c->frame_count(), 10);
  for (int f = 0; f < 10; ++f) {
    EXPECT_LT(c->rotation(f, 1).angularDistance(m.rotation(f, 1)), 1e-15);
    EXPECT_EQ(c->root_translation(f), m.root_translation(f));
  }
}

TEST(Motion, ResampleRealClipTo20Fps) {
  BvhReadOptions o;
  o.fps_override = 60;  // salsa headers say 120
  auto m = read_bvh_file(test::mocap_file("cmu-daz/salsa/01.bvh"), o);
  ASSERT_TRUE(m.ok()) << m.status().message();
  auto r = resample(*m, 20);
  ASSERT_TRUE(r.ok());
  EXPECT_NEAR(r->duration(), m->duration(), 1.0 / 20);
  // Every third source frame coincides with a 20 fps frame: same FK.
  WorldPose a, b;
  compute_world_pose(*m, 30, &a);
  compute_world_pose(*r, 10, &b);
  for (size_t j = 0; j < a.positions.size(); ++j) EXPECT_LT((a.positions[j] - b.positions[j]).norm(), 1e-9);
}

}  // namespace
}  // namespace meo
