#include "meo/diffusion/model_file.hpp"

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
  try {
    if (j.value("format", "") != kModelFormat) return ParseError(path + ": not a meo model sidecar");
    const int version = j.value("version", 0);
    if (version != kModelVersion) {
      return Unsupported(path + ": model format version " + std::to_string(version) + "; this meo reads version " +
                         std::to_string(kModelVersion));
    }
    const auto& c = j.at("config");
    DenoiserConfig config;
    if (!parse_role(c.value("role", "all"), &config.role)) {
      return ParseError(path + ": unknown model role \"" + c.value("role", "") + "\"");
    }
    config.channels = c.at("channels").get<int>();
    config.frames = c.at("frames").get<int>();
    config.width = c.at("width").get<int>();
    config.layers = c.at("layers").get<int>();
    config.heads = c.at("heads").get<int>();
    config.diffusion_steps = c.at("diffusion_steps").get<int>();
    config.seed = c.at("seed").get<int>();
    config.dropout = c.value("dropout", 0.0);
    *out = config;
  } catch (const nlohmann::json::exception& e) {
    return ParseError(path + ": " + e.what());
  }
  return Status::Ok();
}

}  // namespace meo::diffusion
