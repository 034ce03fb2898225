// libFuzzer target for the model sidecar validator (src/diffusion/sidecar.cpp, torch-free): any
// input gives a validated sidecar or an error, never a crash, an exception or a hang; whatever
// passes keeps every bound the loader relies on before it builds a tensor (issue 17).
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "meo/diffusion/model_file.hpp"
#include "meo/diffusion/sidecar.hpp"

using namespace meo::diffusion;

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  auto s = parse_sidecar(std::string_view(reinterpret_cast<const char*>(data), size), "fuzz.json");
  if (!s.ok()) {
    if (s.status().message().rfind("fuzz.json: ", 0) != 0) __builtin_trap();  // errors name the file
    return 0;
  }
  const DenoiserConfig& c = s->config;
  const bool in_bounds = c.channels >= 11 && c.channels <= kMaxModelChannels && c.frames >= 2 &&
                         c.frames <= kMaxModelFrames && c.width >= 1 && c.width <= kMaxModelWidth && c.layers >= 1 &&
                         c.layers <= kMaxModelLayers && c.heads >= 1 && c.heads <= kMaxModelHeads &&
                         c.width % c.heads == 0 && c.diffusion_steps >= 1 && c.diffusion_steps <= kMaxDiffusionSteps &&
                         c.dropout >= 0 && c.dropout < 1 && estimated_parameters(c) <= kMaxModelParameters &&
                         s->fps >= kMinModelFps && s->fps <= kMaxModelFps && s->steps >= 0 && s->limb_share >= 0 &&
                         s->limb_share <= 1;
  if (!in_bounds) __builtin_trap();
  if (s->mean.size() != static_cast<size_t>(c.channels) || s->std.size() != s->mean.size()) __builtin_trap();
  for (size_t i = 0; i < s->mean.size(); ++i) {
    if (!std::isfinite(s->mean[i]) || !std::isfinite(s->std[i]) ||
        s->std[i] < static_cast<float>(kMinFeatureStd) * 0.999f)
      __builtin_trap();
  }
  // The trainer's writer and this reader agree: the config round-trips.
  nlohmann::json j = new_sidecar();
  j["config"] = config_to_json(c);
  DenoiserConfig back;
  if (!read_sidecar_config(j, "again", &back).ok()) __builtin_trap();
  if (back.role != c.role || back.channels != c.channels || back.frames != c.frames || back.width != c.width ||
      back.layers != c.layers || back.heads != c.heads || back.diffusion_steps != c.diffusion_steps ||
      back.seed != c.seed || back.dropout != c.dropout)
    __builtin_trap();
  return 0;
}
