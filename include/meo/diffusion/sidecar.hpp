// The model sidecar (ROLE.json beside ROLE.pt, format "meo-model", docs/DIFFUSION.md): every field
// read and checked against its range before any tensor is built. Torch-free (the library
// meo_diffusion_sidecar), so the model loader and the fuzzer (tests/fuzz/sidecar_fuzz.cpp) share it.
#pragma once

#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>
#include <string_view>
#include <vector>

#include "meo/core/status.hpp"
#include "meo/diffusion/denoiser.hpp"

namespace meo::diffusion {

// The bounds a sidecar's config must keep (the shipped models: 137 channels, 60 frames, width 128,
// 2-3 layers, 4 heads, 1000 diffusion steps, about 0.6 M parameters).
constexpr int kMaxModelChannels = 4096;
constexpr int kMaxModelFrames = 1024;
constexpr int kMaxModelWidth = 4096;
constexpr int kMaxModelLayers = 64;
constexpr int kMaxModelHeads = 64;
constexpr int kMaxDiffusionSteps = 100000;
constexpr int64_t kMaxModelParameters = 64'000'000;  // 256 MB of float weights
constexpr double kMinModelFps = 1, kMaxModelFps = 1000;
constexpr double kMinFeatureStd = 1e-6;         // the trainer writes at least 1e-3
constexpr double kMaxFeatureMagnitude = 1e6;    // |mean| and std (a float holds them exactly enough)
constexpr size_t kMaxSidecarBytes = 16u << 20;  // the shipped sidecars are 18-30 KB

// A sidecar, validated.
struct Sidecar {
  DenoiserConfig config;
  std::vector<float> mean, std;  // features.mean, features.std: config.channels values each
  double fps = 0;                // features.fps
  int steps = 0;                 // training steps ("steps"; 0 when absent)
  double limb_share = 0;         // "limb_share" (0 when absent)
};

// The parameters a network of this config has (computed in 64 bits; the config's fields in range).
int64_t estimated_parameters(const DenoiserConfig& config);

// The header (format, version) and "config" of a parsed sidecar; `path` names it in errors, each of
// which names the field. kParseError: another format, a missing field or one of another type;
// kUnsupported: another format version; kInvalidArgument: a value out of its range (the message
// gives the range) or an unknown role.
Status read_sidecar_config(const nlohmann::json& sidecar, const std::string& path, DenoiserConfig* config);

// Everything the engine reads: the header and config as above, and "features" (fps, mean, std of
// config.channels finite values each, std at least kMinFeatureStd), "steps", "limb_share".
Expected<Sidecar> read_sidecar(const nlohmann::json& sidecar, const std::string& path);

// The same from the file's text (kParseError when it is not JSON, kInvalidArgument past
// kMaxSidecarBytes).
Expected<Sidecar> parse_sidecar(std::string_view text, const std::string& path);

}  // namespace meo::diffusion
