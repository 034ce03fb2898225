// FBX through Assimp (meo/fbx/assimp_reader.hpp; docs/FORMATS.md, "FBX"). The file is parsed
// by Assimp without post-processing and with FBX pivots collapsed; meo then
//  1. picks the skeleton: nodes that are animated or are mesh bones, under their topmost such node
//     (or the lowest common ancestor of several), plus leaf nodes below them (end bones); nodes
//     between bones that are neither (helpers, "$AssimpFbx$" pivots) are folded into the joints
//     below them, and a constant Null root with one child joint (Blender's armature object, a
//     group node) is folded into its child;
//  2. evaluates every node's global transform per output frame (keys interpolated linearly,
//     rotations by slerp), maps it to metres and meo's axes (FBX UnitScaleFactor and the
//     Up/Front/Coord axis settings) and splits it into a world position and rotation;
//  3. expresses the result the way a BVH is: rest offsets are the nodes' own (static) pose in
//     world axes, rotations are relative to that rest, and joints whose distance from their parent
//     changes get position channels.
#include "meo/fbx/assimp_reader.hpp"

#include <assimp/config.h>
#include <assimp/scene.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <assimp/Importer.hpp>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <map>
#include <optional>
#include <set>
#include <sstream>
#include <tuple>

#include "meo/core/io/file_output.hpp"
#include "meo/core/limits.hpp"
#include "meo/fbx/big_stack.hpp"
#include "meo/fbx/fbx_prescan.hpp"

