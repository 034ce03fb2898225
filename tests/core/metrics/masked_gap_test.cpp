// A gap cut into a real walk: one window of the asked size, the truth kept outside it and at its
// keyframe, the motion inside it unknown (interpolated between its ends) and measurably off the
// truth; a gap that does not fit is an error that says so.
#include "meo/core/metrics/masked_gap.hpp"

#include <gtest/gtest.h>

#include "clips.hpp"
#include "meo/core/math/rotation.hpp"
#include "meo/core/rig/canonical_body.hpp"

namespace meo {
namespace {

TEST(MaskedGap, OneWindowAroundTheRealKeyframe) {
  const Motion& truth = test::walk_clip().canonical;
  const int key = 60, half = 20;
  auto gap = mask_gap(truth, key, half);
  ASSERT_TRUE(gap.ok()) << gap.status().message();
  const ConstraintSet c = gap->constraints();
  ASSERT_EQ(c.windows.size(), 1u);
  EXPECT_EQ(c.windows[0].first, key - half);
  EXPECT_EQ(c.windows[0].last, key + half);
  EXPECT_EQ(c.keyframes, std::vector<int>{key});
  for (int j = 0; j < truth.joint_count(); ++j) {
    EXPECT_TRUE(gap->keyed.rotation(key, j).isApprox(truth.rotation(key, j)));
    for (int f : {0, key - half - 1, key + half + 1, truth.frame_count() - 1})
      EXPECT_TRUE(gap->keyed.rotation(f, j).isApprox(truth.rotation(f, j))) << f;
  }
  // Inside, a walk's knee is not where the straight path between the ends puts it.
  const int knee = canonical::kLeftKnee, f = key - half / 2;  // a quarter into the gap
  const double t = static_cast<double>(f - (key - half - 1)) / (2 * half + 2);
  const Quat line = slerp(truth.rotation(key - half - 1, knee), truth.rotation(key + half + 1, knee), t);
  EXPECT_TRUE(gap->keyed.rotation(f, knee).isApprox(line));
  EXPECT_GT(truth.rotation(f, knee).angularDistance(line), 0.05);
  // So the interpolation is measurably off the truth over the window, and the truth is not.
  EXPECT_EQ(gap_joint_error(truth, truth, c.windows[0]), 0.0);
  EXPECT_EQ(gap_rotation_error(truth, truth, c.windows[0]), 0.0);
  EXPECT_GT(gap_joint_error(truth, gap->keyed, c.windows[0]), 0.02);
  EXPECT_GT(gap_rotation_error(truth, gap->keyed, c.windows[0]), 0.02);
}

TEST(MaskedGap, AGapThatDoesNotFitIsAnError) {
  const Motion& truth = test::walk_clip().canonical;
  for (int key : {10, truth.frame_count() - 10}) {
    auto gap = mask_gap(truth, key, 10);
    ASSERT_FALSE(gap.ok());
    EXPECT_EQ(gap.status().code(), StatusCode::kInvalidArgument);
    EXPECT_NE(gap.status().message().find("does not fit"), std::string::npos);
  }
  EXPECT_FALSE(mask_gap(truth, 60, 0).ok());
}

}  // namespace
}  // namespace meo
