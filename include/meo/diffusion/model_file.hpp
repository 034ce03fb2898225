// The model sidecar (ROLE.json beside ROLE.pt, format "meo-model" version 1): the one place that
// writes and reads its config, shared by the trainer and the engine's loader (docs/DIFFUSION.md).
#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "meo/core/status.hpp"
#include "meo/diffusion/denoiser.hpp"

namespace meo::diffusion {

constexpr const char* kModelFormat = "meo-model";
constexpr int kModelVersion = 1;

// A new sidecar's header: format, version, an empty loss history.
nlohmann::json new_sidecar();

// The "config" object of a sidecar.
nlohmann::json config_to_json(const DenoiserConfig& config);

// Checks a parsed sidecar's format and version and reads its config (`path` names it in errors):
// read_sidecar_config in meo/diffusion/sidecar.hpp (every field against its range).
Status config_from_sidecar(const nlohmann::json& sidecar, const std::string& path, DenoiserConfig* config);

}  // namespace meo::diffusion