namespace meo::fbx {
namespace {

using Affine = Eigen::Matrix4d;

constexpr std::uint64_t kMaxFbxFileBytes = std::uint64_t{1} << 30;

std::string num(double v) {
  std::ostringstream s;
  s.precision(6);
  s << v;
  return s.str();
}

// Binary FBX starts with "Kaydara FBX Binary"; ASCII FBX has an FBXHeaderExtension (or at least an
// FBXVersion) near its start. Anything else is refused before Assimp guesses another format.
bool looks_like_fbx(const std::string& bytes) {
  static const char kBinary[] = "Kaydara FBX Binary";
  if (bytes.compare(0, sizeof kBinary - 1, kBinary) == 0) return true;
  const std::string head = bytes.substr(0, 1 << 16);
  return head.find("FBXHeaderExtension") != std::string::npos || head.find("FBXVersion") != std::string::npos;
}

struct Loaded {
  std::unique_ptr<Assimp::Importer> importer;
  const aiScene* scene = nullptr;
};

// Assimp's scene of `bytes`; call it on the big stack (run_with_assimp), where it is also freed.
Expected<Loaded> load(const std::string& bytes, const std::string& path) {
  Loaded l;
  l.importer = std::make_unique<Assimp::Importer>();
  auto& imp = *l.importer;
  imp.SetPropertyBool(AI_CONFIG_IMPORT_FBX_PRESERVE_PIVOTS, false);
  imp.SetPropertyBool(AI_CONFIG_IMPORT_FBX_READ_MATERIALS, false);
  imp.SetPropertyBool(AI_CONFIG_IMPORT_FBX_READ_TEXTURES, false);
  imp.SetPropertyBool(AI_CONFIG_IMPORT_FBX_READ_CAMERAS, false);
  imp.SetPropertyBool(AI_CONFIG_IMPORT_FBX_READ_LIGHTS, false);
  imp.SetPropertyBool(AI_CONFIG_IMPORT_FBX_OPTIMIZE_EMPTY_ANIMATION_CURVES, false);
  try {
    l.scene = imp.ReadFileFromMemory(bytes.data(), bytes.size(), 0, "fbx");
  } catch (const std::exception& e) {
    return ParseError(path + ": Assimp cannot read this FBX file (" + e.what() + ")");
  } catch (...) {
    return ParseError(path + ": Assimp cannot read this FBX file");
  }
  if (l.scene == nullptr || l.scene->mRootNode == nullptr) {
    const char* why = imp.GetErrorString();
    return ParseError(path + ": Assimp cannot read this FBX file (" + std::string(why && *why ? why : "no scene") +
                      ")");
  }
  return l;
}

// Runs `read` (which loads the scene and uses it) on a thread whose stack fits what the pre-scan
// found, after refusing what is not FBX or is past the limits (docs/LIMITS.md, "FBX files").
template <class T, class Read>
Expected<T> run_with_assimp(const std::string& bytes, const std::string& path, Read read) {
  if (bytes.empty()) return ParseError(path + ": not an FBX file (it is empty)");
  if (!looks_like_fbx(bytes)) {
    return ParseError(path +
                      ": not an FBX file (neither the binary header \"Kaydara FBX Binary\" nor an ASCII "
                      "FBXHeaderExtension)");
  }
  FbxCensus census;
  if (Status st = prescan_fbx(bytes, path, limits(), &census); !st.ok()) return st;
  std::optional<Expected<T>> out;
  Status st =
      run_on_big_stack(assimp_stack_bytes(census.record_depth, census.model_depth), [&] { out.emplace(read()); });
  if (!st.ok()) return Status(st.code(), path + ": " + st.message());
  return std::move(*out);
}

Expected<std::string> file_bytes(const std::string& path) {
  return read_regular_file(path, kMaxFbxFileBytes, "FBX file");
}

// Assimp keeps FBX doubles such as UnitScaleFactor as floats: the shortest decimal that is the same
// float is the value the file wrote (2.54, not 2.5399999618).
double shortest_decimal(float f) {
  if (!std::isfinite(f)) return f;
  for (int digits = 1; digits <= 9; ++digits) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.*g", digits, static_cast<double>(f));
    const double d = std::strtod(buf, nullptr);
    if (static_cast<float>(d) == f) return d;
  }
  return f;
}

bool meta_number(const aiScene* scene, const char* key, double* out) {
  const aiMetadata* m = scene->mMetaData;
  if (m == nullptr) return false;
  for (unsigned i = 0; i < m->mNumProperties; ++i) {
    if (std::strcmp(m->mKeys[i].C_Str(), key) != 0) continue;
    const aiMetadataEntry& e = m->mValues[i];
    switch (e.mType) {
      case AI_BOOL:
        *out = *static_cast<const bool*>(e.mData) ? 1 : 0;
        return true;
      case AI_INT32:
        *out = *static_cast<const int32_t*>(e.mData);
        return true;
      case AI_UINT64:
        *out = static_cast<double>(*static_cast<const uint64_t*>(e.mData));
        return true;
      case AI_FLOAT:
        *out = shortest_decimal(*static_cast<const float*>(e.mData));
        return true;
      case AI_DOUBLE:
        *out = *static_cast<const double*>(e.mData);
        return true;
      default:
        return false;
    }
  }
  return false;
}

// Assimp's FBX importer marks Null models (Blender's armature object, groups) IsNull; bones are
// LimbNodes.
bool is_null_node(const aiNode* n) {
  bool v = false;
  return n->mMetaData != nullptr && n->mMetaData->Get("IsNull", v) && v;
}

std::string anim_name(const aiAnimation* a, unsigned index) {
  const std::string n = a->mName.C_Str();
  return n.empty() ? "animation " + std::to_string(index) : n;
}

// Which animation: "" the first, digits an index, else a name (Assimp names FBX stacks
// "Armature|Action" after Blender; the part after the last '|' matches too).
Expected<unsigned> pick_animation(const std::string& path, const aiScene* s, const std::string& want) {
  if (s->mNumAnimations == 0) {
    return InvalidArgument(path + ": no animation (the file holds " +
                           std::string(s->mNumMeshes > 0 ? "meshes" : "nodes") +
                           " but no animation stack; export it with its animation baked)");
  }
  if (want.empty()) return 0u;
  std::vector<std::string> names;
  for (unsigned i = 0; i < s->mNumAnimations; ++i) names.push_back(anim_name(s->mAnimations[i], i));
  const bool digits = std::all_of(want.begin(), want.end(), [](char c) { return c >= '0' && c <= '9'; });
  if (digits && want.size() < 9) {
    const unsigned long i = std::stoul(want);
    if (i < s->mNumAnimations) return static_cast<unsigned>(i);
  }
  for (unsigned i = 0; i < names.size(); ++i) {
    if (names[i] == want) return i;
  }
  for (unsigned i = 0; i < names.size(); ++i) {
    const auto bar = names[i].rfind('|');
    if (bar != std::string::npos && names[i].substr(bar + 1) == want) return i;
  }
  std::string list;
  for (unsigned i = 0; i < names.size(); ++i) list += (i ? ", " : "") + std::to_string(i) + " \"" + names[i] + "\"";
  return InvalidArgument(path + ": no animation \"" + want + "\" (the file has " + list + ")");
}

Affine to_eigen(const aiMatrix4x4& m) {
  Affine a;
  a << m.a1, m.a2, m.a3, m.a4, m.b1, m.b2, m.b3, m.b4, m.c1, m.c2, m.c3, m.c4, m.d1, m.d2, m.d3, m.d4;
  return a;
}

// Linear interpolation of vector keys at time t (clamped to the first and last key).
Vec3 sample_vec(const aiVectorKey* k, unsigned n, double t) {
  if (n == 1 || t <= k[0].mTime) return Vec3(k[0].mValue.x, k[0].mValue.y, k[0].mValue.z);
  if (t >= k[n - 1].mTime) return Vec3(k[n - 1].mValue.x, k[n - 1].mValue.y, k[n - 1].mValue.z);
  const auto* hi = std::upper_bound(k, k + n, t, [](double v, const aiVectorKey& key) { return v < key.mTime; });
  const aiVectorKey& b = *hi;
  const aiVectorKey& a = *(hi - 1);
  const double span = b.mTime - a.mTime;
  const double u = span > 0 ? (t - a.mTime) / span : 0.0;
  const Vec3 va(a.mValue.x, a.mValue.y, a.mValue.z), vb(b.mValue.x, b.mValue.y, b.mValue.z);
  return va + (vb - va) * u;
}

Quat sample_quat(const aiQuatKey* k, unsigned n, double t) {
  auto q = [](const aiQuaternion& v) { return Quat(v.w, v.x, v.y, v.z).normalized(); };
  if (n == 1 || t <= k[0].mTime) return q(k[0].mValue);
  if (t >= k[n - 1].mTime) return q(k[n - 1].mValue);
  const auto* hi = std::upper_bound(k, k + n, t, [](double v, const aiQuatKey& key) { return v < key.mTime; });
  const double span = hi->mTime - (hi - 1)->mTime;
  const double u = span > 0 ? (t - (hi - 1)->mTime) / span : 0.0;
  return q((hi - 1)->mValue).slerp(u, q(hi->mValue));
}

struct Node {
  const aiNode* node = nullptr;
  int parent = -1;
  const aiNodeAnim* channel = nullptr;
  Vec3 static_t = Vec3::Zero();
  Quat static_r = Quat::Identity();
  Vec3 static_s = Vec3::Ones();
};

// The node's local transform at time t (ticks): its channel's keys, else its static transform.
Affine local_at(const Node& n, double t) {
  if (n.channel == nullptr) return to_eigen(n.node->mTransformation);
  const aiNodeAnim* c = n.channel;
  const Vec3 tr = c->mNumPositionKeys ? sample_vec(c->mPositionKeys, c->mNumPositionKeys, t) : n.static_t;
  const Quat r = c->mNumRotationKeys ? sample_quat(c->mRotationKeys, c->mNumRotationKeys, t) : n.static_r;
  const Vec3 s = c->mNumScalingKeys ? sample_vec(c->mScalingKeys, c->mNumScalingKeys, t) : n.static_s;
  Affine a = Affine::Identity();
  a.block<3, 3>(0, 0) = r.toRotationMatrix() * s.asDiagonal();
  a.block<3, 1>(0, 3) = tr;
  return a;
}

bool finite(const Affine& a) { return a.allFinite(); }

// The rotation of a scaled (not sheared) transform: its columns normalised and re-orthonormalised.
bool rotation_of(const Eigen::Matrix3d& m, Quat* out) {
  Eigen::Matrix3d r = m;
  for (int c = 0; c < 3; ++c) {
    const double n = r.col(c).norm();
    if (!(n > 1e-12)) return false;
    r.col(c) /= n;
  }
  if (r.determinant() < 0) return false;
  Eigen::JacobiSVD<Eigen::Matrix3d> svd(r, Eigen::ComputeFullU | Eigen::ComputeFullV);
  *out = Quat(svd.matrixU() * svd.matrixV().transpose()).normalized();
  return true;
}

// FBX axis settings to meo's axes (docs/CONVENTIONS.md: Y up, +Z the character's front, +X its left
// for a right-handed file): rows are the file's Coord, Up and Front vectors.
Expected<Eigen::Matrix3d> axis_matrix(const std::string& path, const aiScene* s) {
  double up = 1, up_sign = 1, front = 2, front_sign = 1, coord = 0, coord_sign = 1;
  meta_number(s, "UpAxis", &up);
  meta_number(s, "UpAxisSign", &up_sign);
  meta_number(s, "FrontAxis", &front);
  meta_number(s, "FrontAxisSign", &front_sign);
  meta_number(s, "CoordAxis", &coord);
  meta_number(s, "CoordAxisSign", &coord_sign);
  auto axis = [](double a, double sign, Eigen::RowVector3d* row) {
    const int i = static_cast<int>(a);
    if (i < 0 || i > 2 || static_cast<double>(i) != a) return false;
    *row = Eigen::RowVector3d::Zero();
    (*row)(i) = sign < 0 ? -1.0 : 1.0;
    return true;
  };
  Eigen::Matrix3d m;
  Eigen::RowVector3d rx, ry, rz;
  if (!axis(coord, coord_sign, &rx) || !axis(up, up_sign, &ry) || !axis(front, front_sign, &rz)) {
    return ParseError(path + ": the axis settings are not axes (UpAxis " + num(up) + ", FrontAxis " + num(front) +
                      ", CoordAxis " + num(coord) + ")");
  }
  m.row(0) = rx;
  m.row(1) = ry;
  m.row(2) = rz;
  const double det = m.determinant();
  if (std::abs(det) < 0.5) {
    return ParseError(path + ": the axis settings name one axis twice (UpAxis " + num(up) + ", FrontAxis " +
                      num(front) + ", CoordAxis " + num(coord) + ")");
  }
  if (det < 0) {
    // A left-handed file: mirror X (its Coord axis is the character's right).
    m.row(0) = -m.row(0);
  }
  return m;
}

Expected<std::vector<std::string>> animation_names(const aiScene* scene) {
  std::vector<std::string> names;
  for (unsigned i = 0; i < scene->mNumAnimations; ++i) names.push_back(anim_name(scene->mAnimations[i], i));
  return names;
}

Expected<Motion> motion_from_scene(const aiScene* scene, const std::string& path, const MotionReadOptions& options);

}  // namespace

