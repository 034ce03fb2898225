// One of the few files that include libtorch (docs/ARCHITECTURE.md, "Layers and where they live").
#include "meo/diffusion/denoiser.hpp"

#include <ATen/CPUGeneratorImpl.h>
#include <torch/torch.h>

#include <algorithm>
#include <cmath>
#include <fstream>

#include "meo/core/rig/canonical_body.hpp"
#include "meo/diffusion/dataset.hpp"

namespace meo::diffusion {
namespace {

int generated_count(const DenoiserConfig& c) { return static_cast<int>(role_channels(c.role, c.channels).size()); }

struct NetImpl : torch::nn::Module {
  explicit NetImpl(const DenoiserConfig& c)
      : input(register_module("input", torch::nn::Linear(generated_count(c), c.width))),
        condition(register_module("condition", torch::nn::Linear(2 * c.channels, c.width))),
        time(register_module("time", torch::nn::Embedding(c.diffusion_steps, c.width))),
        encoder(register_module("encoder", torch::nn::TransformerEncoder(torch::nn::TransformerEncoderOptions(
                                               torch::nn::TransformerEncoderLayerOptions(c.width, c.heads)
                                                   .dim_feedforward(2 * c.width)
                                                   .dropout(c.dropout),
                                               c.layers)))),
        output(register_module("output", torch::nn::Linear(c.width, generated_count(c)))) {
    position = register_parameter("position", torch::randn({1, c.frames, c.width}) * 0.02);
    const auto g = role_channels(c.role, c.channels);
    generated = register_buffer("generated", torch::tensor(std::vector<int64_t>(g.begin(), g.end()), torch::kLong));
    torch::NoGradGuard no_grad;
    output->weight.zero_();
    output->bias.zero_();
  }

  // x: [B, F, G] (the generated channels); guide, mask: [B, F, C]; t: [B]. Returns x0 [B, F, G].
  // `guide` is the known motion on known entries and a first guess elsewhere: an interpolation of
  // the known frames in training, the spline solution in the engine.
  torch::Tensor forward(const torch::Tensor& x, const torch::Tensor& guide, const torch::Tensor& mask,
                        const torch::Tensor& t) {
    auto h = input(x) + condition(torch::cat({guide, mask}, 2)) + time(t).unsqueeze(1) + position;
    h = encoder(h.transpose(0, 1)).transpose(0, 1);  // the 1.13 encoder takes [F, B, width]
    // The network predicts a correction to the guide: untrained, it returns the guide itself.
    return guide.index_select(2, generated) + output(h);
  }

  torch::nn::Linear input, condition;
  torch::nn::Embedding time;
  torch::nn::TransformerEncoder encoder;
  torch::nn::Linear output;
  torch::Tensor position;
  torch::Tensor generated;  // the role's channels
};
TORCH_MODULE(Net);

// Cosine schedule (Nichol & Dhariwal): alpha-bar for each step.
torch::Tensor alpha_bar(int steps) {
  auto t = torch::arange(steps, torch::kFloat64) / steps;
  const double s = 0.008;
  auto f = torch::cos((t + s) / (1 + s) * (M_PI / 2)).pow(2);
  return (f / f[0]).clamp(1e-5, 1.0).to(torch::kFloat32);
}

}  // namespace

// role_name and parse_role: src/diffusion/sidecar.cpp (torch-free, for the sidecar validator).

void set_threads(int threads) {
  if (threads > 0) torch::set_num_threads(threads);
}

int limb_of(int joint) {
  using namespace canonical;
  switch (joint) {
    case kPelvis:
      return -1;
    case kSpine1:
    case kSpine2:
    case kSpine3:
    case kNeck:
    case kHead:
      return 0;
    case kLeftCollar:
    case kLeftShoulder:
    case kLeftElbow:
    case kLeftWrist:
      return 1;
    case kRightCollar:
    case kRightShoulder:
    case kRightElbow:
    case kRightWrist:
      return 2;
    case kLeftHip:
    case kLeftKnee:
    case kLeftAnkle:
    case kLeftFoot:
      return 3;
    default:
      return 4;
  }
}

std::vector<int> role_channels(Role role, int channels) {
  std::vector<int> out;
  if (role == Role::kRoot) {
    for (int c = 0; c < kRootChannels; ++c) out.push_back(c);
    out.push_back(channels - 2);
    out.push_back(channels - 1);
  } else {
    for (int c = 0; c < channels; ++c) out.push_back(c);
  }
  return out;
}

struct Denoiser::Impl {
  explicit Impl(const DenoiserConfig& c)
      : config(c), net((torch::manual_seed(c.seed), Net(c))), bars(alpha_bar(c.diffusion_steps)) {
    optimizer = std::make_unique<torch::optim::Adam>(net->parameters(), torch::optim::AdamOptions(2e-4));
  }

