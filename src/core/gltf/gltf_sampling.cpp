// glTF animation channels: reading and checking them, and sampling them at any time with the
// file's interpolation (docs/FORMATS.md, "glTF 2.0").
#include <algorithm>
#include <cmath>

#include "gltf_internal.hpp"
#include "meo/core/limits.hpp"

namespace meo::gltf {
namespace {

// Channels x keys before anything is copied: channels may share one sampler, and each copies its keys.
double key_count(const tinygltf::Model& m, const tinygltf::Animation& anim) {
  double total_keys = 0;
  for (const auto& ch : anim.channels) {
    if (ch.target_node < 0 || ch.target_path == "weights") continue;
    const auto& sampler = anim.samplers[static_cast<size_t>(ch.sampler)];
    total_keys += static_cast<double>(m.accessors[static_cast<size_t>(sampler.input)].count);
  }
  return total_keys;
}

// Every key value of a rotation channel is a rotation (not a zero quaternion); tangents may have any
// length.
Status check_rotation_keys(const Channel& c, std::int64_t per_key, const std::string& what) {
  for (size_t i = 0; i < c.values.size(); i += 4) {
    const double n = std::sqrt(c.values[i] * c.values[i] + c.values[i + 1] * c.values[i + 1] +
                               c.values[i + 2] * c.values[i + 2] + c.values[i + 3] * c.values[i + 3]);
    const bool is_value = per_key == 1 || (i / 4) % 3 == 1;
    if (is_value && n < 1e-6)
      return ParseError(what + ": key " + std::to_string(i / 4 / static_cast<size_t>(per_key)) +
                        " is a zero quaternion");
  }
  return Status::Ok();
}

}  // namespace

Expected<std::vector<Channel>> read_channels(const tinygltf::Model& m, int index, const std::string& name) {
  const auto& anim = m.animations[static_cast<size_t>(index)];
  const Limits lim = limits();
  const std::int64_t max_keys = lim.frames;
  const double total_keys = key_count(m, anim);
  if (total_keys > static_cast<double>(lim.animation_keys)) {
    return limit_exceeded("animation_keys",
                          name + ": animation " + std::to_string(index) + " (" + std::to_string(anim.channels.size()) +
                              " channels) has too many keys in all",
                          total_keys);
  }
  std::vector<Channel> out;
  for (size_t k = 0; k < anim.channels.size(); ++k) {
    const auto& ch = anim.channels[k];
    const std::string what = name + ": animation " + std::to_string(index) + " channel " + std::to_string(k);
    Channel c;
    c.node = ch.target_node;
    if (c.node < 0) continue;
    if (ch.target_path == "translation") {
      c.path = Path::kTranslation;
      c.width = 3;
    } else if (ch.target_path == "rotation") {
      c.path = Path::kRotation;
      c.width = 4;
    } else if (ch.target_path == "scale") {
      c.path = Path::kScale;
      c.width = 3;
    } else if (ch.target_path == "weights") {
      continue;  // morph targets: not part of a skeleton's motion
    } else {
      return ParseError(what + ": unknown target path '" + ch.target_path + "'");
    }
    const auto& sampler = anim.samplers[static_cast<size_t>(ch.sampler)];
    if (sampler.interpolation.empty() || sampler.interpolation == "LINEAR") {
      c.interpolation = Interpolation::kLinear;
    } else if (sampler.interpolation == "STEP") {
      c.interpolation = Interpolation::kStep;
    } else if (sampler.interpolation == "CUBICSPLINE") {
      c.interpolation = Interpolation::kCubicSpline;
    } else {
      return ParseError(what + ": unknown interpolation '" + sampler.interpolation + "' (LINEAR, STEP, CUBICSPLINE)");
    }
    auto times = read_accessor(m, sampler.input, 1, false, max_keys, what + " key times");
    if (!times) return times.status();
    c.times = std::move(times).value();
    if (c.times.empty()) return ParseError(what + ": no keys");
    for (size_t i = 1; i < c.times.size(); ++i) {
      if (!(c.times[i] > c.times[i - 1])) {
        return ParseError(what + ": key times must increase (key " + std::to_string(i) + " at " +
                          std::to_string(c.times[i]) + " s follows " + std::to_string(c.times[i - 1]) + " s)");
      }
    }
    const std::int64_t per_key = c.interpolation == Interpolation::kCubicSpline ? 3 : 1;
    auto values =
        read_accessor(m, sampler.output, c.width, c.path == Path::kRotation, max_keys * per_key, what + " values");
    if (!values) return values.status();
    c.values = std::move(values).value();
    const size_t expected = c.times.size() * static_cast<size_t>(per_key) * static_cast<size_t>(c.width);
    if (c.values.size() != expected) {
      return ParseError(what + ": " + std::to_string(c.times.size()) + " keys but " +
                        std::to_string(c.values.size() / static_cast<size_t>(c.width)) + " values" +
                        (per_key == 3 ? " (CUBICSPLINE needs three per key)" : ""));
    }
    if (c.path == Path::kRotation) {
      if (Status s = check_rotation_keys(c, per_key, what); !s.ok()) return s;
    }
    out.push_back(std::move(c));
  }
  return out;
}

void sample(const Channel& c, double t, double* out) {
  const size_t n = c.times.size(), w = static_cast<size_t>(c.width);
  const bool cubic = c.interpolation == Interpolation::kCubicSpline;
  const auto value = [&](size_t key) { return &c.values[(cubic ? key * 3 + 1 : key) * w]; };
  size_t i = 0;
  double u = 0;
  if (t <= c.times.front() || n == 1) {
    i = 0;
  } else if (t >= c.times.back()) {
    i = n - 1;
  } else {
    i = static_cast<size_t>(std::upper_bound(c.times.begin(), c.times.end(), t) - c.times.begin()) - 1;
    u = (t - c.times[i]) / (c.times[i + 1] - c.times[i]);
  }
  if (u <= 0 || c.interpolation == Interpolation::kStep) {
    std::copy(value(i), value(i) + w, out);
  } else if (c.interpolation == Interpolation::kLinear) {
    const double *a = value(i), *b = value(i + 1);
    if (c.path == Path::kRotation) {
      const Quat qa(a[3], a[0], a[1], a[2]), qb(b[3], b[0], b[1], b[2]);
      const Quat q = qa.normalized().slerp(u, qb.normalized());
      out[0] = q.x(), out[1] = q.y(), out[2] = q.z(), out[3] = q.w();
    } else {
      for (size_t k = 0; k < w; ++k) out[k] = a[k] + (b[k] - a[k]) * u;
    }
  } else {
    const double dt = c.times[i + 1] - c.times[i];
    const double u2 = u * u, u3 = u2 * u;
    const double h00 = 2 * u3 - 3 * u2 + 1, h10 = u3 - 2 * u2 + u, h01 = -2 * u3 + 3 * u2, h11 = u3 - u2;
    const double* v0 = value(i);
    const double* b0 = v0 + w;  // out-tangent of key i
    const double* v1 = value(i + 1);
    const double* a1 = v1 - w;  // in-tangent of key i + 1
    for (size_t k = 0; k < w; ++k) out[k] = h00 * v0[k] + h10 * dt * b0[k] + h01 * v1[k] + h11 * dt * a1[k];
  }
  if (c.path == Path::kRotation) {
    const double len = std::sqrt(out[0] * out[0] + out[1] * out[1] + out[2] * out[2] + out[3] * out[3]);
    if (len > 1e-12) {
      for (size_t k = 0; k < 4; ++k) out[k] /= len;
    } else {
      out[0] = out[1] = out[2] = 0, out[3] = 1;
    }
  }
}

}  // namespace meo::gltf
