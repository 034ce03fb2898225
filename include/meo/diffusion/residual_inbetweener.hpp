// The residual in-betweener (docs/DIFFUSION.md, "Residual in-betweener"; docs/ENGINE.md,
// "In-betweening"): a deterministic 1-D convolutional network over a window of canonical features at
// 20 fps. Its input is the spline fill of a gap (the known frames exact, the spline inside), the
// known mask, the phase inside the gap and the gap's length; its output is a residual added to the
// spline on the unknown frames only, so an untrained network (the output layer starts at zero)
// returns the spline, and known frames are returned exactly. libtorch stays behind the pimpl.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "meo/core/status.hpp"
#include "meo/diffusion/gap_sample.hpp"

namespace meo::diffusion {

struct InbetweenerConfig {
  int width = 128;  // channels of every hidden layer
  int blocks = 8;   // residual blocks, dilations 1, 2, 4, 8 repeated
  int kernel = 5;   // temporal kernel of each block's dilated convolution
  int seed = 1;     // initialisation
};

// What the loss needs beside a batch: the features' normalisation, the rest offsets of the
// skeleton the positions are computed on (22 x 3, metres), the frame rate, and the weights.
struct InbetweenerLoss {
  std::vector<float> mean, std, offsets;
  double fps = 20;
  double position_weight = 1.0;  // mean joint position error, metres (the bench's metric)
  double velocity_weight = 0.1;  // mean joint velocity error, m/s
};

// Per batch, over the unknown frames: the total loss, the std-weighted absolute feature error, the
// mean joint position error of the network and of its input (the spline), and velocity error.
struct InbetweenerReport {
  double loss = 0, feature = 0, position = 0, spline_position = 0, velocity = 0;
};

class ResidualInbetweener {
 public:
  explicit ResidualInbetweener(const InbetweenerConfig& config);
  ~ResidualInbetweener();
  ResidualInbetweener(ResidualInbetweener&&) noexcept;
  ResidualInbetweener& operator=(ResidualInbetweener&&) noexcept;

  const InbetweenerConfig& config() const;
  int64_t parameter_count() const;

  // One Adam step (gradient norm clipped at 1) on a batch.
  InbetweenerReport train_step(const GapBatch& batch, const InbetweenerLoss& loss, double learning_rate);
  // The same numbers without training.
  InbetweenerReport evaluate(const GapBatch& batch, const InbetweenerLoss& loss) const;

  // One window (frames x kChannels normalised, frames x kGapExtraChannels): the input with the
  // residual added on the unknown frames (extra channel 0 is 0 there), normalised.
  std::vector<float> infill(const std::vector<float>& input, const std::vector<float>& extra, int frames) const;

  // Weights (and, for a trainer's checkpoint, the optimiser state beside them in PATH.optimizer).
  Status save(const std::string& path) const;
  // Checks every parameter's shape and finiteness before the loaded weights replace these.
  Status load(const std::string& path);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace meo::diffusion
