// The residual in-betweener (docs/DIFFUSION.md, "Residual in-betweener"): gap samples give the
// network the engine's own spline fill; an untrained network returns the spline; the shipped model
// keeps every frame outside the gap and the keys bit for bit and, on a fixed set of holdout gaps,
// has at most 0.90 times the spline's mean joint error; a missing or damaged model is a clear error.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "manifest.hpp"
#include "meo/core/bvh/bvh_reader.hpp"
#include "meo/core/engine/inbetween.hpp"
#include "meo/core/engine/spline_infiller.hpp"
#include "meo/core/fk.hpp"
#include "meo/core/metrics/masked_gap.hpp"
#include "meo/core/resample.hpp"
#include "meo/core/rig/retarget.hpp"
#include "meo/diffusion/residual_infiller.hpp"

namespace meo::diffusion {
namespace {
namespace fs = std::filesystem;

// The canonical motion of a holdout clip.
Motion holdout_clip(const std::string& relative) {
  for (const auto& row : test::read_manifest()) {
    if (row.path != test::mocap_file(relative)) continue;
    EXPECT_EQ(row.split, "holdout");
    BvhReadOptions ro;
    ro.fps_override = row.true_fps;
    auto src = read_bvh_file(row.path, ro);
    EXPECT_TRUE(src.ok());
    auto canon = retarget_to_canonical(*src);
    EXPECT_TRUE(canon.ok());
    return canon->motion;
  }
  ADD_FAILURE() << relative << " is not in the manifest";
  return {};
}

bool same_frame(const Motion& a, const Motion& b, int f) {
  for (int j = 0; j < a.joint_count(); ++j) {
    const Quat &p = a.rotation(f, j), &q = b.rotation(f, j);
    if (p.w() != q.w() || p.x() != q.x() || p.y() != q.y() || p.z() != q.z()) return false;
  }
  return a.root_translation(f) == b.root_translation(f);
}

// A model folder with an untrained network (its output layer is zero) and a sidecar.
std::string untrained_model(const fs::path& dir) {
  fs::create_directories(dir);
  ResidualInbetweener net(InbetweenerConfig{});
  EXPECT_TRUE(net.save((dir / "inbetween.pt").string()).ok());
  nlohmann::json j = {{"format", "meo-inbetweener"},
                      {"version", 1},
                      {"config", {{"width", 128}, {"blocks", 8}, {"kernel", 5}}},
                      {"features",
                       {{"fps", 20},
                        {"frames", 80},
                        {"mean", std::vector<float>(kChannels, 0.0f)},
                        {"std", std::vector<float>(kChannels, 1.0f)}}}};
  std::ofstream(dir / "inbetween.json") << j.dump();
  return dir.string();
}

TEST(ResidualInbetweener, GapSamplesAreTheSplineFillWithTheKnownFramesExact) {
  const Motion m = holdout_clip("cmu-cc/005_05.bvh");
  auto m20 = resample(m, 20);
  ASSERT_TRUE(m20.ok());
  std::vector<float> window = window_features(*m20, 20, 80, false);
  const std::vector<float> mean(kChannels, 0.0f), sd(kChannels, 1.0f);
  const GapFrames gap{20, 60, {40}};
  const std::vector<float> in = spline_fill(window, 80, gap, m20->skeleton(), 20, mean, sd);
  ASSERT_EQ(in.size(), window.size());
  double inside = 0;
  for (int f = 0; f < 80; ++f) {
    const bool known = f <= 20 || f >= 60 || f == 40;
    for (int c = 0; c < kChannels; ++c) {
      const size_t at = static_cast<size_t>(f * kChannels + c);
      if (known) {
        ASSERT_EQ(in[at], window[at]) << "frame " << f;
      } else {
        inside += std::abs(in[at] - window[at]);
      }
    }
  }
  EXPECT_GT(inside, 1.0) << "inside the gap the input is the spline, not the truth";
  std::mt19937 rng(3);
  for (int i = 0; i < 200; ++i) {
    const GapFrames g = random_gap(80, {}, &rng);
    EXPECT_GE(g.from, 5);
    EXPECT_LE(g.to, 74);
    EXPECT_GE(g.to - g.from, 6);
    for (int k : g.keys) EXPECT_TRUE(k > g.from && k < g.to);
  }
}

TEST(ResidualInbetweener, UntrainedNetworkReturnsTheSpline) {
  const fs::path dir = fs::temp_directory_path() / ("meo-residual-untrained-" + std::to_string(::getpid()));
  auto model = load_residual_model(untrained_model(dir));
  ASSERT_TRUE(model.ok()) << model.status().message();
  ResidualInfiller residual(*model);
  SplineInfiller spline;
  const Motion m = holdout_clip("cmu-cc/005_05.bvh");
  const GapFrames g{120, 240, {180}};
  auto a = inbetween_canonical(m, g, residual), b = inbetween_canonical(m, g, spline);
  ASSERT_TRUE(a.ok() && b.ok()) << a.status().message();
  const auto pa = compute_world_positions(*a, 0, m.frame_count()), pb = compute_world_positions(*b, 0, m.frame_count());
  double worst = 0;
  for (size_t i = 0; i < pa.size(); ++i) worst = std::max(worst, (pa[i] - pb[i]).norm());
  EXPECT_LT(worst, 1e-4) << "metres";
  fs::remove_all(dir);
}

TEST(ResidualInbetweener, MissingOrDamagedModelIsAClearError) {
  const fs::path dir = fs::temp_directory_path() / ("meo-residual-damaged-" + std::to_string(::getpid()));
  auto none = load_residual_model((dir / "nothing").string());
  ASSERT_FALSE(none.ok());
  EXPECT_EQ(none.status().code(), StatusCode::kIoError);
  EXPECT_NE(none.status().message().find("inbetween.json"), std::string::npos);
  untrained_model(dir);
  { std::ofstream(dir / "inbetween.pt", std::ios::trunc) << "not a model"; }
  auto damaged = load_residual_model(dir.string());
  ASSERT_FALSE(damaged.ok());
  EXPECT_EQ(damaged.status().code(), StatusCode::kIoError);
  EXPECT_NE(damaged.status().message().find("inbetween.pt"), std::string::npos);
  auto j = nlohmann::json::parse(std::ifstream(dir / "inbetween.json"));
  j["version"] = 2;
  std::ofstream(dir / "inbetween.json", std::ios::trunc) << j.dump();
  auto version = load_residual_model(dir.string());
  ASSERT_FALSE(version.ok());
  EXPECT_EQ(version.status().code(), StatusCode::kUnsupported);
  fs::remove_all(dir);
}

// A fixed set of holdout gaps (1 s and 2 s, every 4 s of every holdout clip, with the real pose keyed
// at the middle and without a key), filled by the shipped model and by the spline.
TEST(ResidualInbetweener, ShippedModelOnHoldoutGaps) {
  auto model = shared_residual_model("");
  ASSERT_TRUE(model.ok()) << model.status().message();
  ResidualInfiller residual(*model);
  SplineInfiller spline;
  double sum_residual = 0, sum_spline = 0;
  int gaps = 0;
  for (const auto& row : test::read_manifest()) {
    if (row.split != "holdout") continue;
    BvhReadOptions ro;
    ro.fps_override = row.true_fps;
    auto src = read_bvh_file(row.path, ro);
    ASSERT_TRUE(src.ok()) << src.status().message();
    auto canon = retarget_to_canonical(*src);
    ASSERT_TRUE(canon.ok()) << canon.status().message();
    const Motion& m = canon->motion;
    const int ctx = static_cast<int>(std::lround(m.fps()));
    for (double seconds : {1.0, 2.0}) {
      const int len = static_cast<int>(std::lround(seconds * m.fps()));
      for (int from = canon->binding.lead_in_frames + ctx; from + len + ctx < m.frame_count();
           from += static_cast<int>(std::lround(4 * m.fps()))) {
        auto ex = clip(m, from - ctx, len + 2 * ctx + 1);
        ASSERT_TRUE(ex.ok());
        for (bool key : {false, true}) {
          GapFrames g{ctx, ctx + len, {}};
          if (key) g.keys = {ctx + len / 2};
          // The infill itself (before inbetween_canonical restores anything) keeps every frame
          // outside the gap, and the ends, bit for bit.
          auto gap = make_inbetween_gap(*ex, g);
          ASSERT_TRUE(gap.ok());
          auto raw = residual.infill(gap->constraints());
          ASSERT_TRUE(raw.ok()) << raw.status().message();
          for (int f = 0; f < ex->frame_count(); ++f) {
            if (f <= g.from || f >= g.to) {
              ASSERT_TRUE(same_frame(*raw, *ex, f)) << row.path << " frame " << f;
            }
          }
          auto a = inbetween_canonical(*ex, g, residual), b = inbetween_canonical(*ex, g, spline);
          ASSERT_TRUE(a.ok() && b.ok());
          for (int k : g.keys) EXPECT_TRUE(same_frame(*a, *ex, k));
          const Window inside{g.from + 1, g.to - 1};
          sum_residual += gap_joint_error(*ex, *a, inside);
          sum_spline += gap_joint_error(*ex, *b, inside);
          ++gaps;
        }
      }
    }
  }
  ASSERT_GT(gaps, 40);
  const double ratio = sum_residual / sum_spline;
  std::printf("residual/spline mean joint error on %d holdout gaps: %.4f (%.4f m against %.4f m)\n", gaps, ratio,
              sum_residual / gaps, sum_spline / gaps);
  // Issue 26: the test fails when the shipped model's ratio exceeds 0.90 (docs/BENCHMARKS.md,
  // "Residual in-betweener", has the bench's 402 gaps).
  EXPECT_LE(ratio, 0.90) << "the shipped in-betweener is not 10% better than the spline on these gaps";
}

}  // namespace
}  // namespace meo::diffusion