Expected<std::vector<std::string>> list_fbx_animations_with_assimp(const std::string& path) {
  auto bytes = file_bytes(path);
  if (!bytes.ok()) return bytes.status();
  return run_with_assimp<std::vector<std::string>>(*bytes, path, [&]() -> Expected<std::vector<std::string>> {
    auto l = load(*bytes, path);
    if (!l.ok()) return l.status();
    return animation_names(l->scene);
  });
}

Expected<Motion> read_fbx_memory_with_assimp(const std::string& bytes, const std::string& name,
                                             const MotionReadOptions& options) {
  if (Status st = check_unit_scale(options.unit_scale, name + ": unit_scale"); !st.ok()) return st;
  if (options.sample_fps != 0) {
    if (Status st = check_fps(options.sample_fps, name + ": sample_fps"); !st.ok()) return st;
  }
  return run_with_assimp<Motion>(bytes, name, [&]() -> Expected<Motion> {
    auto l = load(bytes, name);
    if (!l.ok()) return l.status();
    return motion_from_scene(l->scene, name, options);
  });
}

Expected<Motion> read_fbx_with_assimp(const std::string& path, const MotionReadOptions& options) {
  if (Status st = check_unit_scale(options.unit_scale, path + ": unit_scale"); !st.ok()) return st;
  if (options.sample_fps != 0) {
    if (Status st = check_fps(options.sample_fps, path + ": sample_fps"); !st.ok()) return st;
  }
  auto bytes = file_bytes(path);
  if (!bytes.ok()) return bytes.status();
  return read_fbx_memory_with_assimp(*bytes, path, options);
}

