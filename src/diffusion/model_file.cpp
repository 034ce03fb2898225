#include "meo/diffusion/model_file.hpp"

#include "meo/diffusion/sidecar.hpp"

namespace meo::diffusion {

nlohmann::json new_sidecar() {
  return {{"format", kModelFormat}, {"version", kModelVersion}, {"history", nlohmann::json::array()}};
}

nlohmann::json config_to_json(const DenoiserConfig& c) {
  return {{"role", role_name(c.role)},
          {"channels", c.channels},
          {"frames", c.frames},
          {"width", c.width},
          {"layers", c.layers},
          {"heads", c.heads},
          {"diffusion_steps", c.diffusion_steps},
          {"seed", c.seed},
          {"dropout", c.dropout}};
}

Status config_from_sidecar(const nlohmann::json& j, const std::string& path, DenoiserConfig* out) {
  return read_sidecar_config(j, path, out);
}

}  // namespace meo::diffusion
