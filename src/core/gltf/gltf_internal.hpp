// Internal to src/core/gltf (docs/FORMATS.md, "glTF 2.0"): tinygltf configured for meo
// (no image decoding or encoding, nlohmann json from the system), the checked model loader and
// the checked accessor reader the glTF reader and writer share.
#pragma once

#define TINYGLTF_NO_STB_IMAGE
#define TINYGLTF_NO_STB_IMAGE_WRITE
#define TINYGLTF_NO_EXTERNAL_IMAGE
#include <tiny_gltf.h>

#include <array>
#include <string>
#include <string_view>
#include <vector>

#include "meo/core/math/rotation.hpp"
#include "meo/core/status.hpp"

namespace meo::gltf {

// Largest glTF/GLB file (and external buffer) read, bytes.
constexpr std::uint64_t kMaxFileBytes = std::uint64_t{1} << 30;

// Parses glTF JSON or GLB bytes (GLB when they start with "glTF"). `name` names the file in
// messages; external buffers are read relative to `base_dir` (no absolute paths, no ".."), each
// through read_regular_file. Then checks every index the model holds (nodes, children, skins,
// accessors, buffer views, buffers, animation samplers and targets), that each node has one
// parent at most and that the node graph has no cycle, and that every buffer view lies inside its
// buffer. Errors name the file and the object ("animation 0 channel 3: sampler 9 does not exist").
Expected<tinygltf::Model> load_model(std::string_view bytes, const std::string& name, const std::string& base_dir);

// The file at `path` through load_model.
Expected<tinygltf::Model> load_model_file(const std::string& path);

// Accessor `index` as doubles, `components` per element (1 SCALAR, 3 VEC3, 4 VEC4, 16 MAT4),
// after checking the accessor's type, component type (float, or normalized integers when
// `allow_normalized`), that count * stride fits its buffer view, the count against `max_count`,
// and that every value is finite. Sparse accessors are read too. `what` names it in messages.
Expected<std::vector<double>> read_accessor(const tinygltf::Model& model, int index, int components,
                                            bool allow_normalized, std::int64_t max_count, const std::string& what);

// Node parent per node (-1 for scene roots), from the checked children lists.
std::vector<int> node_parents(const tinygltf::Model& model);

// A node's rest local transform.
struct Trs {
  Vec3 t = Vec3::Zero();
  Quat r = Quat::Identity();
  Vec3 s = Vec3::Ones();
};
// Its translation/rotation/scale, or its matrix decomposed; kUnsupported for a matrix with shear
// or a negative determinant. `name` prefixes messages.
Expected<Trs> node_rest(const tinygltf::Model& model, int node, const std::string& name);

// One animation channel, read and checked: key times strictly increasing and finite, values
// finite, `width` components per value (3 translation/scale, 4 rotation x y z w), three values
// per key for CUBICSPLINE (in-tangent, value, out-tangent).
enum class Path { kTranslation, kRotation, kScale };
enum class Interpolation { kStep, kLinear, kCubicSpline };
struct Channel {
  int node = -1;
  Path path = Path::kRotation;
  Interpolation interpolation = Interpolation::kLinear;
  int width = 4;
  std::vector<double> times;
  std::vector<double> values;
};

// The translation, rotation and scale channels of animation `index` (morph-target "weights"
// channels and channels without a target node are skipped). Errors name the file, the animation
// and the channel.
Expected<std::vector<Channel>> read_channels(const tinygltf::Model& model, int index, const std::string& name);

// The channel's value at time t (clamped to its first and last keys) into out[0..width).
// Rotations are slerped (LINEAR) or normalised (CUBICSPLINE).
void sample(const Channel& c, double t, double* out);

}  // namespace meo::gltf