  // A batch of windows with the engine's masks: 1-3 keyframes or a run of keyframes (an interval
  // edit), their neighbours unknown up to the window length, sometimes a preserved frame known inside
  // the unknown span; for the body model the root channels are known everywhere.
  void batch(const std::vector<float>& data, int windows, const TrainOptions& o, torch::Tensor* x0, torch::Tensor* mask,
             torch::Tensor* t, torch::Tensor* noise) const {
    const int f = config.frames, c = config.channels, b = o.batch;
    const auto index = torch::randint(windows, {b}, torch::kLong);
    auto all = torch::from_blob(const_cast<float*>(data.data()), {windows, f, c}, torch::kFloat32);
    *x0 = all.index_select(0, index).clone();
    *mask = torch::ones({b, f, c});
    const int w = std::max(1, static_cast<int>(std::lround(o.window_seconds * o.fps)));
    // All the random draws come from torch's generator, so a seed fixes the masks too.
    auto keys = torch::randint(1, 4, {b}, torch::kLong);
    auto where = torch::randint(f, {b, 3}, torch::kLong);
    auto coin = torch::rand({b, 4});
    auto run = torch::randint(2, std::max(3, f / 2), {b}, torch::kLong);
    auto shorter = torch::randint(std::max(1, w / 2), w + 1, {b}, torch::kLong);
    auto keep = torch::randint(f, {b, 2}, torch::kLong);
    auto m = mask->accessor<float, 3>();
    auto k = keys.accessor<int64_t, 1>();
    auto at = where.accessor<int64_t, 2>();
    auto u = coin.accessor<float, 2>();
    auto len = run.accessor<int64_t, 1>();
    auto cut = shorter.accessor<int64_t, 1>();
    auto kept = keep.accessor<int64_t, 2>();
    auto clear = [&](int i, int g) {
      for (int ch = 0; ch < c; ++ch) m[i][g][ch] = 0.0f;
    };
    for (int i = 0; i < b; ++i) {
      const int wi = u[i][2] < 0.3f ? static_cast<int>(cut[i]) : w;  // windows cut short by preserved frames
      std::vector<bool> key(static_cast<size_t>(f), false), unknown(static_cast<size_t>(f), false);
      if (u[i][0] < o.interval_share) {
        const int a = static_cast<int>(at[i][0]), e = std::min(f - 1, a + static_cast<int>(len[i]));
        for (int g = a; g <= e; ++g) key[static_cast<size_t>(g)] = true;
      } else {
        for (int64_t j = 0; j < k[i]; ++j) key[static_cast<size_t>(at[i][j])] = true;
      }
      for (int g = 0; g < f; ++g) {
        if (!key[static_cast<size_t>(g)]) continue;
        for (int h = std::max(0, g - wi); h <= std::min(f - 1, g + wi); ++h) {
          if (!key[static_cast<size_t>(h)]) unknown[static_cast<size_t>(h)] = true;
        }
      }
      if (u[i][1] < o.preserved_share) {
        for (int j = 0; j < 2; ++j) unknown[static_cast<size_t>(kept[i][j])] = false;
      }
      for (int g = 0; g < f; ++g) {
        if (unknown[static_cast<size_t>(g)]) clear(i, g);
      }
      if (config.role == Role::kBody) {
        for (int g = 0; g < f; ++g) {
          for (int ch = 0; ch < kRootChannels; ++ch) m[i][g][ch] = 1.0f;
        }
      }
    }
    if (config.role == Role::kBody && o.limb_share > 0) {
      // Each limb edited with probability 0.4 (at least one); the others known on every frame.
      auto limb_coin = torch::rand({b, 1 + kLimbs});
      auto lc = limb_coin.accessor<float, 2>();
      for (int i = 0; i < b; ++i) {
        if (lc[i][0] >= o.limb_share) continue;
        bool edited[kLimbs];
        int least = 0;
        bool any = false;
        for (int l = 0; l < kLimbs; ++l) {
          edited[l] = lc[i][1 + l] < 0.4f;
          any = any || edited[l];
          if (lc[i][1 + l] < lc[i][1 + least]) least = l;
        }
        if (!any) edited[least] = true;
        for (int j = 1; j < canonical::kJointCount; ++j) {
          if (edited[limb_of(j)]) continue;
          for (int g = 0; g < f; ++g) {
            for (int ch = 0; ch < 6; ++ch) m[i][g][joint_channel(j) + ch] = 1.0f;
          }
        }
      }
    }
    *t = torch::randint(config.diffusion_steps, {b}, torch::kLong);
    *noise = torch::randn({b, f, c});
  }

