// A meo Motion as glTF 2.0 (include/meo/core/gltf/gltf_writer.hpp; docs/FORMATS.md,
// "glTF 2.0").
#include "meo/core/gltf/gltf_writer.hpp"

#include <cmath>
#include <cstring>
#include <sstream>

#include "gltf_internal.hpp"
#include "gltf_template.hpp"
#include "meo/core/io/file_output.hpp"

namespace meo {

namespace {

const char* channel_word(Channel c) {
  static const char* kWords[] = {"Xposition", "Yposition", "Zposition", "Xrotation", "Yrotation", "Zrotation"};
  return kWords[static_cast<int>(c)];
}

// Appends float data to buffer 0 as a new buffer view and accessor; returns the accessor index.
int add_accessor(tinygltf::Model* m, const std::vector<float>& data, int type, int components, bool min_max) {
  auto& buf = m->buffers[0].data;
  while (buf.size() % 4 != 0) buf.push_back(0);
  tinygltf::BufferView view;
  view.buffer = 0;
  view.byteOffset = buf.size();
  view.byteLength = data.size() * sizeof(float);
  buf.resize(buf.size() + view.byteLength);
  if (!data.empty()) std::memcpy(buf.data() + view.byteOffset, data.data(), view.byteLength);
  m->bufferViews.push_back(view);
  tinygltf::Accessor a;
  a.bufferView = static_cast<int>(m->bufferViews.size() - 1);
  a.componentType = TINYGLTF_COMPONENT_TYPE_FLOAT;
  a.count = data.size() / static_cast<size_t>(components);
  a.type = type;
  if (min_max) {
    a.minValues.assign(static_cast<size_t>(components), 0.0);
    a.maxValues.assign(static_cast<size_t>(components), 0.0);
    for (size_t i = 0; i < data.size(); ++i) {
      const size_t c = i % static_cast<size_t>(components);
      const double v = data[i];
      if (i < static_cast<size_t>(components) || v < a.minValues[c]) a.minValues[c] = v;
      if (i < static_cast<size_t>(components) || v > a.maxValues[c]) a.maxValues[c] = v;
    }
  }
  m->accessors.push_back(a);
  return static_cast<int>(m->accessors.size() - 1);
}

struct Unfold {  // the template's scene transform above the skeleton root (inverse applied)
  Vec3 pos = Vec3::Zero();
  Quat rot = Quat::Identity();
  double scl = 1.0;
};

// The animation of `motion` on nodes `node_of[j]`, replacing the model's animations, key f at
// `start` + f / fps. Local values are unfolded with `above` for the root and divided by
// `parent_scale[j]` for translations.
Status add_animation(const Motion& motion, const std::vector<int>& node_of, const Unfold& above,
                     const std::vector<double>& parent_scale, double start, tinygltf::Model* m) {
  const Skeleton& sk = motion.skeleton();
  const int frames = motion.frame_count(), joints = motion.joint_count();
  std::vector<float> times(static_cast<size_t>(frames));
  for (int f = 0; f < frames; ++f) times[static_cast<size_t>(f)] = static_cast<float>(start + f / motion.fps());
  m->animations.clear();
  tinygltf::Animation anim;
  anim.name = motion.source_name().empty() ? "meo" : "meo motion";
  const int input = add_accessor(m, times, TINYGLTF_TYPE_SCALAR, 1, true);
  const auto add_channel = [&](int node, const char* path, const std::vector<float>& values, int type) {
    tinygltf::AnimationSampler s;
    s.input = input;
    s.output = add_accessor(m, values, type, type == TINYGLTF_TYPE_VEC4 ? 4 : 3, false);
    s.interpolation = "LINEAR";
    anim.samplers.push_back(s);
    tinygltf::AnimationChannel c;
    c.sampler = static_cast<int>(anim.samplers.size() - 1);
    c.target_node = node;
    c.target_path = path;
    anim.channels.push_back(c);
  };
  const Quat unrot = above.rot.conjugate();
  for (int j = 0; j < joints; ++j) {
    const Joint& joint = sk.joint(j);
    if (sk.translation_slot(j) >= 0) {
      std::vector<float> v;
      v.reserve(static_cast<size_t>(frames) * 3);
      for (int f = 0; f < frames; ++f) {
        Vec3 t = motion.translation(f, j);
        t = j == 0 ? Vec3(unrot * (t - above.pos) / above.scl) : Vec3(t / parent_scale[static_cast<size_t>(j)]);
        if (!t.allFinite()) {
          return InvalidArgument("frame " + std::to_string(f) + ", joint " + joint.name +
                                 ": a translation that is not finite");
        }
        for (int c = 0; c < 3; ++c) v.push_back(static_cast<float>(t[c]));
      }
      add_channel(node_of[static_cast<size_t>(j)], "translation", v, TINYGLTF_TYPE_VEC3);
    }
    if (joint.end_site) continue;
    std::vector<float> v;
    v.reserve(static_cast<size_t>(frames) * 4);
    Quat prev = Quat::Identity();
    for (int f = 0; f < frames; ++f) {
      Quat q = motion.rotation(f, j);
      if (j == 0) q = unrot * q;
      if (!q.coeffs().allFinite() || q.norm() < 1e-9) {
        return InvalidArgument("frame " + std::to_string(f) + ", joint " + joint.name +
                               ": a rotation that is not finite");
      }
      q.normalize();
      if (f > 0 && q.dot(prev) < 0) q.coeffs() = -q.coeffs();  // the short way between keys
      prev = q;
      v.push_back(static_cast<float>(q.x()));
      v.push_back(static_cast<float>(q.y()));
      v.push_back(static_cast<float>(q.z()));
      v.push_back(static_cast<float>(q.w()));
    }
    add_channel(node_of[static_cast<size_t>(j)], "rotation", v, TINYGLTF_TYPE_VEC4);
  }
  m->animations.push_back(std::move(anim));
  return Status::Ok();
}

tinygltf::Value meo_extras(const Joint& j) {
  tinygltf::Value::Object meo;
  std::string words;
  for (Channel c : j.channels) words += (words.empty() ? "" : " ") + std::string(channel_word(c));
  meo["channels"] = tinygltf::Value(words);
  if (j.end_site) meo["end_site"] = tinygltf::Value(true);
  tinygltf::Value::Object outer;
  outer["meo"] = tinygltf::Value(meo);
  return tinygltf::Value(outer);
}

Expected<tinygltf::Model> fresh_model(const Motion& motion) {
  tinygltf::Model m;
  m.asset.version = "2.0";
  m.asset.generator = "meo";
  tinygltf::Value::Object meo;
  meo["source_unit_scale"] = tinygltf::Value(motion.source_unit_scale());
  tinygltf::Value::Object outer;
  outer["meo"] = tinygltf::Value(meo);
  m.asset.extras = tinygltf::Value(outer);
  m.buffers.emplace_back();
  const Skeleton& sk = motion.skeleton();
  const int joints = sk.joint_count();
  std::vector<Vec3> world(static_cast<size_t>(joints));
  tinygltf::Skin skin;
  skin.name = "meo skeleton";
  for (int j = 0; j < joints; ++j) {
    const Joint& joint = sk.joint(j);
    if (!joint.offset.allFinite()) return InvalidArgument("joint " + joint.name + ": an offset that is not finite");
    tinygltf::Node n;
    n.name = joint.name;
    n.translation = {joint.offset.x(), joint.offset.y(), joint.offset.z()};
    n.extras = meo_extras(joint);
    m.nodes.push_back(n);
    if (joint.parent >= 0) m.nodes[static_cast<size_t>(joint.parent)].children.push_back(j);
    world[static_cast<size_t>(j)] =
        joint.offset + (joint.parent >= 0 ? world[static_cast<size_t>(joint.parent)] : Vec3::Zero());
    skin.joints.push_back(j);
  }
  // Inverse bind matrices: the rest pose has identity rotations, so each is a translation.
  std::vector<float> ibm;
  for (int j = 0; j < joints; ++j) {
    for (int c = 0; c < 16; ++c) {
      float v = (c % 5 == 0) ? 1.0f : 0.0f;
      if (c >= 12 && c < 15) v = static_cast<float>(-world[static_cast<size_t>(j)][c - 12]);
      ibm.push_back(v);
    }
  }
  skin.inverseBindMatrices = add_accessor(&m, ibm, TINYGLTF_TYPE_MAT4, 16, false);
  skin.skeleton = 0;
  m.skins.push_back(skin);
  tinygltf::Scene scene;
  scene.name = "meo";
  scene.nodes = {0};
  m.scenes.push_back(scene);
  m.defaultScene = 0;
  return m;
}

// The template's node of each joint, by name.
Status template_nodes(const tinygltf::Model& m, const Skeleton& sk, const std::string& path,
                      std::vector<int>* node_of) {
  for (int j = 0; j < sk.joint_count(); ++j) {
    const std::string& name = sk.joint(j).name;
    int found = -1;
    for (size_t n = 0; n < m.nodes.size() && found < 0; ++n)
      if (m.nodes[n].name == name) found = static_cast<int>(n);
    if (found < 0) {
      return InvalidArgument(path + ": the template has no node named '" + name + "' (the motion's joint " +
                             std::to_string(j) + ")");
    }
    (*node_of)[static_cast<size_t>(j)] = found;
  }
  return Status::Ok();
}

}  // namespace

Expected<std::string> write_gltf_bytes(const Motion& motion, const GltfWriteOptions& options) {
  if (motion.frame_count() < 1 || motion.joint_count() < 1) {
    return InvalidArgument("a glTF animation needs at least one frame and one joint");
  }
  if (!(motion.fps() > 0) || !std::isfinite(motion.fps()))
    return InvalidArgument("the motion's frame rate is not positive");
  tinygltf::Model m;
  const int joints = motion.joint_count();
  std::vector<int> node_of(static_cast<size_t>(joints));
  std::vector<double> parent_scale(static_cast<size_t>(joints), 1.0);
  Unfold above;
  double start = 0;
  if (options.template_path.empty()) {
    auto fresh = fresh_model(motion);
    if (!fresh) return fresh.status();
    m = std::move(fresh).value();
    for (int j = 0; j < joints; ++j) node_of[static_cast<size_t>(j)] = j;
  } else {
    auto loaded = gltf::load_model_file(options.template_path);
    if (!loaded) return loaded.status();
    m = std::move(loaded).value();
    // The template's time base is kept and its old animation removed with all it alone used
    // (gltf_template.hpp).
    auto first = gltf::first_key_time(m, options.template_path);
    if (!first) return first.status();
    start = *first;
    gltf::drop_animations(&m);
    const std::vector<int> parent = gltf::node_parents(m);
    if (Status s = template_nodes(m, motion.skeleton(), options.template_path, &node_of); !s.ok()) return s;
    // Scales and the scene transform above the root, as the reader folded them in.
    std::vector<double> uscale(m.nodes.size(), 1.0);
    for (size_t n = 0; n < m.nodes.size(); ++n) {
      auto r = gltf::node_rest(m, static_cast<int>(n), options.template_path);
      if (!r) return r.status();
      uscale[n] = r->s.x();
    }
    std::vector<int> chain;
    for (int n = parent[static_cast<size_t>(node_of[0])]; n >= 0; n = parent[static_cast<size_t>(n)])
      chain.push_back(n);
    for (auto it = chain.rbegin(); it != chain.rend(); ++it) {
      auto r = gltf::node_rest(m, *it, options.template_path);
      if (!r) return r.status();
      above.pos = above.pos + above.scl * (above.rot * r->t);
      above.rot = (above.rot * r->r).normalized();
      above.scl *= uscale[static_cast<size_t>(*it)];
    }
    for (int j = 1; j < joints; ++j) {
      double s = above.scl;
      for (int n = parent[static_cast<size_t>(node_of[static_cast<size_t>(j)])]; n >= 0;
           n = parent[static_cast<size_t>(n)]) {
        if (n == parent[static_cast<size_t>(node_of[0])]) break;
        s *= uscale[static_cast<size_t>(n)];
      }
      parent_scale[static_cast<size_t>(j)] = s;
    }
    if (m.buffers.empty()) m.buffers.emplace_back();
    for (auto& b : m.buffers) b.uri.clear();  // buffer 0 in the GLB chunk, the others embedded
  }
  const Status s = add_animation(motion, node_of, above, parent_scale, start, &m);
  if (!s.ok()) return s;
  std::ostringstream out;
  tinygltf::TinyGLTF writer;
  bool ok = false;
  try {
    ok = writer.WriteGltfSceneToStream(&m, out, !options.binary, options.binary);
  } catch (const std::exception& e) {
    return IoError(std::string("glTF serialisation failed: ") + e.what());
  }
  if (!ok) return IoError("glTF serialisation failed");
  return out.str();
}

Status write_gltf_file(const Motion& motion, const std::string& path, const GltfWriteOptions& options) {
  auto bytes = write_gltf_bytes(motion, options);
  if (!bytes) return Status(bytes.status().code(), path + ": " + bytes.status().message());
  return write_file_atomic(path, *bytes);
}

}  // namespace meo
