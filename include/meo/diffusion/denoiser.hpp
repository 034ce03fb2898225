// The denoiser of the diffusion infill (docs/DIFFUSION.md, "The models"): a transformer over a window of frames
// with an input branch (the noisy motion with the known entries imputed) and a conditioning branch
// (the masked known motion and the mask), predicting the clean motion (x0), as in the paper.
// libtorch stays behind this pimpl: only src/diffusion/*.cpp include it.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "meo/core/status.hpp"

namespace meo::diffusion {

// Which part of the motion a model generates (docs/DIFFUSION.md, "The models": root model first, then body).
//  kRoot: the root trajectory (root position, root rotation, foot contacts), conditioned on all the
//         known channels;
//  kBody: every channel, with the root known on every frame (it comes from the root model);
//  kAll:  every channel, nothing known beyond the engine's mask (tests, single-model experiments).
enum class Role { kAll = 0, kRoot = 1, kBody = 2 };
const char* role_name(Role role);
bool parse_role(const std::string& name, Role* role);
// The channels a role generates; the root channels are 0..8 and the contacts the last two.
std::vector<int> role_channels(Role role, int channels);

// The body's five limbs for masks (0 trunk and head, 1 left arm, 2 right arm, 3 left leg, 4 right
// leg): an edit that leaves a limb alone leaves its joints known. -1 for the pelvis (the root).
constexpr int kLimbs = 5;
int limb_of(int joint);

// Threads libtorch may use (0 keeps its default).
void set_threads(int threads);

struct DenoiserConfig {
  Role role = Role::kAll;
  int channels = 137;
  int frames = 60;
  int width = 256;  // d_model
  int layers = 4;
  int heads = 4;
  int diffusion_steps = 1000;
  int seed = 1;
  double dropout = 0.0;  // in the transformer layers, while training only
};

struct TrainOptions {
  int batch = 64;
  double learning_rate = 2e-4;
  double window_seconds = 0.75;  // unknown frames on each side of a keyframe (the engine's)
  double fps = 20;
  // Besides single keyframes, the share of masks with a run of keyframes (an interval edit) and the
  // share with preserved frames (known single frames inside the unknown span), as the engine makes.
  double interval_share = 0.3;
  double preserved_share = 0.3;
  // Body model only: the share of masks in which only some limbs are edited and the others' joints
  // are known on every frame, as the engine knows them when an edit leaves them alone (0: never,
  // and no random draw for it, so older runs' masks are unchanged).
  double limb_share = 0.0;
  // The loss on the unknown entries: the mean squared error of the normalised channels (empty
  // weights), or, given one weight per channel, the weighted mean absolute error. With the channels'
  // standard deviations as weights that is the absolute error in the motion's own units (radians of
  // 6D rotation, metres), which the error of an infill is judged in: it predicts the median and
  // leaves the guide alone where the motion is uncertain, where squared error trades many small
  // errors for a few large ones.
  std::vector<float> channel_weight;
};

// One step's numbers, for progress output and tests.
struct StepReport {
  int step = 0;
  double loss = 0;
};

class Denoiser {
 public:
  explicit Denoiser(const DenoiserConfig& config);
  ~Denoiser();
  Denoiser(Denoiser&&) noexcept;
  Denoiser& operator=(Denoiser&&) noexcept;

  const DenoiserConfig& config() const;
  int64_t parameter_count() const;

  // One optimiser step on a random batch of windows from `data` (normalised, windows x frames x
  // channels), with masks like the engine's: keyframes, their windows unknown, everything else known.
  StepReport train_step(const std::vector<float>& data, int windows, const TrainOptions& options);

  // Loss on fixed batches (deterministic for a seed) of `data`, without training.
  double evaluate(const std::vector<float>& data, int windows, const TrainOptions& options, int seed);

  // The model's x0 prediction for one window at diffusion step t (tests, the sampler); all channels
  // in and out, the role's channels predicted, the others copied from `known`.
  std::vector<float> predict(const std::vector<float>& noisy, const std::vector<float>& known,
                             const std::vector<float>& mask, int t) const;

  // DDIM sampling (deterministic, eta = 0) of one window with `steps` denoising steps. Known entries
  // (mask 1) are imputed at every step and returned exactly. Only the role's channels are generated;
  // the others are returned as `known` has them. With a `guide` (the spline solution,
  // normalised like the data), each step's x0 estimate is pulled toward it on the unknown entries
  // with the weight min(1, guide_weight * t / T), which decreases to 0. Deterministic for a seed.
  std::vector<float> sample(const std::vector<float>& known, const std::vector<float>& mask,
                            const std::vector<float>* guide, int steps, double guide_weight, int seed) const;

  // Weights (and the optimiser state) to / from a file; the JSON sidecar is the trainer's.
  Status save(const std::string& path) const;
  Status load(const std::string& path);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace meo::diffusion
