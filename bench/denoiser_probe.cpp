// What the body model adds to its guide, in its own feature space: on windows of a dataset (the
// holdout set), a 1.5 s gap around a known middle frame, with the engine's gap guide (the line
// between the gap's ends plus the keyframe's offset along smoothsteps). Prints the error of the guide,
// of a 10-step DDIM sample and of the one-step estimate (at t = T, no guide weight: the model's own
// answer), as the squared error of normalised channels and as the mean per-joint error in the motion's
// units, with the real root known on every frame and with the guide's root on the gap's frames (as
// in the engine, where the root there is a guess), and with the root model's root; and the root
// model's root position error against the guide's.
// Usage: denoiser_probe --data DATASET_DIR [--model-dir DIR] [--windows N]
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "meo/diffusion/dataset.hpp"
#include "meo/diffusion/denoiser.hpp"
#include "meo/diffusion/diffusion_infiller.hpp"

namespace {

using namespace meo::diffusion;

struct Errors {
  double squared = 0, per_joint = 0;
  int entries = 0, joints = 0;
};

// Accumulates the error of `y` against `x` on the gap's frames (not the key), body channels only.
void add(const std::vector<float>& y, const std::vector<float>& x, const std::vector<float>& sd, int a, int k, int b,
         Errors* e) {
  const int C = kChannels;
  for (int f = a + 1; f < b; ++f) {
    if (f == k) continue;
    for (int j = 1; j <= 21; ++j) {
      double raw = 0;
      for (int c = joint_channel(j); c < joint_channel(j) + 6; ++c) {
        const size_t i = static_cast<size_t>(f * C + c);
        const double d = y[i] - x[i];
        e->squared += d * d;
        raw += d * d * sd[static_cast<size_t>(c)] * sd[static_cast<size_t>(c)];
        ++e->entries;
      }
      e->per_joint += std::sqrt(raw);
      ++e->joints;
    }
  }
}

}  // namespace

int main(int argc, char** argv) {
  std::string data, model_dir;
  int windows = 150;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--data" && i + 1 < argc) {
      data = argv[++i];
    } else if (a == "--model-dir" && i + 1 < argc) {
      model_dir = argv[++i];
    } else if (a == "--windows" && i + 1 < argc) {
      windows = std::atoi(argv[++i]);
    } else {
      data.clear();
      break;
    }
  }
  if (data.empty()) {
    std::fprintf(stderr, "usage: denoiser_probe --data DATASET_DIR [--model-dir DIR] [--windows N]\n");
    return 2;
  }
  auto model = shared_model(model_dir);
  if (!model.ok()) {
    std::fprintf(stderr, "denoiser_probe: %s\n", model.status().message().c_str());
    return 1;
  }
  auto ds = load_dataset(data);
  if (!ds.ok()) {
    std::fprintf(stderr, "denoiser_probe: %s\n", ds.status().message().c_str());
    return 1;
  }
  if (ds->mean != (*model)->mean || ds->std != (*model)->std) {
    std::fprintf(stderr, "denoiser_probe: %s is normalised differently from the model\n", data.c_str());
    return 1;
  }
  const int F = ds->frames, C = kChannels, a = F / 2 - 16, k = F / 2, b = F / 2 + 16;
  const auto& sd = (*model)->std;
  const int count = std::min(ds->windows, windows);
  Errors guide_e, sample_e[3], mean_e[3];
  double root_guide = 0, root_model = 0;  // mean root position error on the gap (m)
  int root_n = 0;
  for (int w = 0; w < count; ++w) {
    const auto first = ds->data.begin() + static_cast<long>(w) * F * C;
    const std::vector<float> x(first, first + F * C);
    std::vector<float> mask(x.size(), 1.0f), guide = x;
    for (int f = a + 1; f < b; ++f) {
      if (f == k) continue;
      for (int c = 0; c < C; ++c) {
        const size_t i = static_cast<size_t>(f * C + c);
        auto line = [&](int g) { return x[a * C + c] + (x[b * C + c] - x[a * C + c]) * (g - a) / double(b - a); };
        double u = f < k ? (f - a) / double(k - a) : (b - f) / double(b - k);
        u = u * u * (3 - 2 * u);
        guide[i] = static_cast<float>(line(f) + u * (x[k * C + c] - line(k)));
        if (c >= kRootChannels) mask[i] = 0;
      }
    }
    add(guide, x, sd, a, k, b, &guide_e);
    // The root model's root: every channel unknown on the gap.
    std::vector<float> root_mask(x.size(), 1.0f);
    for (int f = a + 1; f < b; ++f) {
      if (f == k) continue;
      for (int c = 0; c < C; ++c) root_mask[static_cast<size_t>(f * C + c)] = 0;
    }
    const auto rooted = (*model)->root->sample(x, root_mask, &guide, 10, 1.0, 7 + w);
    for (int f = a + 1; f < b; ++f) {
      if (f == k) continue;
      auto dist = [&](const std::vector<float>& y) {
        double s2 = 0;
        for (int c = 0; c < 3; ++c) {
          const double d = (y[f * C + c] - x[f * C + c]) * sd[static_cast<size_t>(c)];
          s2 += d * d;
        }
        return std::sqrt(s2);
      };
      root_guide += dist(guide);
      root_model += dist(rooted);
      ++root_n;
    }
    for (int guessed = 0; guessed < 3; ++guessed) {
      std::vector<float> known = x;
      if (guessed) {
        for (int f = a + 1; f < b; ++f) {
          for (int c = 0; c < kRootChannels; ++c) known[f * C + c] = (guessed == 1 ? guide : rooted)[f * C + c];
        }
      }
      add((*model)->body->sample(known, mask, &guide, 10, 1.0, 1 + w), x, sd, a, k, b, &sample_e[guessed]);
      add((*model)->body->sample(known, mask, &guide, 1, 0.0, 1 + w), x, sd, a, k, b, &mean_e[guessed]);
    }
  }
  std::printf("%d windows of %s, a %d-frame gap around a known middle frame; body model of %s\n\n", count, data.c_str(),
              b - a - 1, (*model)->dir.c_str());
  std::printf(
      "| root on the gap | what | normalised squared error | per-joint error (6D units) |\n|---|---|---|---|\n");
  auto row = [](const char* root, const char* what, const Errors& e) {
    std::printf("| %s | %s | %.4f | %.4f |\n", root, what, e.squared / e.entries, e.per_joint / e.joints);
  };
  row("-", "guide", guide_e);
  for (int g = 0; g < 3; ++g) {
    const char* root = g == 0 ? "real" : g == 1 ? "the guide's" : "the root model's";
    row(root, "10-step sample", sample_e[g]);
    row(root, "one-step estimate", mean_e[g]);
  }
  std::printf("\nroot position error on the gap: guide %.4f m, root model (10-step sample) %.4f m\n",
              root_guide / root_n, root_model / root_n);
  return 0;
}
