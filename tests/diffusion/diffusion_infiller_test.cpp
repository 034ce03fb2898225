// The diffusion infill with the shipped model (models/, or $MEO_MODEL_DIR): its error on masked
// windows of the holdout clips against the spline's; known frames stay exact; sampling is
// deterministic; the root model runs only where an edit moves the root, and the body model only
// on the limbs an edit moves; bad model folders are clear errors; "auto" falls back.
#include "meo/diffusion/diffusion_infiller.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "clips.hpp"
#include "manifest.hpp"
#include "meo/core/engine/spline_infiller.hpp"
#include "meo/core/log.hpp"
#include "meo/core/metrics/masked_gap.hpp"
#include "meo/core/rig/canonical_body.hpp"
#include "meo/diffusion/infiller_choice.hpp"

namespace meo::diffusion {
namespace {
namespace fs = std::filesystem;

std::shared_ptr<const DiffusionModel> shipped() {
  auto m = shared_model("");
  EXPECT_TRUE(m.ok()) << m.status().message();
  return m.ok() ? *m : nullptr;
}

// Issue 4 asks the shipped model to beat the spline here, and it does, by a thin margin: 0.3% in
// mean joint error, with the rotation error level (docs/DIFFUSION.md, "Where it stands"). A poor
// model misses by far: our first design, conditioned on the masked motion instead of the guide,
// scored 2.3x the spline's error, and the l2-trained models of the first training 3.5% above it.
TEST(DiffusionInfiller, ShippedModelOnMaskedHoldoutWindowsBeatsSpline) {
  auto model = shipped();
  ASSERT_TRUE(model);
  DiffusionInfiller diffusion(model);
  SplineInfiller spline;
  double spline_total = 0, diffusion_total = 0, rs = 0, rd = 0;
  int windows = 0, diffusion_better = 0;
  for (const auto& row : test::read_manifest()) {
    if (row.split != "holdout") continue;
    const auto clip = test::load_clip(row.path, fs::relative(row.path, test::mocap_dir()).string(), 0, 0);
    const Motion& g = clip.canonical;
    const int half = static_cast<int>(std::lround(0.75 * g.fps()));
    // Windows every 1.5 s, a keyframe in the middle of each.
    for (int key = half + 2; key + half + 2 < g.frame_count(); key += 2 * half) {
      const auto gap = mask_gap(g, key, half);
      ASSERT_TRUE(gap.ok()) << gap.status().message();
      const ConstraintSet constraints = gap->constraints();
      const Window w = constraints.windows[0];
      auto s = spline.infill(constraints);
      auto d = diffusion.infill(constraints);
      ASSERT_TRUE(s.ok() && d.ok());
      const double es = gap_joint_error(g, *s, w), ed = gap_joint_error(g, *d, w);
      rs += gap_rotation_error(g, *s, w);
      rd += gap_rotation_error(g, *d, w);
      spline_total += es;
      diffusion_total += ed;
      diffusion_better += ed < es;
      ++windows;
    }
  }
  ASSERT_GE(windows, 40);
  std::printf("rotation error: spline %.4f rad, diffusion %.4f rad\n", rs / windows, rd / windows);
  std::printf("masked holdout windows: %d; mean joint error spline %.4f m, diffusion %.4f m; diffusion closer on %d\n",
              windows, spline_total / windows, diffusion_total / windows, diffusion_better);
  EXPECT_LT(diffusion_total, spline_total);
}

TEST(DiffusionInfiller, KnownFramesExactAndDeterministic) {
  auto model = shipped();
  ASSERT_TRUE(model);
  const auto clip = test::kick_clip();
  const auto m = mask_gap(clip.canonical, 180, 90);
  ASSERT_TRUE(m.ok()) << m.status().message();
  const ConstraintSet constraints = m->constraints();
  DiffusionInfiller a(model), b(model);
  auto x = a.infill(constraints), y = b.infill(constraints);
  ASSERT_TRUE(x.ok() && y.ok());
  const Window w = constraints.windows[0];
  double moved = 0;
  for (int f = 0; f < clip.canonical.frame_count(); ++f) {
    const Motion& want = f == 180 ? m->keyed : m->source;
    for (int j = 0; j < clip.canonical.joint_count(); ++j) {
      ASSERT_EQ(x->rotation(f, j).coeffs(), y->rotation(f, j).coeffs()) << "frame " << f;
      const double d = x->rotation(f, j).angularDistance(want.rotation(f, j));
      if (f < w.first || f > w.last || f == 180) {
        EXPECT_LT(d, 1e-9) << "known frame " << f << " joint " << j;
      } else {
        moved = std::max(moved, d);
      }
    }
  }
  EXPECT_GT(moved, 0.01) << "the diffusion infill changed nothing inside the window";
}

// The source with its right elbow bent 1 rad further at `key`: an edit of one arm, nothing else.
Motion elbow_bent(const Motion& source, int key) {
  Motion keyed = source;
  const int e = canonical::kRightElbow;
  keyed.rotation(key, e) = Quat(Eigen::AngleAxisd(1.0, Vec3::UnitX())) * source.rotation(key, e);
  return keyed;
}

// An edit that leaves the root alone (a bent elbow) keeps the source's root trajectory: the root
// model is not asked to re-invent it. One that moves the root (the hips 10 cm lower) gets a root
// sampled by the root model, which differs from the spline's.
TEST(DiffusionInfiller, TheRootModelRunsOnlyWhereTheEditMovesTheRoot) {
  auto model = shipped();
  ASSERT_TRUE(model);
  const auto clip = test::kick_clip();
  const Motion& source = clip.canonical;
  const int key = 180;
  ConstraintOptions o;
  const Motion elbow = elbow_bent(source, key);
  Motion hips = source;
  hips.set_root_translation(key, source.root_translation(key) - Vec3(0, 0.1, 0));
  DiffusionInfiller diffusion(model);
  SplineInfiller spline;
  // The largest root difference over the window: position (m) plus rotation (rad).
  auto root_gap = [&](const Motion& a, const Motion& b, const Window& w) {
    double d = 0;
    for (int f = w.first; f <= w.last; ++f) {
      d = std::max(d, (a.root_translation(f) - b.root_translation(f)).norm() +
                          a.rotation(f, 0).angularDistance(b.rotation(f, 0)));
    }
    return d;
  };
  const ConstraintSet arm = build_constraints(source, elbow, {key}, {}, o);
  auto a = diffusion.infill(arm);
  ASSERT_TRUE(a.ok()) << a.status().message();
  EXPECT_LT(root_gap(*a, source, arm.windows[0]), 1e-4);
  EXPECT_GT(
      a->rotation(key - 5, canonical::kRightElbow).angularDistance(source.rotation(key - 5, canonical::kRightElbow)),
      0.1);
  const ConstraintSet low = build_constraints(source, hips, {key}, {}, o);
  auto b = diffusion.infill(low);
  auto s = spline.infill(low);
  ASSERT_TRUE(b.ok() && s.ok());
  EXPECT_GT(root_gap(*b, *s, low.windows[0]), 1e-3);
}

// The shipped body model was trained with limb masks, so an edit of one arm leaves the other limbs'
// joints exactly as they were (not re-invented by the model), while the edited arm is the model's.
TEST(DiffusionInfiller, AnArmEditLeavesTheOtherLimbsAsTheyWere) {
  auto model = shipped();
  ASSERT_TRUE(model);
  ASSERT_TRUE(model->limb_masks) << "the shipped body model was trained with limb masks (body.json limb_share)";
  const auto clip = test::kick_clip();
  const Motion& source = clip.canonical;
  const int key = 180, elbow = canonical::kRightElbow;
  const Motion keyed = elbow_bent(source, key);
  const ConstraintSet c = build_constraints(source, keyed, {key}, {}, ConstraintOptions{});
  DiffusionInfiller diffusion(model);
  SplineInfiller spline;
  auto d = diffusion.infill(c);
  auto s = spline.infill(c);
  ASSERT_TRUE(d.ok() && s.ok());
  const Window w = c.windows[0];
  double others = 0, arm = 0;
  for (int f = w.first; f <= w.last; ++f) {
    for (int j = 1; j < source.joint_count(); ++j) {
      const double from_source = d->rotation(f, j).angularDistance(source.rotation(f, j));
      if (limb_of(j) == limb_of(elbow)) {
        arm = std::max(arm, d->rotation(f, j).angularDistance(s->rotation(f, j)));
      } else {
        others = std::max(others, from_source);
      }
    }
  }
  EXPECT_LT(others, 1e-4) << "a limb the edit left alone moved";
  EXPECT_GT(arm, 1e-3) << "the edited arm is the spline's: the body model did nothing";
}

// The lookup without a folder (docs/INSTALL.md, "Installing the build"): beside the library first, the environment
// over everything, and the candidates listed in order.
TEST(DiffusionInfiller, DefaultModelDirIsFoundBesideTheLibrary) {
  const char* saved = std::getenv("MEO_MODEL_DIR");
  const std::string saved_env = saved ? saved : "";
  ::unsetenv("MEO_MODEL_DIR");
  const fs::path prefix = fs::temp_directory_path() / "meo_moved_prefix";
  fs::remove_all(prefix);
  fs::create_directories(prefix / "lib");
  const std::string lib = (prefix / "lib").string(), models = (prefix / "share" / "meo" / "models").string();
  auto dirs = model_dir_candidates(lib);
  ASSERT_GE(dirs.size(), 2u);
  EXPECT_EQ(dirs.front(), models);
  EXPECT_EQ(dirs.back(), MEO_SOURCE_MODEL_DIR);
  // No model beside the library yet: a later candidate that holds one (the source tree's here).
  EXPECT_NE(default_model_dir(lib), models);
  EXPECT_FALSE(default_model_dir(lib).empty());
  fs::create_directories(models);
  std::ofstream(fs::path(models) / "root.json") << "{}";
  EXPECT_EQ(default_model_dir(lib), models);
  EXPECT_NE(default_model_dir(""), models);  // not loaded through libmeo: not looked for beside it
  ::setenv("MEO_MODEL_DIR", "/nonexistent/meo/models", 1);
  EXPECT_EQ(default_model_dir(lib), "/nonexistent/meo/models");  // the environment wins, found or not
  EXPECT_EQ(model_dir_candidates(lib).front(), "/nonexistent/meo/models");
  if (saved) {
    ::setenv("MEO_MODEL_DIR", saved_env.c_str(), 1);
  } else {
    ::unsetenv("MEO_MODEL_DIR");
  }
  fs::remove_all(prefix);
}

TEST(DiffusionInfiller, BadModelFoldersAreClearErrors) {
  const fs::path dir = fs::temp_directory_path() / "meo_bad_model";
  fs::remove_all(dir);
  fs::create_directories(dir);
  auto missing = load_model(dir.string());
  ASSERT_FALSE(missing.ok());
  EXPECT_EQ(missing.status().code(), StatusCode::kIoError);
  EXPECT_NE(missing.status().message().find("root.json"), std::string::npos) << missing.status().message();

  // A copy of the shipped model, then damaged three ways.
  const std::string from = default_model_dir();
  for (const char* f : {"root.json", "root.pt", "body.json", "body.pt"}) fs::copy_file(fs::path(from) / f, dir / f);
  ASSERT_TRUE(load_model(dir.string()).ok());
  {
    const auto size = fs::file_size(dir / "body.pt");
    fs::resize_file(dir / "body.pt", size / 2);
    auto truncated = load_model(dir.string());
    ASSERT_FALSE(truncated.ok());
    EXPECT_EQ(truncated.status().code(), StatusCode::kIoError);
    EXPECT_NE(truncated.status().message().find("body.pt"), std::string::npos) << truncated.status().message();
  }
  {
    std::ifstream in(dir / "root.json");
    std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    const auto at = text.find("\"version\": 1");
    ASSERT_NE(at, std::string::npos);
    text.replace(at, 12, "\"version\": 7");
    std::ofstream(dir / "root.json") << text;
    auto version = load_model(dir.string());
    ASSERT_FALSE(version.ok());
    EXPECT_EQ(version.status().code(), StatusCode::kUnsupported);
    EXPECT_NE(version.status().message().find("version 7"), std::string::npos) << version.status().message();
  }
  auto made = make_infiller("diffusion", dir.string());
  EXPECT_FALSE(made.ok());
  EXPECT_FALSE(make_infiller("splines").ok());
  fs::remove_all(dir);
}

// "auto" is the spline since the in-betweening bench (docs/BENCHMARKS.md, "In-betweening"): it
// loads no model (a folder that does not exist is never looked at) and warns about nothing.
TEST(DiffusionInfiller, AutoIsTheSplineAndLoadsNoModel) {
  std::vector<std::string> warnings;
  set_log_sink([&](LogLevel level, const std::string& m) {
    if (level == LogLevel::kWarning) warnings.push_back(m);
  });
  auto made = make_infiller("auto", "/nonexistent/meo-models");
  ASSERT_TRUE(made.ok());
  const auto clip = test::kick_clip();
  const auto m = mask_gap(clip.canonical, 180, 90);
  ASSERT_TRUE(m.ok()) << m.status().message();
  const ConstraintSet constraints = m->constraints();
  auto out = (*made)->infill(constraints);
  set_log_sink({});
  ASSERT_TRUE(out.ok());
  EXPECT_STREQ((*made)->name(), "spline");
  EXPECT_TRUE(warnings.empty());
  // The same as the spline infill itself.
  SplineInfiller spline;
  auto s = spline.infill(constraints);
  for (int f = 0; f < clip.canonical.frame_count(); ++f) {
    ASSERT_EQ(out->rotation(f, 3).coeffs(), s->rotation(f, 3).coeffs());
  }
}

}  // namespace
}  // namespace meo::diffusion