  // x on the nearest anchor frames before and after each frame (the nearest one at an open end),
  // blended along the line between them, or along a smoothstep (the spline infill's Hermite curve
  // with zero slopes). anchor: [B, F], 1 on anchor frames. A row with no anchor keeps x.
  static torch::Tensor between(const torch::Tensor& x, const torch::Tensor& anchor, bool smooth) {
    const int64_t b = x.size(0), f = x.size(1);
    auto fk = anchor.accessor<float, 2>();
    auto prev = torch::zeros({b, f}, torch::kLong), next = torch::zeros({b, f}, torch::kLong);
    auto weight = torch::zeros({b, f});
    auto pa = prev.accessor<int64_t, 2>(), na = next.accessor<int64_t, 2>();
    auto wa = weight.accessor<float, 2>();
    for (int64_t i = 0; i < b; ++i) {
      int64_t last = -1;
      for (int64_t g = 0; g < f; ++g) {
        if (fk[i][g] > 0.5f) last = g;
        pa[i][g] = last;
      }
      last = -1;
      for (int64_t g = f - 1; g >= 0; --g) {
        if (fk[i][g] > 0.5f) last = g;
        na[i][g] = last;
      }
      for (int64_t g = 0; g < f; ++g) {
        if (pa[i][g] < 0 && na[i][g] < 0) {
          pa[i][g] = na[i][g] = g;
        } else if (pa[i][g] < 0) {
          pa[i][g] = na[i][g];
        } else if (na[i][g] < 0) {
          na[i][g] = pa[i][g];
        }
        float w =
            pa[i][g] == na[i][g] ? 0.0f : static_cast<float>(g - pa[i][g]) / static_cast<float>(na[i][g] - pa[i][g]);
        if (smooth) w = w * w * (3 - 2 * w);
        wa[i][g] = w;
      }
    }
    const int64_t c = x.size(2);
    auto at = [&](const torch::Tensor& idx) { return x.gather(1, idx.unsqueeze(2).expand({b, f, c})); };
    auto w = weight.unsqueeze(2);
    return at(prev) * (1 - w) + at(next) * w;
  }

  // Calls fn(first, last) for each run of frames of one row whose known flag is `known`.
  template <typename Row, typename Fn>
  static void for_each_run(const Row& row, int64_t f, bool known, Fn fn) {
    for (int64_t g = 0; g < f;) {
      if ((row[g] > 0.5f) != known) {
        ++g;
        continue;
      }
      int64_t e = g;
      while (e + 1 < f && (row[e + 1] > 0.5f) == known) ++e;
      fn(g, e);
      g = e + 1;
    }
  }

