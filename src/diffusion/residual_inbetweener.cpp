// The residual in-betweener's network, loss and files (docs/DIFFUSION.md, "Residual in-betweener").
#include "meo/diffusion/residual_inbetweener.hpp"

#include <torch/torch.h>

#include <fstream>

#include "meo/core/rig/canonical_body.hpp"

namespace meo::diffusion {
namespace {

constexpr int kInputs = kChannels + kGapExtraChannels;

// A pre-activation residual block: ReLU, dilated convolution, ReLU, 1x1 convolution, added back.
struct BlockImpl : torch::nn::Module {
  BlockImpl(int width, int kernel, int dilation)
      : wide(register_module("wide", torch::nn::Conv1d(torch::nn::Conv1dOptions(width, width, kernel)
                                                           .dilation(dilation)
                                                           .padding(dilation * (kernel - 1) / 2)))),
        mix(register_module("mix", torch::nn::Conv1d(torch::nn::Conv1dOptions(width, width, 1)))) {}
  torch::Tensor forward(const torch::Tensor& h) { return h + mix(torch::relu(wide(torch::relu(h)))); }
  torch::nn::Conv1d wide, mix;
};
TORCH_MODULE(Block);

struct NetImpl : torch::nn::Module {
  explicit NetImpl(const InbetweenerConfig& c)
      : input(register_module("input", torch::nn::Conv1d(torch::nn::Conv1dOptions(kInputs, c.width, 1)))),
        output(register_module("output", torch::nn::Conv1d(torch::nn::Conv1dOptions(c.width, kChannels, 1)))) {
    for (int b = 0; b < c.blocks; ++b) {
      blocks.push_back(register_module("block" + std::to_string(b), Block(c.width, c.kernel, 1 << (b % 4))));
    }
    torch::NoGradGuard no_grad;
    output->weight.zero_();
    output->bias.zero_();
  }
  // x: [B, F, kChannels], extra: [B, F, extra]. Returns [B, F, kChannels]: x plus the residual on
  // the unknown frames (extra channel 0 is the known mask).
  torch::Tensor forward(const torch::Tensor& x, const torch::Tensor& extra) {
    auto h = input(torch::cat({x, extra}, 2).transpose(1, 2));
    for (auto& b : blocks) h = b->forward(h);
    const auto residual = output(torch::relu(h)).transpose(1, 2);
    const auto unknown = 1 - extra.narrow(2, 0, 1);
    return x + residual * unknown;
  }
  torch::nn::Conv1d input, output;
  std::vector<Block> blocks;
};
TORCH_MODULE(Net);

torch::Tensor from(const std::vector<float>& v, std::vector<int64_t> shape) {
  return torch::from_blob(const_cast<float*>(v.data()), shape, torch::kFloat32).clone();
}

torch::Tensor unit(const torch::Tensor& v) { return v / (v.norm(2, -1, true) + 1e-8); }

// Joint positions [B, F, 22, 3] from raw features [B, F, kChannels] (meo/core/fk.hpp's forward
// kinematics on 6D rotations: the first two matrix columns, Gram-Schmidt).
torch::Tensor positions(const torch::Tensor& raw, const torch::Tensor& offsets) {
  std::vector<torch::Tensor> world_r(canonical::kJointCount), world_p(canonical::kJointCount);
  auto matrix = [&](int64_t at) {
    const auto a = unit(raw.narrow(2, at, 3)), b0 = raw.narrow(2, at + 3, 3);
    const auto b = unit(b0 - (a * b0).sum(-1, true) * a);
    return torch::stack({a, b, torch::cross(a, b, -1)}, -1);  // columns
  };
  world_r[0] = matrix(3);
  world_p[0] = raw.narrow(2, 0, 3);
  for (int j = 1; j < canonical::kJointCount; ++j) {
    const int p = canonical::kParents[static_cast<size_t>(j)];
    const auto& rp = world_r[static_cast<size_t>(p)];
    world_r[static_cast<size_t>(j)] = torch::matmul(rp, matrix(joint_channel(j)));
    world_p[static_cast<size_t>(j)] =
        world_p[static_cast<size_t>(p)] + torch::matmul(rp, offsets[j].view({3, 1})).squeeze(-1);
  }
  return torch::stack(world_p, 2);
}

}  // namespace

struct ResidualInbetweener::Impl {
  explicit Impl(const InbetweenerConfig& c) : config(c) {
    torch::manual_seed(c.seed);
    net = Net(c);
    optimizer = std::make_unique<torch::optim::Adam>(net->parameters(), torch::optim::AdamOptions(1e-3));
  }
  // The losses of a batch (graph kept when training).
  InbetweenerReport losses(const GapBatch& b, const InbetweenerLoss& l, torch::Tensor* total) {
    const int64_t B = b.batch, F = b.frames;
    const auto x = from(b.input, {B, F, kChannels}), y = from(b.target, {B, F, kChannels});
    const auto extra = from(b.extra, {B, F, kGapExtraChannels});
    const auto unknown = 1 - from(b.known, {B, F, 1});
    const auto mean = from(l.mean, {kChannels}), sd = from(l.std, {kChannels});
    const auto out = net->forward(x, extra);
    const auto count = unknown.sum().clamp_min(1);
    const auto feature = ((out - y).abs() * sd * unknown).sum() / (count * kChannels);
    const auto offsets = from(l.offsets, {canonical::kJointCount, 3});
    const auto pt = positions(y * sd + mean, offsets), po = positions(out * sd + mean, offsets);
    const auto err = ((po - pt).pow(2).sum(-1) + 1e-9).sqrt().mean(-1, true);  // [B, F, 1]
    const auto position = (err * unknown).sum() / count;
    // Velocity: each step into or out of an unknown frame.
    const auto moving = torch::max(unknown.narrow(1, 1, F - 1), unknown.narrow(1, 0, F - 1));
    const auto dv =
        (po.narrow(1, 1, F - 1) - po.narrow(1, 0, F - 1)) - (pt.narrow(1, 1, F - 1) - pt.narrow(1, 0, F - 1));
    const auto verr = ((dv.pow(2).sum(-1) + 1e-9).sqrt().mean(-1, true)) * l.fps;
    const auto velocity = (verr * moving).sum() / moving.sum().clamp_min(1);
    *total = feature + l.position_weight * position + l.velocity_weight * velocity;
    InbetweenerReport r;
    r.loss = total->item<double>();
    r.feature = feature.item<double>();
    r.position = position.item<double>();
    r.velocity = velocity.item<double>();
    {
      torch::NoGradGuard no_grad;
      const auto ps = positions(x * sd + mean, offsets);
      const auto serr = ((ps - pt).pow(2).sum(-1) + 1e-9).sqrt().mean(-1, true);
      r.spline_position = ((serr * unknown).sum() / count).item<double>();
    }
    return r;
  }
  InbetweenerConfig config;
  Net net{nullptr};
  std::unique_ptr<torch::optim::Adam> optimizer;
};

ResidualInbetweener::ResidualInbetweener(const InbetweenerConfig& config) : impl_(std::make_unique<Impl>(config)) {}
ResidualInbetweener::~ResidualInbetweener() = default;
ResidualInbetweener::ResidualInbetweener(ResidualInbetweener&&) noexcept = default;
ResidualInbetweener& ResidualInbetweener::operator=(ResidualInbetweener&&) noexcept = default;

const InbetweenerConfig& ResidualInbetweener::config() const { return impl_->config; }

int64_t ResidualInbetweener::parameter_count() const {
  int64_t n = 0;
  for (const auto& p : impl_->net->parameters()) n += p.numel();
  return n;
}

InbetweenerReport ResidualInbetweener::train_step(const GapBatch& b, const InbetweenerLoss& l, double lr) {
  for (auto& g : impl_->optimizer->param_groups()) static_cast<torch::optim::AdamOptions&>(g.options()).lr(lr);
  impl_->net->train();
  impl_->optimizer->zero_grad();
  torch::Tensor total;
  const InbetweenerReport r = impl_->losses(b, l, &total);
  total.backward();
  torch::nn::utils::clip_grad_norm_(impl_->net->parameters(), 1.0);
  impl_->optimizer->step();
  return r;
}

InbetweenerReport ResidualInbetweener::evaluate(const GapBatch& b, const InbetweenerLoss& l) const {
  torch::NoGradGuard no_grad;
  impl_->net->eval();
  torch::Tensor total;
  return impl_->losses(b, l, &total);
}

std::vector<float> ResidualInbetweener::infill(const std::vector<float>& input, const std::vector<float>& extra,
                                               int frames) const {
  torch::NoGradGuard no_grad;
  impl_->net->eval();
  const auto out = impl_->net->forward(from(input, {1, frames, kChannels}), from(extra, {1, frames, kGapExtraChannels}))
                       .contiguous();
  std::vector<float> v(out.data_ptr<float>(), out.data_ptr<float>() + out.numel());
  // Known frames exactly as given (x + 0 * residual is x, but a NaN residual would not be).
  for (int f = 0; f < frames; ++f) {
    if (extra[static_cast<size_t>(f) * kGapExtraChannels] == 0.0f) continue;
    for (int c = 0; c < kChannels; ++c) {
      const size_t at = static_cast<size_t>(f) * kChannels + static_cast<size_t>(c);
      v[at] = input[at];
    }
  }
  return v;
}

Status ResidualInbetweener::save(const std::string& path) const {
  try {
    torch::save(impl_->net, path);
    torch::save(*impl_->optimizer, path + ".optimizer");
  } catch (const std::exception& e) {
    return IoError(path + ": cannot save the model (" + std::string(e.what()).substr(0, 200) + ")");
  }
  return Status::Ok();
}

Status ResidualInbetweener::load(const std::string& path) {
  Net fresh(impl_->config);
  try {
    torch::load(fresh, path);
  } catch (const std::exception& e) {
    const std::string what = e.what();
    return IoError(path + ": not a residual in-betweener file, or a damaged one (" + what.substr(0, what.find('\n')) +
                   ")");
  }
  const auto want = impl_->net->named_parameters();
  const auto got = fresh->named_parameters();
  if (want.size() != got.size()) return InvalidArgument(path + ": the network has another structure");
  for (const auto& item : want) {
    const torch::Tensor* g = got.find(item.key());
    if (!g || g->sizes() != item.value().sizes() || g->scalar_type() != torch::kFloat32) {
      return InvalidArgument(path + ": parameter " + item.key() +
                             " has another shape or type than the sidecar's config");
    }
    if (!torch::isfinite(*g).all().item<bool>()) return IoError(path + ": parameter " + item.key() + " is not finite");
  }
  impl_->net = fresh;
  impl_->optimizer = std::make_unique<torch::optim::Adam>(impl_->net->parameters(), torch::optim::AdamOptions(1e-3));
  try {
    if (std::ifstream(path + ".optimizer").good()) torch::load(*impl_->optimizer, path + ".optimizer");
  } catch (const std::exception&) {
    // Weights alone are enough to infill; a trainer then starts a fresh optimiser.
  }
  return Status::Ok();
}

}  // namespace meo::diffusion
