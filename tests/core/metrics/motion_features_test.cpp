// FID_g, FID_k and foot skating on cases with known answers.
#include "meo/core/metrics/motion_features.hpp"

#include <gtest/gtest.h>

#include <random>

#include "clips.hpp"
#include "meo/core/rig/canonical_body.hpp"

namespace meo {
namespace {
using namespace canonical;

TEST(Frechet, KnownGaussians) {
  std::mt19937 rng(7);
  std::normal_distribution<double> unit(0.0, 1.0);
  const int n = 20000, d = 3;
  Eigen::MatrixXd a(n, d), b(n, d);
  // a ~ N(0, I); b ~ N((1, 2, 0), diag(4, 1, 9)): FD = 1 + 4 + (1-2)^2 + 0 + (1-3)^2 = 10.
  for (int i = 0; i < n; ++i) {
    for (int k = 0; k < d; ++k) a(i, k) = unit(rng);
    b(i, 0) = 1 + 2 * unit(rng);
    b(i, 1) = 2 + unit(rng);
    b(i, 2) = 3 * unit(rng);
  }
  EXPECT_NEAR(*frechet_distance(a, b), 10.0, 0.3);
  EXPECT_NEAR(*frechet_distance(a, a), 0.0, 1e-9);
  EXPECT_FALSE(frechet_distance(a, Eigen::MatrixXd(5, 2)).ok());
  EXPECT_FALSE(frechet_distance(a.topRows(1), b).ok());
}

Motion standing(const Motion& like, int frames, double fps) { return Motion(like.skeleton(), fps, frames); }

TEST(KineticFeatures, ConstantGlideHasOnlyHorizontalEnergy) {
  const test::Clip c = test::walk_clip();
  Motion glide = standing(c.canonical, 60, 30);
  for (int f = 0; f < 60; ++f)
    glide.set_root_translation(f, glide.root_translation(f) + Vec3(0.0, 0.0, 2.0 * f / 30.0));
  const Eigen::VectorXd k = kinetic_features(glide);
  ASSERT_EQ(k.size(), kKineticFeatures);
  for (int j = 0; j < kJointCount; ++j) {
    EXPECT_NEAR(k[3 * j], 0.5 * 2.0 * 2.0, 1e-9) << j;  // 1/2 v^2 at 2 m/s
    EXPECT_NEAR(k[3 * j + 1], 0.0, 1e-12);
    EXPECT_NEAR(k[3 * j + 2], 0.0, 1e-9);
  }
}

TEST(GeometricFeatures, TPoseAndRaisedHands) {
  const test::Clip c = test::walk_clip();
  const Motion t_pose = standing(c.canonical, 10, 30);
  const Eigen::VectorXd g = geometric_features(t_pose);
  ASSERT_EQ(g.size(), kGeometricFeatures);
  const auto& names = geometric_feature_names();
  ASSERT_EQ(names.size(), static_cast<size_t>(kGeometricFeatures));
  auto value = [&](const Eigen::VectorXd& v, const std::string& name) {
    for (int k = 0; k < kGeometricFeatures; ++k) {
      if (names[static_cast<size_t>(k)] == name) return v[k];
    }
    ADD_FAILURE() << "no feature " << name;
    return -1.0;
  };
  // T-pose: arms out to the sides, level (not above the head), standing on both feet, legs straight.
  EXPECT_EQ(value(g, "left arm raised sideways"), 1.0);
  EXPECT_EQ(value(g, "right arm raised sideways"), 1.0);
  EXPECT_EQ(value(g, "left hand above head"), 0.0);
  EXPECT_EQ(value(g, "left knee bent"), 0.0);
  EXPECT_EQ(value(g, "both feet off the ground"), 0.0);
  EXPECT_EQ(value(g, "hips low"), 0.0);
  // The walk: feet alternate in front of and behind the body, and are raised part of the time.
  const Eigen::VectorXd w = geometric_features(c.canonical);
  EXPECT_GT(value(w, "left foot raised"), 0.1);
  EXPECT_LT(value(w, "left foot raised"), 0.9);
  EXPECT_EQ(value(w, "left hand above head"), 0.0);
}

TEST(FootSkating, PlantedFeetAndSlidingFeet) {
  const test::Clip c = test::walk_clip();
  const Motion still = standing(c.canonical, 30, 30);
  EXPECT_DOUBLE_EQ(foot_skating(still), 0.0);
  Motion slide = standing(c.canonical, 30, 30);
  for (int f = 0; f < 30; ++f) slide.set_root_translation(f, slide.root_translation(f) + Vec3(f / 30.0, 0, 0));
  EXPECT_DOUBLE_EQ(foot_skating(slide), 1.0);  // both feet on the floor, moving at 1 m/s
  const double walk = foot_skating(c.canonical);
  EXPECT_LT(walk, 0.35) << "real walking mostly plants its feet";
}

TEST(Fid, EqualSetsAreZeroAndDifferentSetsAreNot) {
  const std::vector<test::Clip> clips = {test::walk_clip(), test::kick_clip(), test::jump_clip(), test::dance_clip()};
  std::vector<const Motion*> set;
  for (const auto& c : clips) set.push_back(&c.canonical);
  // Four samples of 32 / 66 features: rank-deficient covariances, so only rounding error is left.
  EXPECT_NEAR(*fid_geometric(set, set), 0.0, 1e-6);
  EXPECT_NEAR(*fid_kinetic(set, set), 0.0, 1e-3);
  // A set of motionless bodies is far from real motion in kinetic terms.
  std::vector<Motion> still;
  for (const auto& c : clips) still.push_back(standing(c.canonical, 60, 30));
  std::vector<const Motion*> still_set;
  for (const auto& m : still) still_set.push_back(&m);
  EXPECT_GT(*fid_kinetic(set, still_set), 0.1);
  EXPECT_GT(*fid_geometric(set, still_set), 0.1);
}

}  // namespace
}  // namespace meo