  // Frames whose entries are known ([B, F]): read from a contact channel, never the root's, which
  // the body model always knows.
  static torch::Tensor known_frames(const torch::Tensor& mask) { return mask.select(2, mask.size(2) - 1).contiguous(); }

  // The training guide: known entries as they are; unknown frames a linear interpolation of the
  // nearest known frames on each side (the nearest one at an open end).
  static torch::Tensor interpolated(const torch::Tensor& x0, const torch::Tensor& mask) {
    return mask * x0 + (1 - mask) * between(x0, known_frames(mask), false);
  }

  // What the spline infill gives when the motion under a window is the line between the window's
  // ends (a gap with a keyframe in it): that line, drawn between the long known runs (3 frames or
  // more: context and interval edits), plus each short known run's (a keyframe's) offset from it,
  // spread to its neighbours along smoothsteps.
  static torch::Tensor engine_gap(const torch::Tensor& x0, const torch::Tensor& mask) {
    auto known = known_frames(mask);
    auto anchors = torch::zeros_like(known);
    auto k = known.accessor<float, 2>();
    auto an = anchors.accessor<float, 2>();
    const int64_t b = known.size(0), f = known.size(1);
    for (int64_t i = 0; i < b; ++i) {
      bool any = false;
      for_each_run(k[i], f, true, [&](int64_t g, int64_t e) {
        if (e - g + 1 < 3) return;
        for (int64_t h = g; h <= e; ++h) an[i][h] = 1.0f;
        any = true;
      });
      if (!any) {
        for (int64_t g = 0; g < f; ++g) an[i][g] = k[i][g];
      }
    }
    auto base = between(x0, anchors, false);
    auto guide = base + between(x0 - base, known, true);
    return mask * x0 + (1 - mask) * guide;
  }

  // The guide in training, of three kinds. An interpolation of the known frames (a gap to fill; a
  // fifth), or the spline infill's solution for a gap (engine_gap; a third). Or (the rest) the motion itself plus a
  // smooth random displacement that vanishes on the known frames: what the engine's spline solution is, the source with
  // an edit's displacement bump that may not look natural (random channels, amplitude ~N(0, 0.5^2) in normalised units,
  // a half sine over each run of unknown frames). Drawn from torch's generator, so seeded.
  torch::Tensor training_guide(const torch::Tensor& x0, const torch::Tensor& mask) const {
    const int64_t b = x0.size(0), f = x0.size(1), c = x0.size(2);
    auto frame_known = known_frames(mask);
    auto fk = frame_known.accessor<float, 2>();
    auto bump = torch::zeros({b, f});
    auto ba = bump.accessor<float, 2>();
    for (int64_t i = 0; i < b; ++i) {
      for_each_run(fk[i], f, false, [&](int64_t g, int64_t e) {
        const bool open_start = g == 0, open_end = e == f - 1;
        for (int64_t h = g; h <= e; ++h) {
          // Half a sine between known ends; a quarter sine rising toward an open end.
          const double span = static_cast<double>(e - g + 2);
          double u = static_cast<double>(h - g + 1) / span;
          if (open_start && !open_end) u = 0.5 * (1.0 - static_cast<double>(e + 1 - h) / (e - g + 2)) + 0.5;
          if (open_end && !open_start) u = 0.5 * static_cast<double>(h - g + 1) / (e - g + 2);
          ba[i][h] = static_cast<float>(std::sin(M_PI * (open_start && open_end ? 0.5 : u)));
        }
      });
    }
    auto amplitude = torch::randn({b, 1, c}) * 0.5 * (torch::rand({b, 1, c}) < 0.3).to(torch::kFloat32);
    auto displaced = x0 + (1 - mask) * bump.unsqueeze(2) * amplitude;
    auto kind = torch::rand({b, 1, 1});
    auto line = (kind < 0.2).to(torch::kFloat32), gap = (kind >= 0.2).logical_and(kind < 0.55).to(torch::kFloat32);
    return line * interpolated(x0, mask) + gap * engine_gap(x0, mask) + (1 - line - gap) * displaced;
  }

