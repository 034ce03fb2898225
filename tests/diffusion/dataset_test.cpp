// The diffusion dataset on real files: windows, canonicalisation, mirroring, normalisation, the
// files on disk read back, and the splits it refuses.
#include "meo/diffusion/dataset.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "clips.hpp"
#include "manifest.hpp"
#include "meo/core/fk.hpp"
#include "meo/core/resample.hpp"
#include "meo/core/rig/canonical_body.hpp"

namespace meo::diffusion {
namespace {
using namespace canonical;
namespace fs = std::filesystem;

// One folder per process, so that two runs of the suite at once (two build folders) never share one.
fs::path temp_dir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("meo_dataset_test_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(d);
  return d;
}

TEST(Dataset, BuildsNormalisedWindowsOfTheTrainSplit) {
  DatasetOptions o;
  o.manifest = test::mocap_dir() + "/MANIFEST.tsv";
  o.output_dir = temp_dir("train").string();
  o.max_files = 2;
  o.windows_per_shard = 50;
  auto s = build_dataset(o);
  ASSERT_TRUE(s.ok()) << s.status().message();
  EXPECT_EQ(s->files, 2);
  EXPECT_GT(s->windows, 10);
  EXPECT_EQ(s->windows % 2, 0) << "every window is also mirrored";
  auto d = load_dataset(o.output_dir);
  ASSERT_TRUE(d.ok()) << d.status().message();
  EXPECT_EQ(d->windows, s->windows);
  EXPECT_EQ(d->frames, 60);
  EXPECT_EQ(d->channels, kChannels);
  EXPECT_EQ(d->data.size(), static_cast<size_t>(d->windows) * 60 * kChannels);
  // Only train files.
  const auto manifest = *read_manifest(o.manifest);
  for (const auto& f : d->files) {
    for (const auto& e : manifest) {
      if (e.path == f) {
        EXPECT_EQ(e.split, "train") << f;
      }
    }
  }
  // Normalised: each channel that varies has mean 0 and standard deviation 1 over the set.
  const size_t rows = d->data.size() / kChannels;
  for (int c = 0; c < kChannels; ++c) {
    if (d->std[static_cast<size_t>(c)] <= 1e-3f) continue;
    double m = 0, m2 = 0;
    for (size_t r = 0; r < rows; ++r) {
      const double v = d->data[r * kChannels + static_cast<size_t>(c)];
      m += v;
      m2 += v * v;
    }
    m /= static_cast<double>(rows);
    EXPECT_NEAR(m, 0.0, 1e-3) << "channel " << c;
    EXPECT_NEAR(std::sqrt(m2 / static_cast<double>(rows) - m * m), 1.0, 1e-3) << "channel " << c;
  }
  // A holdout set uses the train set's normalisation.
  DatasetOptions h = o;
  h.split = "holdout";
  h.max_files = 1;
  h.output_dir = temp_dir("holdout").string();
  h.normalisation_from = o.output_dir + "/dataset.json";
  ASSERT_TRUE(build_dataset(h).ok());
  auto hd = load_dataset(h.output_dir);
  ASSERT_TRUE(hd.ok());
  EXPECT_EQ(hd->mean, d->mean);
  EXPECT_EQ(hd->std, d->std);
  fs::remove_all(o.output_dir);
  fs::remove_all(h.output_dir);
}

// Playback speeds: each file again at 1.25x, as 4/5 the seconds of motion, whose windows cover more
// of the take (in the first train file, forward jumps, the root travels about 1.2x further).
TEST(Dataset, AddsEachFileAtOtherSpeeds) {
  DatasetOptions o;
  o.manifest = test::mocap_dir() + "/MANIFEST.tsv";
  o.output_dir = temp_dir("speeds").string();
  o.max_files = 1;
  o.mirror = false;
  auto one = build_dataset(o);
  ASSERT_TRUE(one.ok()) << one.status().message();
  auto plain = load_dataset(o.output_dir);
  ASSERT_TRUE(plain.ok());
  o.speeds = {1.0, 1.25};
  o.normalisation_from = o.output_dir + "/dataset.json";
  o.output_dir = temp_dir("speeds2").string();
  auto two = build_dataset(o);
  ASSERT_TRUE(two.ok()) << two.status().message();
  EXPECT_NEAR(two->seconds_of_motion, one->seconds_of_motion * (1 + 1 / 1.25), 0.2);
  EXPECT_GT(two->windows, one->windows);
  EXPECT_LT(two->windows, 2 * one->windows);
  auto both = load_dataset(o.output_dir);
  ASSERT_TRUE(both.ok());
  // The first windows are the plain ones, unchanged; the faster copy's windows travel further.
  const size_t per = 60 * kChannels;
  ASSERT_GE(both->data.size(), plain->data.size());
  EXPECT_TRUE(std::equal(plain->data.begin(), plain->data.end(), both->data.begin()));
  auto travel = [&](const Dataset& d, int from, int to) {
    double sum = 0;
    for (int w = from; w < to; ++w) {
      const float* x = d.data.data() + static_cast<size_t>(w) * per;
      double dx = 0, dz = 0;
      for (int c : {0, 2}) {
        const double a = x[c] * d.std[c] + d.mean[c], b = x[59 * kChannels + c] * d.std[c] + d.mean[c];
        (c == 0 ? dx : dz) = b - a;
      }
      sum += std::hypot(dx, dz);
    }
    return sum / std::max(1, to - from);
  };
  const double slow = travel(*both, 0, one->windows), fast = travel(*both, one->windows, both->windows);
  EXPECT_GT(fast, 1.1 * slow) << "plain " << slow << " m per window, 1.25x " << fast << " m";
  o.speeds = {0.0};
  auto bad = build_dataset(o);
  ASSERT_FALSE(bad.ok());
  EXPECT_NE(bad.status().message().find("speed"), std::string::npos);
  fs::remove_all(o.output_dir);
  fs::remove_all(temp_dir("speeds"));
}

TEST(Dataset, RefusesEvalOnlyAndReportsBadInput) {
  DatasetOptions o;
  o.manifest = test::mocap_dir() + "/MANIFEST.tsv";
  o.output_dir = temp_dir("eval").string();
  o.split = "eval-only";
  auto s = build_dataset(o);
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.status().message().find("eval-only split is never used"), std::string::npos);
  o.split = "no-such-split";
  EXPECT_FALSE(build_dataset(o).ok());
  o.manifest = "/no/such/MANIFEST.tsv";
  o.split = "train";
  EXPECT_FALSE(build_dataset(o).ok());
  EXPECT_FALSE(load_dataset("/no/such/dir").ok());
}

TEST(Dataset, WindowsAreCanonicalisedMirroredAndInvertible) {
  const test::Clip c = test::walk_clip();
  auto m20 = resample(c.canonical, 20.0);
  ASSERT_TRUE(m20.ok());
  const int first = 10, frames = 40;
  const auto x = window_features(*m20, first, frames, false);
  ASSERT_EQ(x.size(), static_cast<size_t>(frames) * kChannels);
  EXPECT_NEAR(x[0], 0.0, 1e-6);  // root x at the first frame
  EXPECT_NEAR(x[2], 0.0, 1e-6);  // root z
  const Motion back = motion_from_features(x, frames, m20->skeleton(), 20.0);
  WorldPose p;
  compute_world_pose(back, 0, &p);
  Vec3 left = p.positions[kLeftHip] - p.positions[kRightHip];
  left.y() = 0;
  const Vec3 fwd = left.normalized().cross(Vec3::UnitY());
  EXPECT_NEAR(fwd.z(), 1.0, 1e-6) << "facing +Z at the first frame";
  // The body's own shape is unchanged: joint positions relative to the pelvis match up to the heading.
  WorldPose q, q0;
  compute_world_pose(*m20, first, &q0);
  Vec3 l0 = q0.positions[kLeftHip] - q0.positions[kRightHip];
  l0.y() = 0;
  const Vec3 f0 = l0.normalized().cross(Vec3::UnitY());
  const Quat turn(Eigen::AngleAxisd(-std::atan2(f0.x(), f0.z()), Vec3::UnitY()));
  for (int f = 0; f < frames; f += 7) {
    compute_world_pose(back, f, &p);
    compute_world_pose(*m20, first + f, &q);
    for (int j = 0; j < kJointCount; ++j) {
      const Vec3 a = p.positions[static_cast<size_t>(j)] - p.positions[kPelvis];
      const Vec3 b = turn * (q.positions[static_cast<size_t>(j)] - q.positions[kPelvis]);
      EXPECT_LT((a - b).norm(), 1e-5) << "frame " << f << " joint " << j;
    }
  }
  // Mirrored: root x flips, contacts swap sides, the left wrist goes where the right one was.
  const auto mx = window_features(*m20, first, frames, true);
  const Motion mback = motion_from_features(mx, frames, m20->skeleton(), 20.0);
  WorldPose mp;
  for (int f = 0; f < frames; f += 5) {
    const size_t b = static_cast<size_t>(f) * kChannels;
    EXPECT_NEAR(mx[b + 0], -x[b + 0], 1e-5);
    EXPECT_NEAR(mx[b + 2], x[b + 2], 1e-5);
    EXPECT_EQ(mx[b + kChannels - 2], x[b + kChannels - 1]);
    compute_world_pose(back, f, &p);
    compute_world_pose(mback, f, &mp);
    const Vec3 r = p.positions[kRightWrist] - p.positions[kPelvis];
    const Vec3 l = mp.positions[kLeftWrist] - mp.positions[kPelvis];
    EXPECT_LT((l - Vec3(-r.x(), r.y(), r.z())).norm(), 0.03) << "frame " << f;
  }
}

}  // namespace
}  // namespace meo::diffusion
