// The denoiser trains: on a tiny subset of the train split a few steps lower the held-fixed
// evaluation loss, and a save/load round trip gives identical predictions. Missing or damaged model
// files are clear errors.
#include "meo/diffusion/denoiser.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "manifest.hpp"
#include "meo/diffusion/dataset.hpp"

namespace meo::diffusion {
namespace {
namespace fs = std::filesystem;

// One train file's windows (every 10 frames), built afresh under DIR/data.
Expected<Dataset> tiny_dataset(const fs::path& dir) {
  fs::remove_all(dir);
  DatasetOptions o;
  o.manifest = test::mocap_dir() + "/MANIFEST.tsv";
  o.output_dir = (dir / "data").string();
  o.max_files = 1;
  o.stride = 10;
  auto built = build_dataset(o);
  if (!built.ok()) return built.status();
  return load_dataset(o.output_dir);
}

TEST(Denoiser, LossFallsAndSaveLoadRoundTrips) {
  const fs::path dir = fs::temp_directory_path() / "meo_denoiser_test";
  auto d = tiny_dataset(dir);
  ASSERT_TRUE(d.ok()) << d.status().message();

  DenoiserConfig c;
  c.width = 64;
  c.layers = 2;
  c.heads = 4;
  c.diffusion_steps = 100;
  Denoiser model(c);
  EXPECT_GT(model.parameter_count(), 10000);
  TrainOptions t;
  t.batch = 16;
  t.learning_rate = 1e-3;
  const double before = model.evaluate(d->data, d->windows, t, 7);
  EXPECT_EQ(before, model.evaluate(d->data, d->windows, t, 7)) << "evaluation is deterministic";
  double last = 0;
  for (int i = 0; i < 100; ++i) last = model.train_step(d->data, d->windows, t).loss;
  const double after = model.evaluate(d->data, d->windows, t, 7);
  std::printf("denoiser test: evaluation loss %.4f -> %.4f after 100 steps (last batch %.4f)\n", before, after, last);
  // The untrained model already returns the guide (the loss starts at the guide's error): training
  // must improve on it.
  EXPECT_LT(after, 0.9 * before);

  const std::string path = (dir / "model.pt").string();
  ASSERT_TRUE(model.save(path).ok());
  c.seed = 99;  // different initial weights, replaced by the file's
  Denoiser again(c);
  ASSERT_TRUE(again.load(path).ok());
  const size_t n = static_cast<size_t>(c.frames) * static_cast<size_t>(c.channels);
  std::vector<float> x(d->data.begin(), d->data.begin() + static_cast<long>(n)), mask(n, 1.0f);
  for (size_t i = n / 3; i < n / 2; ++i) mask[i] = 0.0f;
  EXPECT_EQ(model.predict(x, x, mask, 50), again.predict(x, x, mask, 50));

  // Sampling: known entries come back exactly, the same seed gives the same motion, unknown entries
  // are filled, and a full guide weight pulls them onto the guide.
  const auto a = again.sample(x, mask, nullptr, 10, 0.0, 3);
  EXPECT_EQ(a, again.sample(x, mask, nullptr, 10, 0.0, 3));
  EXPECT_NE(a, again.sample(x, mask, nullptr, 10, 0.0, 4));
  bool filled = false;
  for (size_t i = 0; i < n; ++i) {
    if (mask[i] == 1.0f) {
      ASSERT_EQ(a[i], x[i]) << i;
    } else {
      ASSERT_TRUE(std::isfinite(a[i])) << i;
      filled = filled || a[i] != x[i];
    }
  }
  EXPECT_TRUE(filled);
  std::vector<float> guide(n, 0.25f);
  const auto guided = again.sample(x, mask, &guide, 1, 1.0, 3);  // one step at t = T-1: lambda ~ 1
  for (size_t i = n / 3; i < n / 2; ++i) EXPECT_NEAR(guided[i], 0.25f, 0.05f) << i;

  // Damaged files are errors, not crashes.
  {
    std::ofstream bad(dir / "bad.pt");
    bad << "not a model";
  }
  auto s = again.load((dir / "bad.pt").string());
  EXPECT_FALSE(s.ok());
  EXPECT_NE(s.message().find("bad.pt"), std::string::npos);
  EXPECT_FALSE(again.load((dir / "missing.pt").string()).ok());
  DenoiserConfig other = c;
  other.width = 32;
  Denoiser small(other);
  EXPECT_FALSE(small.load(path).ok()) << "a model of another shape";
  fs::remove_all(dir);
}

// The body model as shipped is trained: absolute error in the motion's units (channel weights), the
// root a guess on unknown frames, dropout. Its loss falls too.
TEST(Denoiser, BodyModelWithAbsoluteErrorLossTrains) {
  const fs::path dir = fs::temp_directory_path() / "meo_denoiser_test_body";
  auto d = tiny_dataset(dir);
  ASSERT_TRUE(d.ok()) << d.status().message();
  DenoiserConfig c;
  c.role = Role::kBody;
  c.width = 64;
  c.layers = 2;
  c.diffusion_steps = 100;
  c.dropout = 0.1;
  Denoiser model(c);
  TrainOptions t;
  t.batch = 16;
  t.learning_rate = 1e-3;
  t.channel_weight = d->std;
  const double before = model.evaluate(d->data, d->windows, t, 7);
  TrainOptions squared = t;
  squared.channel_weight.clear();
  EXPECT_NE(before, model.evaluate(d->data, d->windows, squared, 7)) << "the weights change the loss";
  for (int i = 0; i < 200; ++i) model.train_step(d->data, d->windows, t);
  const double after = model.evaluate(d->data, d->windows, t, 7);
  std::printf("body model, absolute error: evaluation loss %.4f -> %.4f after 200 steps\n", before, after);
  EXPECT_LT(after, 0.9 * before);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace meo::diffusion