  // The body model's root on unknown frames: in the engine it is a guess there (the spline's, or the
  // root model's sample), never the real one, and a body model trained on real roots only leans on
  // them. So most training windows carry a guess: the root channels of a training guide drawn as if
  // the root were unknown on those frames.
  torch::Tensor with_guessed_root(const torch::Tensor& x0, const torch::Tensor& mask) const {
    const int64_t b = x0.size(0), c = x0.size(2);
    auto frame_known = known_frames(mask).unsqueeze(2);
    auto root = torch::zeros({1, 1, c});
    root.slice(2, 0, kRootChannels).fill_(1.0f);
    auto guess = training_guide(x0, mask * (1 - root) + frame_known * root);
    auto use = (torch::rand({b, 1, 1}) < 0.6).to(torch::kFloat32) * (1 - frame_known) * root;
    return x0 * (1 - use) + guess * use;
  }

  torch::Tensor loss(const torch::Tensor& x0_in, const torch::Tensor& mask, const torch::Tensor& t,
                     const torch::Tensor& noise, const std::vector<float>& channel_weight) {
    const auto x0 = config.role == Role::kBody ? with_guessed_root(x0_in, mask) : x0_in;
    auto ab = bars.index_select(0, t).view({-1, 1, 1});
    const auto& generated = net->generated;
    const auto target = x0.index_select(2, generated), m = mask.index_select(2, generated);
    auto xt = ab.sqrt() * target + (1 - ab).sqrt() * noise.index_select(2, generated);
    auto imputed = m * target + (1 - m) * xt;  // known entries imputed, as at inference
    auto pred = net->forward(imputed, training_guide(x0, mask), mask, t);
    auto unknown = 1 - m;
    if (channel_weight.empty()) return ((pred - target).pow(2) * unknown).sum() / unknown.sum().clamp_min(1.0);
    auto w = torch::tensor(channel_weight).index_select(0, generated);
    w = (w / w.mean()).view({1, 1, -1});
    return ((pred - target).abs() * w * unknown).sum() / unknown.sum().clamp_min(1.0);
  }

  // The generated channels of x0 written into a copy of `full`.
  torch::Tensor scatter(const torch::Tensor& full, const torch::Tensor& x0) const {
    return full.index_copy(2, net->generated, x0);
  }

