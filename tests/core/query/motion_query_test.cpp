// Motion queries on real clips: extrema agree with a brute-force scan of FK positions, foot contacts
// are where the feet are low and still, answers hold at another frame rate, and the clip ends are
// handled.
#include "meo/core/query/motion_query.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "clips.hpp"
#include "meo/core/fk.hpp"
#include "meo/core/resample.hpp"
#include "meo/core/rig/canonical_body.hpp"

namespace meo {
namespace {
using namespace canonical;

TEST(MotionQuery, ExtremaMatchABruteForceScan) {
  const test::Clip c = test::kick_clip();
  const MotionAnalysis a(c.canonical, c.body_height);
  const auto pos = compute_world_positions(c.canonical, 0, c.canonical.frame_count());
  for (int j : {kLeftAnkle, kRightWrist, kPelvis, kHead}) {
    int hi = 0, lo = 0, far = 0;
    auto p = [&](int f) { return pos[static_cast<size_t>(f) * kJointCount + static_cast<size_t>(j)]; };
    auto d = [&](int f) {
      Vec3 v = p(f) - pos[static_cast<size_t>(f) * kJointCount];
      v.y() = 0;
      return v.norm();
    };
    for (int f = 1; f < c.canonical.frame_count(); ++f) {
      if (p(f).y() > p(hi).y()) hi = f;
      if (p(f).y() < p(lo).y()) lo = f;
      if (d(f) > d(far)) far = f;
    }
    EXPECT_EQ(*a.moment_frame(j, "highest"), hi);
    EXPECT_EQ(*a.moment_frame(j, "lowest"), lo);
    if (j != kPelvis) {
      EXPECT_EQ(*a.moment_frame(j, "furthest_from_body"), far);
    }
    // Mid-range height lies between the extremes, at mid height.
    const int mid = *a.moment_frame(j, "midrange_height");
    EXPECT_GE(mid, std::min(hi, lo));
    EXPECT_LE(mid, std::max(hi, lo));
  }
}

TEST(MotionQuery, StreamingScanAgreesWithTheAnalysis) {
  const test::Clip c = test::dance_clip();
  const MotionAnalysis a(c.canonical, c.body_height);
  for (int j : {kLeftWrist, kRightAnkle, kHead}) {
    for (const char* m : {"highest", "lowest", "midrange_height", "furthest_from_body", "closest_to_body"}) {
      EXPECT_EQ(*scan_moment(c.canonical, j, m), *a.moment_frame(j, m)) << m << " joint " << j;
    }
  }
  EXPECT_FALSE(scan_moment(c.canonical, kLeftAnkle, "touches_ground").ok());
}

TEST(MotionQuery, WalkContactsAreLowAndStill) {
  const test::Clip c = test::walk_clip();
  const MotionAnalysis a(c.canonical, c.body_height);
  for (int ankle : {kLeftAnkle, kRightAnkle}) {
    const auto runs = a.contact_runs(ankle);
    EXPECT_GE(runs.size(), 2u) << "a 2.9 s walk plants each foot at least twice";
    int air = 0;
    for (int f = 0; f < a.frame_count(); ++f) air += a.in_contact(f, ankle) ? 0 : 1;
    EXPECT_GT(air, a.frame_count() / 5) << "and swings it in between";
    // The foot's lowest point (heel or toe: a planted foot rolls from one to the other) is lower and
    // slower on the ground than in the air, on average.
    const int toe = ankle == kLeftAnkle ? kLeftFoot : kRightFoot;
    double h[2] = {0, 0}, v[2] = {0, 0};
    int n[2] = {0, 0};
    for (int f = 1; f < a.frame_count(); ++f) {
      const int low = a.position(f, toe).y() < a.position(f, ankle).y() ? toe : ankle;
      const int k = a.in_contact(f, ankle) ? 0 : 1;
      h[k] += a.position(f, low).y();
      v[k] += Vec3(a.position(f, low) - a.position(f - 1, low)).cwiseProduct(Vec3(1, 0, 1)).norm() * a.fps();
      ++n[k];
    }
    EXPECT_LT(h[0] / n[0] + 0.03, h[1] / n[1]);
    EXPECT_LT(v[0] / n[0], 0.35);
    EXPECT_GT(v[1] / n[1], 1.0);
    auto touch = a.moment_frame(ankle, "touches_ground");
    ASSERT_TRUE(touch.ok());
    EXPECT_TRUE(a.in_contact(*touch, ankle));
    EXPECT_FALSE(a.in_contact(*touch - 1, ankle));
  }
}

TEST(MotionQuery, AnswersDoNotDependOnTheFrameRate) {
  const test::Clip c = test::walk_clip();
  auto slow = resample(c.canonical, 30.0);
  ASSERT_TRUE(slow.ok());
  const MotionAnalysis a60(c.canonical, c.body_height), a30(*slow, c.body_height);
  for (const char* moment : {"highest", "lowest", "touches_ground", "leaves_ground"}) {
    for (int j : {kLeftAnkle, kRightAnkle}) {
      const double t60 = *a60.moment_frame(j, moment) / 60.0;
      const double t30 = *a30.moment_frame(j, moment) / 30.0;
      EXPECT_NEAR(t60, t30, 2.0 / 30.0) << moment << " joint " << j;
    }
  }
  const double v60 = a60.next_significant_extremum(kRightWrist, 30) / 60.0;
  const double v30 = a30.next_significant_extremum(kRightWrist, 15) / 30.0;
  EXPECT_NEAR(v60, v30, 3.0 / 30.0);
}

TEST(MotionQuery, NextSignificantExtremumIsAQuarterToOneAndAHalfSecondsLater) {
  const test::Clip c = test::kick_clip();
  const MotionAnalysis a(c.canonical, c.body_height);
  const double fps = a.fps();
  for (int f : {0, 60, 120, 200}) {
    const int e = a.next_significant_extremum(kLeftAnkle, f);
    EXPECT_GE((e - f) / fps, 0.25 - 1e-9) << f;
    EXPECT_LE((e - f) / fps, 1.5 + 1e-9) << f;
  }
  // Defined at the clip end.
  EXPECT_EQ(a.next_significant_extremum(kLeftAnkle, a.frame_count() - 1), a.frame_count() - 1);
}

TEST(MotionQuery, FootEventsThatNeverHappenAreErrors) {
  // A body standing still in its rest pose never leaves the ground.
  const test::Clip c = test::walk_clip();
  Motion still(c.canonical.skeleton(), 30, 30);
  const MotionAnalysis a(still, c.body_height);
  EXPECT_TRUE(a.in_contact(10, kLeftAnkle));
  auto r = a.moment_frame(kLeftAnkle, "leaves_ground");
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.status().message().find("left_foot never leaves the ground"), std::string::npos) << r.status().message();
}

TEST(MotionQuery, ImportantFramesAreSignificantExtrema) {
  const test::Clip c = test::kick_clip();
  const MotionAnalysis a(c.canonical, c.body_height);
  const auto frames = a.important_frames();
  EXPECT_FALSE(frames.empty());
  EXPECT_NE(std::find(frames.begin(), frames.end(), *a.moment_frame(kLeftAnkle, "highest")), frames.end())
      << "the top of the kick is preserved";
}

}  // namespace
}  // namespace meo
