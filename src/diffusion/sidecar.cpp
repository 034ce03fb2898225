// Sidecar validation (include/meo/diffusion/sidecar.hpp): no libtorch here, so it can be fuzzed.
#include "meo/diffusion/sidecar.hpp"

#include <cmath>
#include <sstream>

#include "meo/diffusion/model_file.hpp"

namespace meo::diffusion {
namespace {

std::string number_text(double v) {
  std::ostringstream s;
  s.precision(10);
  s << v;
  return s.str();
}

// What a JSON value is, for "must be a number, got a string".
std::string kind_of(const nlohmann::json& v) {
  if (v.is_null()) return "null";
  if (v.is_boolean()) return "a boolean";
  if (v.is_string()) return "a string";
  if (v.is_array()) return "an array";
  if (v.is_object()) return "an object";
  return "a number";
}

// Reads obj[key] (named `field` in errors) as a finite number; `missing_ok` leaves *out alone.
Status read_number(const nlohmann::json& obj, const char* key, const std::string& path, const std::string& field,
                   bool missing_ok, double* out) {
  const auto it = obj.find(key);
  if (it == obj.end()) return missing_ok ? Status::Ok() : ParseError(path + ": " + field + " is missing");
  if (!it->is_number()) return ParseError(path + ": " + field + " must be a number, got " + kind_of(*it));
  const double v = it->get<double>();
  if (!std::isfinite(v)) return InvalidArgument(path + ": " + field + " is not a finite number");
  *out = v;
  return Status::Ok();
}

Status in_range(double v, double lo, double hi, const std::string& path, const std::string& field) {
  if (v >= lo && v <= hi) return Status::Ok();
  return InvalidArgument(path + ": " + field + " is " + number_text(v) + "; it must be between " + number_text(lo) +
                         " and " + number_text(hi));
}

// A whole number in [lo, hi] (2e9 and 2.5 are numbers too: the range and wholeness are checked on
// the double, before any conversion to int).
Status read_int(const nlohmann::json& obj, const char* key, const std::string& path, const std::string& field, int lo,
                int hi, bool missing_ok, int* out) {
  double v = *out;
  Status s = read_number(obj, key, path, field, missing_ok, &v);
  if (!s.ok()) return s;
  if (obj.find(key) == obj.end()) return Status::Ok();
  s = in_range(v, lo, hi, path, field);
  if (!s.ok()) return s;
  if (v != std::floor(v))
    return InvalidArgument(path + ": " + field + " must be a whole number, got " + number_text(v));
  *out = static_cast<int>(v);
  return Status::Ok();
}

// features.mean or features.std: `channels` finite values within kMaxFeatureMagnitude.
Status read_channels(const nlohmann::json& features, const char* key, const std::string& path, int channels,
                     bool positive, std::vector<float>* out) {
  const std::string field = std::string("features.") + key;
  const auto it = features.find(key);
  if (it == features.end()) return ParseError(path + ": " + field + " is missing");
  if (!it->is_array()) return ParseError(path + ": " + field + " must be an array of numbers, got " + kind_of(*it));
  if (it->size() != static_cast<size_t>(channels)) {
    return InvalidArgument(path + ": " + field + " has " + std::to_string(it->size()) + " values; config.channels is " +
                           std::to_string(channels));
  }
  out->clear();
  out->reserve(it->size());
  for (size_t i = 0; i < it->size(); ++i) {
    const auto& e = (*it)[i];
    const std::string name = field + "[" + std::to_string(i) + "]";
    if (!e.is_number()) return ParseError(path + ": " + name + " must be a number, got " + kind_of(e));
    const double v = e.get<double>();
    if (!std::isfinite(v) || std::abs(v) > kMaxFeatureMagnitude) {
      return InvalidArgument(path + ": " + name + " is " + number_text(v) + "; it must be finite and at most " +
                             number_text(kMaxFeatureMagnitude) + " in magnitude");
    }
    if (positive && v < kMinFeatureStd) {
      return InvalidArgument(path + ": " + name + " is " + number_text(v) +
                             "; a channel's standard deviation must be at least " + number_text(kMinFeatureStd) +
                             " (the features are divided by it)");
    }
    out->push_back(static_cast<float>(v));
  }
  return Status::Ok();
}

#define MEO_RETURN_IF_ERROR(expr) \
  do {                            \
    Status s_ = (expr);           \
    if (!s_.ok()) return s_;      \
  } while (0)

}  // namespace

const char* role_name(Role role) {
  switch (role) {
    case Role::kRoot:
      return "root";
    case Role::kBody:
      return "body";
    case Role::kAll:
      break;
  }
  return "all";
}

bool parse_role(const std::string& name, Role* role) {
  for (Role r : {Role::kAll, Role::kRoot, Role::kBody}) {
    if (name == role_name(r)) {
      *role = r;
      return true;
    }
  }
  return false;
}

int64_t estimated_parameters(const DenoiserConfig& c) {
  const int64_t w = c.width, ch = c.channels;
  const int64_t layer = 8 * w * w + 10 * w;  // attention 4w^2 + 4w, feed-forward (2w) 4w^2 + 3w, norms 4w
  return (ch * w + w) + (2 * ch * w + w) + int64_t{c.diffusion_steps} * w + int64_t{c.layers} * layer + (w * ch + ch) +
         int64_t{c.frames} * w;
}

Status read_sidecar_config(const nlohmann::json& j, const std::string& path, DenoiserConfig* out) {
  if (!j.is_object()) return ParseError(path + ": not a meo model sidecar (not a JSON object)");
  const auto format = j.find("format");
  if (format == j.end() || !format->is_string() || format->get<std::string>() != kModelFormat) {
    return ParseError(path + ": not a meo model sidecar (\"format\" is not \"" + kModelFormat + "\")");
  }
  double version = 0;
  MEO_RETURN_IF_ERROR(read_number(j, "version", path, "version", false, &version));
  if (version != kModelVersion) {
    return Unsupported(path + ": model format version " + number_text(version) + "; this meo reads version " +
                       std::to_string(kModelVersion));
  }
  const auto cit = j.find("config");
  if (cit == j.end()) return ParseError(path + ": config is missing");
  if (!cit->is_object()) return ParseError(path + ": config must be an object, got " + kind_of(*cit));
  const auto& c = *cit;
  DenoiserConfig config;
  const auto role = c.find("role");
  if (role != c.end()) {
    if (!role->is_string()) return ParseError(path + ": config.role must be a string, got " + kind_of(*role));
    if (!parse_role(role->get<std::string>(), &config.role)) {
      return InvalidArgument(path + ": unknown model role \"" + role->get<std::string>() + "\" (root, body or all)");
    }
  } else {
    config.role = Role::kAll;
  }
  MEO_RETURN_IF_ERROR(read_int(c, "channels", path, "config.channels", 11, kMaxModelChannels, false, &config.channels));
  MEO_RETURN_IF_ERROR(read_int(c, "frames", path, "config.frames", 2, kMaxModelFrames, false, &config.frames));
  MEO_RETURN_IF_ERROR(read_int(c, "width", path, "config.width", 1, kMaxModelWidth, false, &config.width));
  MEO_RETURN_IF_ERROR(read_int(c, "layers", path, "config.layers", 1, kMaxModelLayers, false, &config.layers));
  MEO_RETURN_IF_ERROR(read_int(c, "heads", path, "config.heads", 1, kMaxModelHeads, false, &config.heads));
  MEO_RETURN_IF_ERROR(read_int(c, "diffusion_steps", path, "config.diffusion_steps", 1, kMaxDiffusionSteps, false,
                               &config.diffusion_steps));
  MEO_RETURN_IF_ERROR(read_int(c, "seed", path, "config.seed", -2147483647, 2147483647, false, &config.seed));
  config.dropout = 0;
  MEO_RETURN_IF_ERROR(read_number(c, "dropout", path, "config.dropout", true, &config.dropout));
  if (!(config.dropout >= 0 && config.dropout < 1)) {
    return InvalidArgument(path + ": config.dropout is " + number_text(config.dropout) + "; it must be in [0, 1)");
  }
  if (config.width % config.heads != 0) {
    return InvalidArgument(path + ": config.width " + std::to_string(config.width) +
                           " is not a multiple of config.heads " + std::to_string(config.heads) +
                           " (each attention head takes width / heads channels)");
  }
  const int64_t parameters = estimated_parameters(config);
  if (parameters > kMaxModelParameters) {
    return InvalidArgument(path + ": this config makes a network of about " + std::to_string(parameters) +
                           " parameters; at most " + std::to_string(kMaxModelParameters) + " are loaded");
  }
  *out = config;
  return Status::Ok();
}

Expected<Sidecar> read_sidecar(const nlohmann::json& j, const std::string& path) {
  Sidecar out;
  MEO_RETURN_IF_ERROR(read_sidecar_config(j, path, &out.config));
  const auto fit = j.find("features");
  if (fit == j.end()) return ParseError(path + ": features is missing");
  if (!fit->is_object()) return ParseError(path + ": features must be an object, got " + kind_of(*fit));
  MEO_RETURN_IF_ERROR(read_number(*fit, "fps", path, "features.fps", false, &out.fps));
  MEO_RETURN_IF_ERROR(in_range(out.fps, kMinModelFps, kMaxModelFps, path, "features.fps"));
  MEO_RETURN_IF_ERROR(read_channels(*fit, "mean", path, out.config.channels, false, &out.mean));
  MEO_RETURN_IF_ERROR(read_channels(*fit, "std", path, out.config.channels, true, &out.std));
  MEO_RETURN_IF_ERROR(read_int(j, "steps", path, "steps", 0, 2000000000, true, &out.steps));
  MEO_RETURN_IF_ERROR(read_number(j, "limb_share", path, "limb_share", true, &out.limb_share));
  MEO_RETURN_IF_ERROR(in_range(out.limb_share, 0, 1, path, "limb_share"));
  return out;
}

Expected<Sidecar> parse_sidecar(std::string_view text, const std::string& path) {
  if (text.size() > kMaxSidecarBytes) {
    return InvalidArgument(path + ": " + std::to_string(text.size()) + " bytes; a model sidecar is at most " +
                           std::to_string(kMaxSidecarBytes));
  }
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(text.begin(), text.end());
  } catch (const nlohmann::json::exception& e) {
    return ParseError(path + ": not JSON (" + e.what() + ")");
  }
  return read_sidecar(j, path);
}

}  // namespace meo::diffusion