  DenoiserConfig config;
  Net net;
  torch::Tensor bars;
  std::unique_ptr<torch::optim::Adam> optimizer;
  int steps = 0;
};

Denoiser::Denoiser(const DenoiserConfig& config) : impl_(std::make_unique<Impl>(config)) {}
Denoiser::~Denoiser() = default;
Denoiser::Denoiser(Denoiser&&) noexcept = default;
Denoiser& Denoiser::operator=(Denoiser&&) noexcept = default;

const DenoiserConfig& Denoiser::config() const { return impl_->config; }

int64_t Denoiser::parameter_count() const {
  int64_t n = 0;
  for (const auto& p : impl_->net->parameters()) n += p.numel();
  return n;
}

StepReport Denoiser::train_step(const std::vector<float>& data, int windows, const TrainOptions& o) {
  for (auto& g : impl_->optimizer->param_groups()) {
    static_cast<torch::optim::AdamOptions&>(g.options()).lr(o.learning_rate);
  }
  impl_->net->train();
  torch::Tensor x0, mask, t, noise;
  impl_->batch(data, windows, o, &x0, &mask, &t, &noise);
  impl_->optimizer->zero_grad();
  auto l = impl_->loss(x0, mask, t, noise, o.channel_weight);
  l.backward();
  impl_->optimizer->step();
  ++impl_->steps;
  return {impl_->steps, l.item<double>()};
}

double Denoiser::evaluate(const std::vector<float>& data, int windows, const TrainOptions& o, int seed) {
  torch::NoGradGuard no_grad;
  impl_->net->eval();
  // A fixed evaluation set: the same batches for the same seed, whatever training did before.
  auto generator = at::detail::getDefaultCPUGenerator();
  const auto state = generator.get_state();
  torch::manual_seed(seed);
  double total = 0;
  const int batches = 4;
  for (int i = 0; i < batches; ++i) {
    torch::Tensor x0, mask, t, noise;
    impl_->batch(data, windows, o, &x0, &mask, &t, &noise);
    total += impl_->loss(x0, mask, t, noise, o.channel_weight).item<double>();
  }
  generator.set_state(state);
  return total / batches;
}

std::vector<float> Denoiser::predict(const std::vector<float>& noisy, const std::vector<float>& known,
                                     const std::vector<float>& mask, int t) const {
  torch::NoGradGuard no_grad;
  // A loaded model is already in eval mode (load()): sessions sharing it on several threads only
  // read it (docs/ARCHITECTURE.md, "Handles"); only a model fresh from training is switched here.
  if (impl_->net->is_training()) impl_->net->eval();
  const int f = impl_->config.frames, c = impl_->config.channels;
  auto as = [&](const std::vector<float>& v) {
    return torch::from_blob(const_cast<float*>(v.data()), {1, f, c}, torch::kFloat32).clone();
  };
  const auto g = impl_->net->generated;
  const auto k = as(known);
  const auto m = as(mask);
  auto x0 = impl_->net->forward(as(noisy).index_select(2, g), m * k + (1 - m) * Impl::interpolated(k, m), m,
                                torch::full({1}, t, torch::kLong));
  const auto out = impl_->scatter(k, x0).contiguous();
  return std::vector<float>(out.data_ptr<float>(), out.data_ptr<float>() + out.numel());
}

std::vector<float> Denoiser::sample(const std::vector<float>& known, const std::vector<float>& mask,
                                    const std::vector<float>* guide, int steps, double guide_weight, int seed) const {
  torch::NoGradGuard no_grad;
  // A loaded model is already in eval mode (load()): sessions sharing it on several threads only
  // read it (docs/ARCHITECTURE.md, "Handles"); only a model fresh from training is switched here.
  if (impl_->net->is_training()) impl_->net->eval();
  const int f = impl_->config.frames, c = impl_->config.channels, total = impl_->config.diffusion_steps;
  auto as = [&](const std::vector<float>& v) {
    return torch::from_blob(const_cast<float*>(v.data()), {1, f, c}, torch::kFloat32).clone();
  };
  const auto& idx = impl_->net->generated;
  const auto k = as(known), m_full = as(mask);
  const auto m = m_full.index_select(2, idx), kg = k.index_select(2, idx);
  const auto g = guide ? as(*guide).index_select(2, idx) : torch::Tensor();
  // The conditioning guide: the known entries, and the guide (or an interpolation) elsewhere.
  const auto cond = m_full * k + (1 - m_full) * (guide ? as(*guide) : Impl::interpolated(k, m_full));
  auto generator = at::detail::createCPUGenerator(static_cast<uint64_t>(seed));
  auto x = torch::randn({1, f, idx.size(0)}, generator);
  steps = std::clamp(steps, 1, total);
  // Evenly spaced steps from T-1 down to 0.
  std::vector<int> ts;
  for (int i = 0; i < steps; ++i) {
    ts.push_back(
        static_cast<int>(std::lround((total - 1) * (steps == 1 ? 1.0 : 1.0 - static_cast<double>(i) / (steps - 1)))));
  }
  torch::Tensor x0;
  for (size_t i = 0; i < ts.size(); ++i) {
    const int t = ts[i];
    const auto input = m * kg + (1 - m) * x;
    x0 = impl_->net->forward(input, cond, m_full, torch::full({1}, t, torch::kLong));
    if (guide && guide_weight > 0) {
      const double lambda = std::min(1.0, guide_weight * static_cast<double>(t) / total);  // never past the guide
      x0 = x0 + (1 - m) * lambda * (g - x0);
    }
    if (i + 1 == ts.size()) break;
    const double ab = impl_->bars[t].item<double>();
    const double ab_next = impl_->bars[ts[i + 1]].item<double>();
    const auto eps = (x - std::sqrt(ab) * x0) / std::sqrt(std::max(1e-8, 1 - ab));
    x = std::sqrt(ab_next) * x0 + std::sqrt(std::max(0.0, 1 - ab_next)) * eps;
  }
  const auto out = impl_->scatter(k, m * kg + (1 - m) * x0).contiguous();
  return std::vector<float>(out.data_ptr<float>(), out.data_ptr<float>() + out.numel());
}

Status Denoiser::save(const std::string& path) const {
  try {
    torch::save(impl_->net, path);
    torch::save(*impl_->optimizer, path + ".optimizer");
  } catch (const std::exception& e) {
    return IoError(path + ": cannot save the model (" + std::string(e.what()).substr(0, 200) + ")");
  }
  return Status::Ok();
}

Status Denoiser::load(const std::string& path) {
  // Load into a fresh network first: torch::load replaces tensors whatever their shape, so the
  // shapes are checked before the loaded weights replace the current ones.
  Net fresh(impl_->config);
  try {
    torch::load(fresh, path);
  } catch (const std::exception& e) {
    const std::string what = e.what(), line = what.substr(0, what.find('\n'));
    // A whole model file of another network (root.pt where body.pt belongs): another shape.
    if (line.rfind("No such serialized", 0) == 0) {
      return InvalidArgument(path + ": holds another network than this configuration's (width " +
                             std::to_string(impl_->config.width) + ", " + std::to_string(impl_->config.layers) +
                             " layers): " + line);
    }
    return IoError(path + ": not a model file, or a damaged one (" + line + ")");
  }
  // The current network has this configuration's shapes (built from it, or loaded and checked).
  const auto want = impl_->net->named_parameters();
  const auto got = fresh->named_parameters();
  if (want.size() != got.size()) return InvalidArgument(path + ": the model has a different structure");
  for (const auto& item : want) {
    const torch::Tensor* g = got.find(item.key());
    if (!g || g->sizes() != item.value().sizes()) {
      return InvalidArgument(
          path + ": parameter " + item.key() + " has another shape than this configuration's (width " +
          std::to_string(impl_->config.width) + ", " + std::to_string(impl_->config.layers) + " layers)");
    }
    // A file of the right shapes can still hold other types or damaged values (NaN weights would
    // make every infill NaN).
    if (g->scalar_type() != torch::kFloat32) {
      return InvalidArgument(path + ": parameter " + item.key() + " is not float32");
    }
    if (!torch::isfinite(*g).all().item<bool>()) {
      return IoError(path + ": parameter " + item.key() + " holds non-finite values (a damaged model file)");
    }
  }
  // The role's channel list is a buffer: it must be this config's.
  const auto buffers = fresh->named_buffers();
  const torch::Tensor* generated = buffers.find("generated");
  if (!generated || generated->scalar_type() != torch::kLong || !generated->equal(impl_->net->generated)) {
    return InvalidArgument(path + ": its channel list is not a " + role_name(impl_->config.role) +
                           " model's of this configuration");
  }
  impl_->net = fresh;
  impl_->net->eval();  // for inference; train_step() switches it back
  impl_->optimizer = std::make_unique<torch::optim::Adam>(impl_->net->parameters(), torch::optim::AdamOptions(2e-4));
  try {
    // Only a trainer's checkpoint has one; shipped models have weights only.
    if (std::ifstream(path + ".optimizer").good()) torch::load(*impl_->optimizer, path + ".optimizer");
  } catch (const std::exception&) {
    // Weights alone are enough to predict; training then starts a fresh optimiser.
  }
  return Status::Ok();
}

}  // namespace meo::diffusion
