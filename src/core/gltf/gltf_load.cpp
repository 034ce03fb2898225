// Parsing a glTF/GLB into a tinygltf::Model and checking every index it holds before any reader
// follows one (docs/FORMATS.md, "glTF 2.0").
#include <algorithm>
#include <cmath>
#include <cstring>
#include <exception>
#include <filesystem>

#include "gltf_internal.hpp"
#include "meo/core/io/file_output.hpp"
#include "meo/core/limits.hpp"

namespace meo::gltf {

namespace {

struct FsContext {
  std::string base_dir;
  std::string error;
};

bool file_exists(const std::string& path, void* user) {
  // Bytes from memory (no base folder): say yes, so that read_whole_file names the external
  // buffer instead of tinygltf's "File not found".
  if (static_cast<FsContext*>(user)->base_dir.empty()) return true;
  std::error_code ec;
  return std::filesystem::is_regular_file(path, ec);
}

std::string expand_path(const std::string& path, void*) { return path; }

bool read_whole_file(std::vector<unsigned char>* out, std::string* err, const std::string& path, void* user) {
  auto* ctx = static_cast<FsContext*>(user);
  if (ctx->base_dir.empty()) {
    if (err) {
      *err += "buffer URI '" + path +
              "' names an external file, which is not read for a glTF given in memory; embed the buffers as "
              "data: URIs or pass a GLB\n";
    }
    return false;
  }
  const std::filesystem::path p(path);
  for (const auto& part : p) {
    if (part == "..") {
      if (err) *err += path + ": a buffer outside the file's folder (\"..\") is not read\n";
      return false;
    }
  }
  if (ctx->base_dir.empty() || path.compare(0, ctx->base_dir.size(), ctx->base_dir) != 0) {
    if (err) *err += path + ": a buffer outside the file's folder is not read\n";
    return false;
  }
  // Symlinks resolved: the file itself must lie inside the glTF's own (resolved) folder, so a link
  // planted there never reads a file elsewhere. The message says no more than that.
  std::error_code ec;
  const std::filesystem::path real = std::filesystem::canonical(p, ec);
  const std::filesystem::path folder = std::filesystem::canonical(ctx->base_dir, ec);
  const auto inside = [&] {
    if (real.empty() || folder.empty()) return false;
    auto r = real.begin();
    for (auto f = folder.begin(); f != folder.end(); ++f, ++r)
      if (r == real.end() || *r != *f) return false;
    return r != real.end();
  };
  if (!inside()) {
    if (err)
      *err += p.filename().string() + ": an external buffer must be a file inside the glTF's folder; it is not read\n";
    return false;
  }
  auto data = read_regular_file(real.string(), kMaxFileBytes, "glTF buffer");
  if (!data) {
    if (err) *err += data.status().message() + "\n";
    return false;
  }
  out->assign(data->begin(), data->end());
  return true;
}

bool write_whole_file(std::string* err, const std::string&, const std::vector<unsigned char>&, void*) {
  if (err) *err += "meo writes glTF through its own atomic file output\n";
  return false;
}

// No images are decoded: meo reads skeletons and animation only (textures stay as bytes).
bool keep_image_bytes(tinygltf::Image*, const int, std::string*, std::string*, int, int, const unsigned char*, int,
                      void*) {
  return true;
}

std::string trim(std::string s) {
  while (!s.empty() && (s.back() == '\n' || s.back() == ' ')) s.pop_back();
  for (char& c : s)
    if (c == '\n') c = ';';
  return s;
}

bool in_range(int index, size_t size) { return index >= 0 && static_cast<size_t>(index) < size; }

// A file whose indices do not hold: its name, then what is wrong.
Status bad(const std::string& name, const std::string& what) { return ParseError(name + ": " + what); }

// Buffer views inside their buffers; accessors on buffer views that exist.
Status check_buffer_views(const tinygltf::Model& m, const std::string& name) {
  for (size_t i = 0; i < m.bufferViews.size(); ++i) {
    const auto& v = m.bufferViews[i];
    const std::string w = "buffer view " + std::to_string(i);
    if (!in_range(v.buffer, m.buffers.size()))
      return bad(name, w + ": buffer " + std::to_string(v.buffer) + " does not exist");
    const size_t size = m.buffers[static_cast<size_t>(v.buffer)].data.size();
    if (v.byteOffset > size || v.byteLength > size - v.byteOffset) {
      return bad(name, w + ": bytes " + std::to_string(v.byteOffset) + " + " + std::to_string(v.byteLength) +
                           " lie outside buffer " + std::to_string(v.buffer) + " (" + std::to_string(size) + " bytes)");
    }
  }
  for (size_t i = 0; i < m.accessors.size(); ++i) {
    const auto& a = m.accessors[i];
    if (a.bufferView != -1 && !in_range(a.bufferView, m.bufferViews.size())) {
      return bad(name,
                 "accessor " + std::to_string(i) + ": buffer view " + std::to_string(a.bufferView) + " does not exist");
    }
  }
  return Status::Ok();
}

// Node children, skins and meshes that exist; transforms of the right lengths.
Status check_nodes(const tinygltf::Model& m, const std::string& name) {
  for (size_t i = 0; i < m.nodes.size(); ++i) {
    const auto& n = m.nodes[i];
    const std::string w = "node " + std::to_string(i);
    for (int c : n.children)
      if (!in_range(c, m.nodes.size())) return bad(name, w + ": child " + std::to_string(c) + " does not exist");
    if (n.skin != -1 && !in_range(n.skin, m.skins.size()))
      return bad(name, w + ": skin " + std::to_string(n.skin) + " does not exist");
    if (n.mesh != -1 && !in_range(n.mesh, m.meshes.size()))
      return bad(name, w + ": mesh " + std::to_string(n.mesh) + " does not exist");
    if ((!n.translation.empty() && n.translation.size() != 3) || (!n.rotation.empty() && n.rotation.size() != 4) ||
        (!n.scale.empty() && n.scale.size() != 3) || (!n.matrix.empty() && n.matrix.size() != 16)) {
      return bad(name, w + ": a translation, rotation, scale or matrix of the wrong length");
    }
  }
  return Status::Ok();
}

// Mesh attributes, indices and materials that exist.
Status check_meshes(const tinygltf::Model& m, const std::string& name) {
  for (size_t i = 0; i < m.meshes.size(); ++i) {
    for (const auto& p : m.meshes[i].primitives) {
      for (const auto& [attr, acc] : p.attributes)
        if (!in_range(acc, m.accessors.size()))
          return bad(name, "mesh " + std::to_string(i) + " attribute " + attr + ": accessor " + std::to_string(acc) +
                               " does not exist");
      if (p.indices != -1 && !in_range(p.indices, m.accessors.size()))
        return bad(name,
                   "mesh " + std::to_string(i) + ": index accessor " + std::to_string(p.indices) + " does not exist");
      if (p.material != -1 && !in_range(p.material, m.materials.size()))
        return bad(name, "mesh " + std::to_string(i) + ": material " + std::to_string(p.material) + " does not exist");
    }
  }
  return Status::Ok();
}

// Skins with joints (within the joints limit), skeleton nodes and bind matrices that exist.
Status check_skins(const tinygltf::Model& m, const std::string& name, const Limits& lim) {
  for (size_t i = 0; i < m.skins.size(); ++i) {
    const auto& s = m.skins[i];
    const std::string w = "skin " + std::to_string(i);
    if (s.joints.empty()) return bad(name, w + " has no joints");
    if (static_cast<std::int64_t>(s.joints.size()) > lim.joints) {
      return limit_exceeded("joints", name + ": " + w + "'s joint count", static_cast<double>(s.joints.size()));
    }
    for (int j : s.joints)
      if (!in_range(j, m.nodes.size())) return bad(name, w + ": joint node " + std::to_string(j) + " does not exist");
    if (s.skeleton != -1 && !in_range(s.skeleton, m.nodes.size()))
      return bad(name, w + ": skeleton node " + std::to_string(s.skeleton) + " does not exist");
    if (s.inverseBindMatrices != -1 && !in_range(s.inverseBindMatrices, m.accessors.size()))
      return bad(name,
                 w + ": inverse bind matrix accessor " + std::to_string(s.inverseBindMatrices) + " does not exist");
  }
  return Status::Ok();
}

// Animation samplers on accessors that exist, channels on samplers and nodes that exist.
Status check_animations(const tinygltf::Model& m, const std::string& name) {
  for (size_t i = 0; i < m.animations.size(); ++i) {
    const auto& a = m.animations[i];
    const std::string w = "animation " + std::to_string(i);
    for (size_t k = 0; k < a.samplers.size(); ++k) {
      const auto& s = a.samplers[k];
      if (!in_range(s.input, m.accessors.size()) || !in_range(s.output, m.accessors.size())) {
        return bad(name, w + " sampler " + std::to_string(k) + ": accessor " +
                             std::to_string(in_range(s.input, m.accessors.size()) ? s.output : s.input) +
                             " does not exist");
      }
    }
    for (size_t k = 0; k < a.channels.size(); ++k) {
      const auto& c = a.channels[k];
      const std::string wc = w + " channel " + std::to_string(k);
      if (!in_range(c.sampler, a.samplers.size()))
        return bad(name, wc + ": sampler " + std::to_string(c.sampler) + " does not exist");
      if (c.target_node != -1 && !in_range(c.target_node, m.nodes.size()))
        return bad(name, wc + ": target node " + std::to_string(c.target_node) + " does not exist");
    }
  }
  return Status::Ok();
}

// Scene nodes that exist.
Status check_scenes(const tinygltf::Model& m, const std::string& name) {
  for (size_t i = 0; i < m.scenes.size(); ++i)
    for (int n : m.scenes[i].nodes)
      if (!in_range(n, m.nodes.size()))
        return bad(name, "scene " + std::to_string(i) + ": node " + std::to_string(n) + " does not exist");
  return Status::Ok();
}

Status check_tree(const tinygltf::Model& m, const std::string& name) {
  // One parent per node, and no cycle: a node reached twice from the children lists, or a walk up
  // longer than the node count.
  std::vector<int> parent(m.nodes.size(), -1);
  for (size_t i = 0; i < m.nodes.size(); ++i) {
    for (int c : m.nodes[i].children) {
      if (static_cast<size_t>(c) == i)
        return bad(name, "node " + std::to_string(i) + " is its own child (a cycle in the node graph)");
      if (parent[static_cast<size_t>(c)] != -1) {
        return bad(name, "node " + std::to_string(c) + " has two parents (nodes " +
                             std::to_string(parent[static_cast<size_t>(c)]) + " and " + std::to_string(i) +
                             "): the node graph must be a tree");
      }
      parent[static_cast<size_t>(c)] = static_cast<int>(i);
    }
  }
  std::vector<char> reaches_root(m.nodes.size(), 0);
  for (size_t i = 0; i < m.nodes.size(); ++i) {
    size_t n = i, steps = 0;
    while (!reaches_root[n] && parent[n] >= 0) {
      n = static_cast<size_t>(parent[n]);
      if (++steps > m.nodes.size()) return bad(name, "a cycle in the node graph through node " + std::to_string(i));
    }
    for (n = i; !reaches_root[n]; n = static_cast<size_t>(parent[n])) {
      reaches_root[n] = 1;
      if (parent[n] < 0) break;
    }
  }
  return Status::Ok();
}

Status check_indices(const tinygltf::Model& m, const std::string& name) {
  const Limits lim = limits();
  // Nodes beyond the skeleton (meshes, cameras, helpers) are allowed, within 64 per joint allowed.
  const std::int64_t max_nodes = lim.joints * 64 + 4096;
  if (static_cast<std::int64_t>(m.nodes.size()) > max_nodes) {
    return OutOfRange(name + ": " + std::to_string(m.nodes.size()) + " nodes, more than the " +
                      std::to_string(max_nodes) + " meo reads (64 per joint of the joints limit, docs/LIMITS.md)");
  }
  if (Status s = check_buffer_views(m, name); !s.ok()) return s;
  if (Status s = check_nodes(m, name); !s.ok()) return s;
  if (Status s = check_meshes(m, name); !s.ok()) return s;
  if (Status s = check_skins(m, name, lim); !s.ok()) return s;
  if (Status s = check_animations(m, name); !s.ok()) return s;
  if (Status s = check_scenes(m, name); !s.ok()) return s;
  return check_tree(m, name);
}

}  // namespace

std::vector<int> node_parents(const tinygltf::Model& model) {
  std::vector<int> parent(model.nodes.size(), -1);
  for (size_t i = 0; i < model.nodes.size(); ++i)
    for (int c : model.nodes[i].children) parent[static_cast<size_t>(c)] = static_cast<int>(i);
  return parent;
}

namespace {

// The deepest nesting of arrays and objects in JSON text (strings skipped), counted without parsing,
// so that tinygltf's recursive parser is never handed more than json_depth levels.
std::int64_t json_nesting(std::string_view text) {
  std::int64_t depth = 0, deepest = 0;
  bool in_string = false;
  for (size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (in_string) {
      if (c == '\\')
        ++i;
      else if (c == '"')
        in_string = false;
    } else if (c == '"') {
      in_string = true;
    } else if (c == '[' || c == '{') {
      deepest = std::max(deepest, ++depth);
    } else if (c == ']' || c == '}') {
      --depth;
    }
  }
  return deepest;
}

// The JSON of a glTF or of a GLB's first chunk (the bytes as they are when the header is short).
std::string_view json_text(std::string_view bytes, bool binary) {
  if (!binary || bytes.size() < 20) return bytes;
  std::uint32_t length = 0;
  std::memcpy(&length, bytes.data() + 12, 4);
  return bytes.substr(20, std::min<size_t>(length, bytes.size() - 20));
}

}  // namespace

Expected<tinygltf::Model> load_model(std::string_view bytes, const std::string& name, const std::string& base_dir) {
  if (bytes.size() > 0xffffffffu) return OutOfRange(name + ": larger than 4 GiB, past what glTF can hold");
  {
    const std::int64_t depth = json_nesting(json_text(bytes, bytes.size() >= 4 && bytes.substr(0, 4) == "glTF"));
    if (depth > limits().json_depth) {
      return limit_exceeded("json_depth", name + ": the JSON nests arrays and objects too deeply",
                            static_cast<double>(depth));
    }
  }
  tinygltf::TinyGLTF loader;
  FsContext ctx{base_dir, ""};
  loader.SetFsCallbacks({&file_exists, &expand_path, &read_whole_file, &write_whole_file, &ctx});
  loader.SetImageLoader(&keep_image_bytes, nullptr);
  tinygltf::Model model;
  std::string err, warn;
  bool ok = false;
  const bool binary = bytes.size() >= 4 && bytes.substr(0, 4) == "glTF";
  try {
    if (binary) {
      ok = loader.LoadBinaryFromMemory(&model, &err, &warn, reinterpret_cast<const unsigned char*>(bytes.data()),
                                       static_cast<unsigned int>(bytes.size()), base_dir);
    } else {
      ok = loader.LoadASCIIFromString(&model, &err, &warn, bytes.data(), static_cast<unsigned int>(bytes.size()),
                                      base_dir);
    }
  } catch (const std::exception& e) {
    ok = false;
    err = e.what();
  }
  if (!ok) {
    if (err.empty()) err = "not a glTF 2.0 file";
    return ParseError(name + ": " + std::string(binary ? "GLB" : "glTF") + ": " + trim(err));
  }
  const Status s = check_indices(model, name);
  if (!s.ok()) return s;
  return model;
}

Expected<tinygltf::Model> load_model_file(const std::string& path) {
  auto bytes = read_regular_file(path, kMaxFileBytes, "glTF file");
  if (!bytes) return bytes.status();
  std::error_code ec;
  std::filesystem::path dir = std::filesystem::absolute(std::filesystem::path(path), ec).parent_path();
  return load_model(*bytes, path, dir.string());
}

namespace {

// A decomposed transform whose numbers overflowed (a matrix of 1e308s) is refused, not used.
Expected<Trs> finite_trs(const Trs& trs, const tinygltf::Model& model, int index, const std::string& name) {
  if (trs.t.allFinite() && trs.r.coeffs().allFinite() && trs.s.allFinite()) return trs;
  return ParseError(name + ": node " + std::to_string(index) + " (" + model.nodes[static_cast<size_t>(index)].name +
                    ") has a transform too large to compute with");
}

}  // namespace

Expected<Trs> node_rest(const tinygltf::Model& model, int index, const std::string& name) {
  const auto& n = model.nodes[static_cast<size_t>(index)];
  Trs trs;
  const auto finite = [](const std::vector<double>& v) {
    for (double d : v)
      if (!std::isfinite(d)) return false;
    return true;
  };
  if (!finite(n.translation) || !finite(n.rotation) || !finite(n.scale) || !finite(n.matrix)) {
    return ParseError(name + ": node " + std::to_string(index) + " (" + n.name + ") has a value that is not finite");
  }
  if (n.matrix.size() == 16) {
    Eigen::Matrix4d m;
    for (int c = 0; c < 4; ++c)
      for (int r = 0; r < 4; ++r) m(r, c) = n.matrix[static_cast<size_t>(c * 4 + r)];
    trs.t = m.block<3, 1>(0, 3);
    Mat3 a = m.block<3, 3>(0, 0);
    for (int c = 0; c < 3; ++c) trs.s[c] = a.col(c).norm();
    if (a.determinant() <= 0 || trs.s.minCoeff() <= 0) {
      return Unsupported(name + ": node " + std::to_string(index) + " (" + n.name +
                         ") has a mirroring or degenerate matrix, which meo's skeletons cannot hold");
    }
    Mat3 rot = a;
    for (int c = 0; c < 3; ++c) rot.col(c) /= trs.s[c];
    if ((rot.transpose() * rot - Mat3::Identity()).cwiseAbs().maxCoeff() > 1e-4) {
      return Unsupported(name + ": node " + std::to_string(index) + " (" + n.name + ") has a sheared matrix");
    }
    trs.r = Quat(rot).normalized();
    return finite_trs(trs, model, index, name);
  }
  if (n.translation.size() == 3) trs.t = Vec3(n.translation[0], n.translation[1], n.translation[2]);
  if (n.rotation.size() == 4) {
    trs.r = Quat(n.rotation[3], n.rotation[0], n.rotation[1], n.rotation[2]);
    // Scaled by its largest component first, so that components near 1e308 do not overflow the norm.
    const double big = trs.r.coeffs().cwiseAbs().maxCoeff();
    if (big > 0) trs.r.coeffs() /= big;
    if (big * trs.r.norm() < 1e-6) {
      return ParseError(name + ": node " + std::to_string(index) + " (" + n.name + ") has a zero rotation quaternion");
    }
    trs.r.normalize();
  }
  if (n.scale.size() == 3) trs.s = Vec3(n.scale[0], n.scale[1], n.scale[2]);
  return finite_trs(trs, model, index, name);
}

}  // namespace meo::gltf