namespace {

// The file's metres per unit: options.unit_scale, else its UnitScaleFactor (centimetres per unit).
Expected<double> scene_unit_scale(const aiScene* scene, const std::string& path, const MotionReadOptions& options) {
  double unit_cm = 1.0;  // FBX: UnitScaleFactor is centimetres per file unit (default 1, cm)
  meta_number(scene, "UnitScaleFactor", &unit_cm);
  if (!(std::isfinite(unit_cm) && unit_cm > 0)) {
    return ParseError(path + ": its UnitScaleFactor (" + num(unit_cm) + ") is not a positive number");
  }
  const double scale = options.unit_scale > 0 ? options.unit_scale : unit_cm * 0.01;
  if (Status st = check_unit_scale(scale, path + ": the unit (UnitScaleFactor " + num(unit_cm) + " cm)"); !st.ok()) {
    return st;
  }
  return scale;
}

// The animation's keys, before they are read (the pre-scan bounded the file's curve keys).
Status check_key_count(const aiAnimation* anim, const std::string& path, const std::string& anim_label,
                       const Limits& lim) {
  double keys = 0;
  for (unsigned c = 0; c < anim->mNumChannels; ++c) {
    const aiNodeAnim* ch = anim->mChannels[c];
    keys += static_cast<double>(ch->mNumPositionKeys) + ch->mNumRotationKeys + ch->mNumScalingKeys;
  }
  if (keys > static_cast<double>(lim.animation_keys)) {
    return limit_exceeded("animation_keys", path + ": " + anim_label + " has too many keys", keys);
  }
  return Status::Ok();
}

// All nodes of the scene with their static transforms, depth first (parents first), iteratively.
Expected<std::vector<Node>> scene_nodes(const aiScene* scene, const std::string& path, const Limits& lim) {
  std::vector<Node> nodes;
  std::vector<std::tuple<const aiNode*, int, int64_t>> stack{{scene->mRootNode, -1, 0}};
  while (!stack.empty()) {
    auto [n, parent, depth] = stack.back();
    stack.pop_back();
    if (static_cast<int64_t>(nodes.size()) >= max_fbx_nodes(lim)) {
      return limit_exceeded("joints", path + ": the scene's nodes", static_cast<double>(nodes.size()));
    }
    if (depth > lim.node_depth) {
      return limit_exceeded("node_depth", path + ": the scene's node chain is too deep", static_cast<double>(depth));
    }
    Node rec;
    rec.node = n;
    rec.parent = parent;
    aiVector3D s, t;
    aiQuaternion r;
    n->mTransformation.Decompose(s, r, t);
    rec.static_t = Vec3(t.x, t.y, t.z);
    rec.static_r = Quat(r.w, r.x, r.y, r.z).normalized();
    rec.static_s = Vec3(s.x, s.y, s.z);
    const int self = static_cast<int>(nodes.size());
    nodes.push_back(rec);
    for (unsigned c = n->mNumChildren; c-- > 0;) stack.push_back({n->mChildren[c], self, depth + 1});
  }
  return nodes;
}

// Assimp's "$AssimpFbx$" pivot helpers are never bones.
bool is_helper(const Node& n) { return std::string(n.node->mName.C_Str()).find("$AssimpFbx$") != std::string::npos; }

// Every key of a translation or scaling track (`what`) is finite.
Status check_vector_keys(const aiVectorKey* keys, unsigned count, const char* what, const aiNodeAnim* ch,
                         const std::string& path, const std::string& anim_label) {
  for (unsigned k = 0; k < count; ++k) {
    const auto& key = keys[k];
    if (!std::isfinite(key.mTime) || !std::isfinite(key.mValue.x) || !std::isfinite(key.mValue.y) ||
        !std::isfinite(key.mValue.z)) {
      return ParseError(path + ": " + anim_label + ", node \"" + ch->mNodeName.C_Str() + "\": " + what + " key " +
                        std::to_string(k) + " is not finite");
    }
  }
  return Status::Ok();
}

// Every key of a channel is finite, and every rotation key a rotation.
Status check_channel_keys(const aiNodeAnim* ch, const std::string& path, const std::string& anim_label) {
  if (Status s = check_vector_keys(ch->mPositionKeys, ch->mNumPositionKeys, "translation", ch, path, anim_label);
      !s.ok())
    return s;
  for (unsigned k = 0; k < ch->mNumRotationKeys; ++k) {
    const auto& key = ch->mRotationKeys[k];
    const auto& q = key.mValue;
    if (!std::isfinite(key.mTime) || !std::isfinite(q.w) || !std::isfinite(q.x) || !std::isfinite(q.y) ||
        !std::isfinite(q.z) || !(q.w * q.w + q.x * q.x + q.y * q.y + q.z * q.z > 1e-12)) {
      return ParseError(path + ": " + anim_label + ", node \"" + ch->mNodeName.C_Str() + "\": rotation key " +
                        std::to_string(k) + " is not a finite rotation");
    }
  }
  if (Status s = check_vector_keys(ch->mScalingKeys, ch->mNumScalingKeys, "scaling", ch, path, anim_label); !s.ok())
    return s;
  return Status::Ok();
}

// The first and last key time (ticks) over the animation's channels.
struct KeySpan {
  double first = 0, last = 0;
  bool any = false;
  void add(double a, double b) {
    if (!any) first = a, last = b;
    first = std::min(first, a);
    last = std::max(last, b);
    any = true;
  }
};

// Bones: animated nodes and mesh bones; "$AssimpFbx$" pivot helpers never. Each animated node gets
// its channel (the first naming it) and `span` the key times.
Status mark_bones(const aiScene* scene, const aiAnimation* anim, const std::string& path, const std::string& anim_label,
                  std::vector<Node>* nodes, std::vector<char>* bone, KeySpan* span) {
  const int node_count = static_cast<int>(nodes->size());
  std::map<std::string, int> by_name;
  for (int i = 0; i < node_count; ++i) by_name.emplace((*nodes)[static_cast<size_t>(i)].node->mName.C_Str(), i);
  bone->assign(static_cast<size_t>(node_count), 0);
  for (unsigned c = 0; c < anim->mNumChannels; ++c) {
    const aiNodeAnim* ch = anim->mChannels[c];
    auto it = by_name.find(ch->mNodeName.C_Str());
    if (it == by_name.end()) continue;
    Node& n = (*nodes)[static_cast<size_t>(it->second)];
    if (n.channel == nullptr) n.channel = ch;
    if (!is_helper(n)) (*bone)[static_cast<size_t>(it->second)] = 1;
    if (Status st = check_channel_keys(ch, path, anim_label); !st.ok()) return st;
    if (ch->mNumPositionKeys) span->add(ch->mPositionKeys[0].mTime, ch->mPositionKeys[ch->mNumPositionKeys - 1].mTime);
    if (ch->mNumRotationKeys) span->add(ch->mRotationKeys[0].mTime, ch->mRotationKeys[ch->mNumRotationKeys - 1].mTime);
    if (ch->mNumScalingKeys) span->add(ch->mScalingKeys[0].mTime, ch->mScalingKeys[ch->mNumScalingKeys - 1].mTime);
  }
  for (unsigned m = 0; m < scene->mNumMeshes; ++m) {
    const aiMesh* mesh = scene->mMeshes[m];
    for (unsigned b = 0; b < mesh->mNumBones; ++b) {
      auto it = by_name.find(mesh->mBones[b]->mName.C_Str());
      if (it != by_name.end() && !is_helper((*nodes)[static_cast<size_t>(it->second)])) {
        (*bone)[static_cast<size_t>(it->second)] = 1;
      }
    }
  }
  if (!span->any) return InvalidArgument(path + ": " + anim_label + " has no keys on any node of the scene");
  return Status::Ok();
}

// Node i and its ancestors, the scene root first.
std::vector<int> ancestors(const std::vector<Node>& nodes, int i) {
  std::vector<int> a;
  for (; i >= 0; i = nodes[static_cast<size_t>(i)].parent) a.push_back(i);
  std::reverse(a.begin(), a.end());
  return a;
}

// The skeleton's top: the one topmost bone, or the lowest common ancestor of several.
Expected<int> skeleton_top(const std::vector<Node>& nodes, const std::vector<char>& bone, const std::string& path,
                           const std::string& anim_label) {
  const int node_count = static_cast<int>(nodes.size());
  std::vector<char> under_bone(static_cast<size_t>(node_count), 0);  // a strict ancestor is a bone
  std::vector<int> tops;
  for (int i = 0; i < node_count; ++i) {
    const int p = nodes[static_cast<size_t>(i)].parent;
    under_bone[static_cast<size_t>(i)] = p >= 0 && (bone[static_cast<size_t>(p)] || under_bone[static_cast<size_t>(p)]);
    if (bone[static_cast<size_t>(i)] && !under_bone[static_cast<size_t>(i)]) tops.push_back(i);
  }
  if (tops.empty()) return InvalidArgument(path + ": no skeleton (no node is animated by " + anim_label + ")");
  int top = tops[0];
  if (tops.size() > 1) {
    std::vector<int> common = ancestors(nodes, tops[0]);
    for (size_t k = 1; k < tops.size(); ++k) {
      const auto a = ancestors(nodes, tops[k]);
      size_t n = 0;
      while (n < common.size() && n < a.size() && common[n] == a[n]) ++n;
      common.resize(n);
    }
    top = common.back();  // the scene root at worst
  }
  return top;
}

// Below the top: a bone is a joint; so is a node with no bone below it that holds no mesh (an end
// bone). Other nodes (helpers between bones) are folded into the joints below them.
std::vector<int> joint_nodes_below(const std::vector<Node>& nodes, const std::vector<char>& bone, int top) {
  const int node_count = static_cast<int>(nodes.size());
  std::vector<char> in_top(static_cast<size_t>(node_count), 0), has_bone_below(static_cast<size_t>(node_count), 0);
  for (int i = 0; i < node_count; ++i) {
    const int p = nodes[static_cast<size_t>(i)].parent;
    in_top[static_cast<size_t>(i)] = i == top || (p >= 0 && in_top[static_cast<size_t>(p)]);
  }
  for (int i = node_count - 1; i >= 0; --i) {
    const int p = nodes[static_cast<size_t>(i)].parent;
    if (p >= 0 && (bone[static_cast<size_t>(i)] || has_bone_below[static_cast<size_t>(i)])) {
      has_bone_below[static_cast<size_t>(p)] = 1;
    }
  }
  std::vector<int> joint_nodes;
  for (int i = 0; i < node_count; ++i) {
    if (!in_top[static_cast<size_t>(i)]) continue;
    const aiNode* n = nodes[static_cast<size_t>(i)].node;
    const bool end_bone =
        !has_bone_below[static_cast<size_t>(i)] && n->mNumMeshes == 0 && !is_helper(nodes[static_cast<size_t>(i)]);
    if (i == top || bone[static_cast<size_t>(i)] || end_bone) joint_nodes.push_back(i);
  }
  return joint_nodes;
}

// The output frames: their rate (options.sample_fps, else the file's, else 30) and count.
struct Timing {
  double ticks_per_second = 30;
  double fps = 30;
  int frames = 0;
};

Expected<Timing> output_timing(const aiAnimation* anim, const KeySpan& span, size_t joints,
                               const MotionReadOptions& options, const Limits& lim, const std::string& path,
                               const std::string& anim_label) {
  const double tps = anim->mTicksPerSecond > 0 ? anim->mTicksPerSecond : 0.0;
  double file_fps = 0;
  if (tps >= lim.min_fps && tps <= lim.max_fps && tps != 1.0) file_fps = tps;  // FBX: ticks are frames
  Timing t;
  t.ticks_per_second = tps > 0 ? tps : 30.0;
  t.fps = options.sample_fps > 0 ? options.sample_fps : (file_fps > 0 ? file_fps : 30.0);
  if (Status st = check_fps(t.fps, path + ": the frame rate"); !st.ok()) return st;
  const double seconds = (span.last - span.first) / t.ticks_per_second;
  const double frames_d = std::floor(seconds * t.fps + 1e-6) + 1;
  if (Status st = check_motion_size(frames_d, static_cast<double>(joints), path + ": " + anim_label); !st.ok()) {
    return st;
  }
  t.frames = static_cast<int>(frames_d);
  return t;
}

// Each joint's parent joint: the joint of its nearest ancestor node that is one (-1 for the first).
std::vector<int> joint_parents(const std::vector<Node>& nodes, const std::vector<int>& joint_nodes) {
  const int jn = static_cast<int>(joint_nodes.size());
  std::vector<int> joint_parent(static_cast<size_t>(jn), -1);
  std::map<int, int> joint_of;
  for (int k = 0; k < jn; ++k) joint_of[joint_nodes[static_cast<size_t>(k)]] = k;
  for (int k = 1; k < jn; ++k) {
    int p = nodes[static_cast<size_t>(joint_nodes[static_cast<size_t>(k)])].parent;
    while (joint_of.find(p) == joint_of.end()) p = nodes[static_cast<size_t>(p)].parent;
    joint_parent[static_cast<size_t>(k)] = joint_of[p];
  }
  return joint_parent;
}

// The joints' world positions and rotations in metres and meo's axes, in the rest pose and at each
// output frame, from the world transforms of every node up to the last joint.
class PoseSampler {
 public:
  PoseSampler(const std::vector<Node>& nodes, const std::vector<int>& joint_nodes, const std::vector<int>& joint_parent,
              const Eigen::Matrix3d& axes, double scale, const KeySpan& span, const Timing& timing,
              const std::string& path)
      : nodes_(nodes),
        joint_nodes_(joint_nodes),
        joint_parent_(joint_parent),
        span_(span),
        timing_(timing),
        path_(path) {
    convert_.block<3, 3>(0, 0) = axes * scale;
    last_needed_ = *std::max_element(joint_nodes.begin(), joint_nodes.end());
    world_.resize(static_cast<size_t>(last_needed_ + 1));
    const size_t jn = joint_nodes.size();
    pos.resize(jn);
    rot.resize(jn);
    rest_pos.resize(jn);
    rest_rot.resize(jn);
  }

