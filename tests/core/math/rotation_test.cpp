#include "meo/core/math/rotation.hpp"

#include <gtest/gtest.h>

#include <random>

namespace meo {
namespace {

Quat random_quat(std::mt19937& rng) {
  std::normal_distribution<double> n(0, 1);
  return Quat(n(rng), n(rng), n(rng), n(rng)).normalized();
}

double angle_between(const Quat& a, const Quat& b) { return a.angularDistance(b); }

TEST(Rotation, EulerRoundTripAllSixOrders) {
  std::mt19937 rng(7);
  const EulerOrder orders[] = {{0, 1, 2}, {0, 2, 1}, {1, 0, 2}, {1, 2, 0}, {2, 0, 1}, {2, 1, 0}};
  for (const auto& order : orders) {
    for (int i = 0; i < 500; ++i) {
      const Quat q = random_quat(rng);
      const Vec3 e = euler_from_quat(q, order);
      EXPECT_LT(angle_between(quat_from_euler(e, order), q), 1e-9);
    }
  }
}

TEST(Rotation, EulerGimbalLock) {
  const EulerOrder zxy{2, 0, 1};
  const Quat q = quat_from_euler(Vec3(0.3, kPi / 2, -0.4), zxy);
  EXPECT_LT(angle_between(quat_from_euler(euler_from_quat(q, zxy), zxy), q), 1e-7);
}

TEST(Rotation, EulerMatchesIntrinsicProduct) {
  // BVH "Zrotation Xrotation Yrotation" means R = Rz * Rx * Ry.
  const Quat expect = Quat(Eigen::AngleAxisd(0.5, Vec3::UnitZ())) * Quat(Eigen::AngleAxisd(-0.2, Vec3::UnitX())) *
                      Quat(Eigen::AngleAxisd(1.1, Vec3::UnitY()));
  EXPECT_LT(angle_between(quat_from_euler(Vec3(0.5, -0.2, 1.1), {2, 0, 1}), expect), 1e-12);
}

TEST(Rotation, SixDRoundTripAndRepair) {
  std::mt19937 rng(3);
  for (int i = 0; i < 200; ++i) {
    const Quat q = random_quat(rng);
    EXPECT_LT(angle_between(quat_from_rot6d(rot6d_from_quat(q)), q), 1e-9);
  }
  // Non-orthogonal input still yields a rotation.
  const Quat r = quat_from_rot6d({2, 0, 0, 1, 1, 0});
  EXPECT_NEAR(r.norm(), 1.0, 1e-12);
  EXPECT_LT((r * Vec3::UnitX() - Vec3::UnitX()).norm(), 1e-12);
}

TEST(Rotation, SlerpTakesShortestArc) {
  const Quat a = Quat::Identity();
  const Quat b(Eigen::AngleAxisd(1.0, Vec3::UnitY()));
  const Quat neg_b(-b.w(), -b.x(), -b.y(), -b.z());
  EXPECT_NEAR(angle_between(slerp(a, neg_b, 0.5), Quat(Eigen::AngleAxisd(0.5, Vec3::UnitY()))), 0, 1e-12);
}

TEST(Rotation, BestFitRecoversRotation) {
  std::mt19937 rng(11);
  const Quat q = random_quat(rng);
  std::vector<Vec3> a = {Vec3(1, 0, 0), Vec3(0, 1, 0.2), Vec3(-0.3, 0.1, 1)};
  std::vector<Vec3> b;
  for (const auto& v : a) b.push_back(q * v);
  EXPECT_LT(angle_between(best_fit_rotation(a, b, {1, 1, 1}), q), 1e-9);
}

TEST(Rotation, AlignTwoAxes) {
  const Quat r = align_two_axes(Vec3::UnitX(), Vec3::UnitZ(), Vec3(0, -1, 0), Vec3(0, 0, 1));
  EXPECT_LT((r * Vec3::UnitX() - Vec3(0, -1, 0)).norm(), 1e-12);
  EXPECT_LT((r * Vec3::UnitZ() - Vec3(0, 0, 1)).norm(), 1e-12);
  // Secondary opposite to the swung one: a half turn about the primary.
  const Quat h = align_two_axes(Vec3::UnitY(), Vec3::UnitZ(), Vec3::UnitY(), -Vec3::UnitZ());
  EXPECT_LT((h * Vec3::UnitY() - Vec3::UnitY()).norm(), 1e-9);
  EXPECT_LT((h * Vec3::UnitZ() + Vec3::UnitZ()).norm(), 1e-9);
}

}  // namespace
}  // namespace meo