  // The rest pose: the nodes' own (static) transforms.
  Status rest() {
    if (Status st = evaluate(0, true); !st.ok()) return st;
    return split(&rest_pos, &rest_rot);
  }

  // Output frame f into pos and rot.
  Status frame(int f) {
    const double t = span_.first + f / timing_.fps * timing_.ticks_per_second;
    if (Status st = evaluate(std::min(t, span_.last), false); !st.ok()) return st;
    return split(&pos, &rot);
  }

  // Joint k's translation from its parent, in the parent's rest-relative world rotation (so it
  // compares directly with the rest offset).
  Vec3 local_t(int k) const {
    const size_t p = static_cast<size_t>(joint_parent_[static_cast<size_t>(k)]);
    const Quat qp = rot[p] * rest_rot[p].conjugate();
    return Vec3(qp.conjugate() * (pos[static_cast<size_t>(k)] - pos[p]));
  }
  Vec3 rest_t(int k) const {
    return Vec3(rest_pos[static_cast<size_t>(k)] -
                rest_pos[static_cast<size_t>(joint_parent_[static_cast<size_t>(k)])]);
  }

  std::vector<Vec3> pos, rest_pos;  // per joint, the last frame() and the rest pose
  std::vector<Quat> rot, rest_rot;

 private:
  Status evaluate(double t, bool rest) {
    for (int i = 0; i <= last_needed_; ++i) {
      const Node& n = nodes_[static_cast<size_t>(i)];
      const Affine local = rest ? to_eigen(n.node->mTransformation) : local_at(n, t);
      world_[static_cast<size_t>(i)] =
          n.parent < 0 ? Affine(convert_ * local) : Affine(world_[static_cast<size_t>(n.parent)] * local);
      if (!finite(world_[static_cast<size_t>(i)])) {
        return ParseError(
            path_ + ": node \"" + std::string(n.node->mName.C_Str()) + "\" has a transform that is not finite" +
            (rest ? std::string(" in its rest pose") : " at " + num(t / timing_.ticks_per_second) + " s"));
      }
    }
    return Status::Ok();
  }

  Status split(std::vector<Vec3>* p, std::vector<Quat>* r) const {
    const int jn = static_cast<int>(joint_nodes_.size());
    for (int k = 0; k < jn; ++k) {
      const Affine& w = world_[static_cast<size_t>(joint_nodes_[static_cast<size_t>(k)])];
      (*p)[static_cast<size_t>(k)] = w.block<3, 1>(0, 3);
      if (!rotation_of(w.block<3, 3>(0, 0), &(*r)[static_cast<size_t>(k)])) {
        return Unsupported(path_ + ": node \"" +
                           nodes_[static_cast<size_t>(joint_nodes_[static_cast<size_t>(k)])].node->mName.C_Str() +
                           "\" has a zero or mirroring (negative) scale, which meo's skeletons cannot hold");
      }
    }
    return Status::Ok();
  }

  const std::vector<Node>& nodes_;
  const std::vector<int>& joint_nodes_;
  const std::vector<int>& joint_parent_;
  const KeySpan span_;
  const Timing timing_;
  const std::string& path_;
  Affine convert_ = Affine::Identity();
  int last_needed_ = 0;
  std::vector<Affine> world_;
};

// The first of two passes over the frames, so nothing but the motion itself is held per frame: which
// joints stay constant and which change their distance from their parent.
Status scan_frames(PoseSampler& s, int frames, std::vector<char>* constant, std::vector<char>* moves) {
  const int jn = static_cast<int>(s.pos.size());
  constant->assign(static_cast<size_t>(jn), 1);
  moves->assign(static_cast<size_t>(jn), 0);
  std::vector<Vec3> pos0;
  std::vector<Quat> rot0;
  for (int f = 0; f < frames; ++f) {
    if (Status st = s.frame(f); !st.ok()) return st;
    if (f == 0) pos0 = s.pos, rot0 = s.rot;
    for (int k = 0; k < jn; ++k) {
      const size_t u = static_cast<size_t>(k);
      if ((*constant)[u] && ((s.pos[u] - pos0[u]).norm() >= 1e-9 || s.rot[u].angularDistance(rot0[u]) >= 1e-9)) {
        (*constant)[u] = 0;
      }
      if (k > 0 && !(*moves)[u]) {
        const Vec3 rest = s.rest_t(k);
        (*moves)[u] = (s.local_t(k) - rest).norm() > 1e-6 + 1e-6 * rest.norm();
      }
    }
  }
  return Status::Ok();
}

bool is_mesh_bone(const aiScene* scene, const aiNode* node) {
  bool mesh_bone = false;
  for (unsigned m = 0; m < scene->mNumMeshes && !mesh_bone; ++m) {
    for (unsigned b = 0; b < scene->mMeshes[m]->mNumBones && !mesh_bone; ++b) {
      mesh_bone = node->mName == scene->mMeshes[m]->mBones[b]->mName;
    }
  }
  return mesh_bone;
}

// A constant Null root with one child joint (Blender's armature object, a group) is folded in:
// marks the folded joints in `dropped` and returns the joint that becomes the root.
int fold_null_roots(const aiScene* scene, const std::vector<Node>& nodes, const std::vector<int>& joint_nodes,
                    const std::vector<int>& joint_parent, const std::vector<char>& constant,
                    std::vector<char>* dropped) {
  const int jn = static_cast<int>(joint_nodes.size());
  dropped->assign(static_cast<size_t>(jn), 0);
  int root = 0;
  for (;;) {
    int child = -1, children = 0;
    for (int k = 0; k < jn; ++k) {
      if (joint_parent[static_cast<size_t>(k)] == root && !(*dropped)[static_cast<size_t>(k)]) child = k, ++children;
    }
    if (children != 1) break;
    const aiNode* rnode = nodes[static_cast<size_t>(joint_nodes[static_cast<size_t>(root)])].node;
    if (!constant[static_cast<size_t>(root)] || is_mesh_bone(scene, rnode) || !is_null_node(rnode)) break;
    (*dropped)[static_cast<size_t>(root)] = 1;
    root = child;
  }
  return root;
}

// The skeleton's joints, depth first from the root (joint_nodes is depth first already); index[k]
// is joint k's place in it, -1 for a joint left out.
std::vector<int> kept_joints(const std::vector<int>& joint_parent, const std::vector<char>& dropped, int root,
                             std::vector<int>* index) {
  const int jn = static_cast<int>(joint_parent.size());
  index->assign(static_cast<size_t>(jn), -1);
  std::vector<int> order;
  for (int k = 0; k < jn; ++k) {
    if (dropped[static_cast<size_t>(k)]) continue;
    if (k != root) {
      int p = joint_parent[static_cast<size_t>(k)];
      if (p < 0 || (*index)[static_cast<size_t>(p)] < 0) continue;  // not under the kept root
    }
    (*index)[static_cast<size_t>(k)] = static_cast<int>(order.size());
    order.push_back(k);
  }
  return order;
}

// The skeleton: unique names, rest offsets, and position channels on the joints whose local
// translation changes (the root always).
Skeleton make_skeleton(const std::vector<Node>& nodes, const std::vector<int>& joint_nodes,
                       const std::vector<int>& joint_parent, const std::vector<int>& order,
                       const std::vector<int>& index, const std::vector<char>& moves, const PoseSampler& s) {
  const int n = static_cast<int>(order.size());
  Skeleton sk;
  std::set<std::string> names;
  for (int i = 0; i < n; ++i) {
    const int k = order[static_cast<size_t>(i)];
    Joint j;
    j.name = nodes[static_cast<size_t>(joint_nodes[static_cast<size_t>(k)])].node->mName.C_Str();
    if (j.name.empty()) j.name = "joint" + std::to_string(i);
    const std::string base = j.name;
    for (int d = 2; names.count(j.name); ++d) j.name = base + "_" + std::to_string(d);
    names.insert(j.name);
    j.parent = i == 0 ? -1 : index[static_cast<size_t>(joint_parent[static_cast<size_t>(k)])];
    j.offset = i == 0 ? s.rest_pos[static_cast<size_t>(k)] : s.rest_t(k);
    if (i == 0 || moves[static_cast<size_t>(k)]) j.channels = {Channel::kXpos, Channel::kYpos, Channel::kZpos};
    j.channels.insert(j.channels.end(), {Channel::kZrot, Channel::kXrot, Channel::kYrot});
    sk.add_joint(std::move(j));
  }
  return sk;
}

// The second pass: each frame's local rotations and the translations of the joints that have them.
Status fill_motion(PoseSampler& s, const std::vector<int>& order, const std::vector<int>& joint_parent,
                   const std::vector<char>& moves, Motion* motion) {
  const int n = static_cast<int>(order.size());
  for (int f = 0; f < motion->frame_count(); ++f) {
    if (Status st = s.frame(f); !st.ok()) return st;
    for (int i = 0; i < n; ++i) {
      const int k = order[static_cast<size_t>(i)];
      // World rotation relative to the rest pose; local = parent's inverse times own.
      const Quat qk = s.rot[static_cast<size_t>(k)] * s.rest_rot[static_cast<size_t>(k)].conjugate();
      Quat local = qk;
      if (i > 0) {
        const size_t p = static_cast<size_t>(joint_parent[static_cast<size_t>(k)]);
        local = (s.rot[p] * s.rest_rot[p].conjugate()).conjugate() * qk;
      }
      motion->rotation(f, i) = local.normalized();
      if (i == 0) {
        motion->set_translation(f, i, s.pos[static_cast<size_t>(k)]);
      } else if (moves[static_cast<size_t>(k)]) {
        motion->set_translation(f, i, s.local_t(k));
      }
    }
  }
  return Status::Ok();
}

Expected<Motion> motion_from_scene(const aiScene* scene, const std::string& path, const MotionReadOptions& options) {
  const Limits lim = limits();
  auto scale = scene_unit_scale(scene, path, options);
  if (!scale.ok()) return scale.status();
  auto axes = axis_matrix(path, scene);
  if (!axes.ok()) return axes.status();

  auto picked = pick_animation(path, scene, options.animation);
  if (!picked.ok()) return picked.status();
  const aiAnimation* anim = scene->mAnimations[*picked];
  const std::string anim_label = "animation \"" + anim_name(anim, *picked) + "\"";
  if (Status st = check_key_count(anim, path, anim_label, lim); !st.ok()) return st;

  auto nodes = scene_nodes(scene, path, lim);
  if (!nodes.ok()) return nodes.status();
  std::vector<char> bone;
  KeySpan span;
  if (Status st = mark_bones(scene, anim, path, anim_label, &*nodes, &bone, &span); !st.ok()) return st;
  auto top = skeleton_top(*nodes, bone, path, anim_label);
  if (!top.ok()) return top.status();
  const std::vector<int> joint_nodes = joint_nodes_below(*nodes, bone, *top);
  auto timing = output_timing(anim, span, joint_nodes.size(), options, lim, path, anim_label);
  if (!timing.ok()) return timing.status();

  const std::vector<int> joint_parent = joint_parents(*nodes, joint_nodes);
  PoseSampler sampler(*nodes, joint_nodes, joint_parent, *axes, *scale, span, *timing, path);
  if (Status st = sampler.rest(); !st.ok()) return st;
  std::vector<char> constant, moves;
  if (Status st = scan_frames(sampler, timing->frames, &constant, &moves); !st.ok()) return st;

  std::vector<char> dropped;
  const int root = fold_null_roots(scene, *nodes, joint_nodes, joint_parent, constant, &dropped);
  std::vector<int> index;
  const std::vector<int> order = kept_joints(joint_parent, dropped, root, &index);
  if (static_cast<int64_t>(order.size()) > lim.joints) {
    return limit_exceeded("joints", path + ": the skeleton's joints", static_cast<double>(order.size()));
  }
  Motion motion(make_skeleton(*nodes, joint_nodes, joint_parent, order, index, moves, sampler), timing->fps,
                timing->frames);
  if (Status st = fill_motion(sampler, order, joint_parent, moves, &motion); !st.ok()) return st;
  motion.set_source_unit_scale(*scale);
  motion.set_source_name(path);
  return motion;
}

}  // namespace
}  // namespace meo::fbx
