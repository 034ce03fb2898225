// glTF 2.0 skeleton and animation into a meo Motion (include/meo/core/gltf/gltf_reader.hpp;
// docs/FORMATS.md, "glTF 2.0").
#include "meo/core/gltf/gltf_reader.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <set>

#include "gltf_internal.hpp"
#include "meo/core/bvh/bvh_layout.hpp"
#include "meo/core/limits.hpp"

namespace meo {

namespace {

using gltf::Channel;
using gltf::Path;

std::string object_name(const std::string& name, const char* kind, size_t i) {
  return name.empty() ? std::string(kind) + " " + std::to_string(i) : name;
}

// An animation or skin by name or zero-based index.
Expected<int> choose(const std::string& sel, const std::vector<std::string>& names, const std::string& kind,
                     const std::string& file) {
  if (sel.empty()) return 0;
  for (size_t i = 0; i < names.size(); ++i)
    if (names[i] == sel) return static_cast<int>(i);
  bool digits = !sel.empty() && sel.size() < 9 &&
                std::all_of(sel.begin(), sel.end(), [](char c) { return c >= '0' && c <= '9'; });
  if (digits) {
    const int i = std::stoi(sel);
    if (static_cast<size_t>(i) < names.size()) return i;
  }
  std::string list;
  for (size_t i = 0; i < names.size(); ++i) list += (i ? ", " : "") + std::to_string(i) + " '" + names[i] + "'";
  return InvalidArgument(file + ": no " + kind + " '" + sel + "'; the file has " +
                         (names.empty() ? std::string("none") : list));
}

bool parse_channel(const std::string& word, Channel* unused, meo::Channel* out) {
  (void)unused;
  static const std::map<std::string, meo::Channel> kNames = {
      {"Xposition", meo::Channel::kXpos}, {"Yposition", meo::Channel::kYpos}, {"Zposition", meo::Channel::kZpos},
      {"Xrotation", meo::Channel::kXrot}, {"Yrotation", meo::Channel::kYrot}, {"Zrotation", meo::Channel::kZrot}};
  const auto it = kNames.find(word);
  if (it == kNames.end()) return false;
  *out = it->second;
  return true;
}

// meo's channel layout kept in a node's extras by the writer ({"meo": {"channels": "...",
// "end_site": true}}); false when absent or malformed.
bool extras_layout(const tinygltf::Node& n, std::vector<meo::Channel>* channels, bool* end_site) {
  if (!n.extras.IsObject() || !n.extras.Has("meo")) return false;
  const tinygltf::Value& e = n.extras.Get("meo");
  if (!e.IsObject()) return false;
  *end_site = e.Has("end_site") && e.Get("end_site").IsBool() && e.Get("end_site").Get<bool>();
  channels->clear();
  if (!e.Has("channels") || !e.Get("channels").IsString()) return *end_site;
  const std::string text = e.Get("channels").Get<std::string>();
  size_t pos = 0;
  while (pos < text.size()) {
    size_t end = text.find(' ', pos);
    if (end == std::string::npos) end = text.size();
    if (end > pos) {
      meo::Channel c;
      if (!parse_channel(text.substr(pos, end - pos), nullptr, &c)) return false;
      // A channel listed twice is no layout BVH can hold (include/meo/core/bvh/bvh_layout.hpp).
      if (std::find(channels->begin(), channels->end(), c) != channels->end()) return false;
      channels->push_back(c);
    }
    pos = end + 1;
  }
  return channels->size() <= 6 && !(*end_site && !channels->empty());
}

// The deepest node that is `nodes`' common ancestor (or one of them), -1 when they have none. Linear in
// the nodes walked: each node is climbed through once, remembering where its climb met the first
// node's chain of ancestors (a tall chain of nodes above many animated ones is no quadratic walk).
int common_ancestor(const std::vector<int>& nodes, const std::vector<int>& parent) {
  if (nodes.empty()) return -1;
  std::vector<int> join(parent.size(), -1);  // for a node climbed through: its chain position
  std::vector<int> chain;
  for (int n = nodes[0]; n >= 0; n = parent[static_cast<size_t>(n)]) {
    join[static_cast<size_t>(n)] = static_cast<int>(chain.size());
    chain.push_back(n);
  }
  int best = 0;  // index into chain: everything below it is ruled out
  std::vector<int> path;
  for (size_t k = 1; k < nodes.size(); ++k) {
    path.clear();
    int n = nodes[k];
    while (n >= 0 && join[static_cast<size_t>(n)] < 0) {
      path.push_back(n);
      n = parent[static_cast<size_t>(n)];
    }
    if (n < 0) return -1;  // reached a scene root off the chain
    const int at = join[static_cast<size_t>(n)];
    for (int p : path) join[static_cast<size_t>(p)] = at;
    best = std::max(best, at);
  }
  return chain[static_cast<size_t>(best)];
}

// Every rest offset and translation finite and within bvh_value metres (docs/LIMITS.md).
Status check_lengths(const Motion& motion, const std::string& file) {
  const double max = limits().bvh_value;
  const Skeleton& sk = motion.skeleton();
  const auto check = [&](const Vec3& v, int j, const std::string& what) {
    const double m = v.cwiseAbs().maxCoeff();
    if (std::isfinite(m) && m <= max) return Status::Ok();
    if (!std::isfinite(m)) {
      return ParseError(file + ": joint '" + sk.joint(j).name + "': " + what + " is not finite (a scale or " +
                        "translation too large to compute with)");
    }
    return limit_exceeded("bvh_value", file + ": joint '" + sk.joint(j).name + "': " + what + " in metres", m);
  };
  for (int j = 0; j < sk.joint_count(); ++j) {
    if (Status s = check(sk.joint(j).offset, j, "the rest offset"); !s.ok()) return s;
  }
  for (int j : sk.translating_joints()) {
    for (int f = 0; f < motion.frame_count(); ++f) {
      if (Status s = check(motion.translation(f, j), j, "the translation at frame " + std::to_string(f)); !s.ok())
        return s;
    }
  }
  return Status::Ok();
}

struct Xform {  // a rigid transform with uniform scale
  Vec3 pos = Vec3::Zero();
  Quat rot = Quat::Identity();
  double scl = 1.0;
};

// The animation and the skin read (-1: none), with the names of the file's skins for messages.
struct Chosen {
  int anim = -1, skin = -1;
  std::vector<std::string> skin_names;
};

Expected<Chosen> choose_animation_and_skin(const tinygltf::Model& m, const GltfReadOptions& o,
                                           const std::string& file) {
  std::vector<std::string> anim_names;
  Chosen c;
  for (size_t i = 0; i < m.animations.size(); ++i)
    anim_names.push_back(object_name(m.animations[i].name, "animation", i));
  for (size_t i = 0; i < m.skins.size(); ++i) c.skin_names.push_back(object_name(m.skins[i].name, "skin", i));
  if (!m.animations.empty() || !o.animation.empty()) {
    auto a = choose(o.animation, anim_names, "animation", file);
    if (!a) return a.status();
    c.anim = *a;
  }
  if (!m.skins.empty() || !o.skin.empty()) {
    auto s = choose(o.skin, c.skin_names, "skin", file);
    if (!s) return s.status();
    c.skin = *s;
  }
  return c;
}

// A skin's skeleton: its joints, under the common root of its topmost joints, and the nodes between
// them. Marks them in `in`; returns the root.
Expected<int> skin_skeleton(const tinygltf::Model& m, const std::vector<int>& parent, const Chosen& chosen,
                            const std::string& file, std::vector<char>* in) {
  const auto& joints = m.skins[static_cast<size_t>(chosen.skin)].joints;
  for (int j : joints) (*in)[static_cast<size_t>(j)] = 1;
  std::vector<int> tops;
  for (int j : joints) {
    const int p = parent[static_cast<size_t>(j)];
    if ((p < 0 || !(*in)[static_cast<size_t>(p)]) && std::find(tops.begin(), tops.end(), j) == tops.end())
      tops.push_back(j);
  }
  const int root = common_ancestor(tops, parent);
  if (root < 0) {
    return Unsupported(file + ": " + chosen.skin_names[static_cast<size_t>(chosen.skin)] +
                       "'s joints have no common root node (meo's skeletons have one root)");
  }
  for (int t : tops)
    for (int n = t; n != root; n = parent[static_cast<size_t>(n)]) (*in)[static_cast<size_t>(n)] = 1;
  (*in)[static_cast<size_t>(root)] = 1;
  return root;
}

// Without a skin: the common root of the animated nodes (else the first scene node) and every node
// below it. Marks them in `in`; returns the root.
Expected<int> animated_skeleton(const tinygltf::Model& m, const std::vector<int>& parent,
                                const std::vector<Channel>& channels, const Limits& lim, const std::string& file,
                                std::vector<char>* in) {
  std::vector<int> animated;
  std::vector<char> seen(m.nodes.size(), 0);
  for (const auto& c : channels)
    if (!seen[static_cast<size_t>(c.node)]) seen[static_cast<size_t>(c.node)] = 1, animated.push_back(c.node);
  if (animated.empty()) {
    int first = 0;
    if (!m.scenes.empty()) {
      const auto& sc = m.scenes[static_cast<size_t>(
          m.defaultScene >= 0 && static_cast<size_t>(m.defaultScene) < m.scenes.size() ? m.defaultScene : 0)];
      if (!sc.nodes.empty()) first = sc.nodes[0];
    }
    animated.push_back(first);
  }
  const int root = common_ancestor(animated, parent);
  if (root < 0)
    return Unsupported(file + ": the animated nodes have no common root node (meo's skeletons have one root)");
  std::vector<int> stack = {root};
  size_t count = 0;
  while (!stack.empty()) {
    const int n = stack.back();
    stack.pop_back();
    (*in)[static_cast<size_t>(n)] = 1;
    if (static_cast<std::int64_t>(++count) > lim.joints) {
      return limit_exceeded("joints", file + ": the skeleton's joint count", static_cast<double>(count));
    }
    for (int c : m.nodes[static_cast<size_t>(n)].children) stack.push_back(c);
  }
  return root;
}

// The skeleton's nodes in depth-first order from the root, children in file order.
Expected<std::vector<int>> depth_first(const tinygltf::Model& m, int root, const std::vector<char>& in,
                                       const Limits& lim, const std::string& file) {
  std::vector<int> order;
  std::vector<int> stack = {root};
  while (!stack.empty()) {
    const int n = stack.back();
    stack.pop_back();
    order.push_back(n);
    const auto& ch = m.nodes[static_cast<size_t>(n)].children;
    for (auto it = ch.rbegin(); it != ch.rend(); ++it)
      if (in[static_cast<size_t>(*it)]) stack.push_back(*it);
  }
  if (static_cast<std::int64_t>(order.size()) > lim.joints) {
    return limit_exceeded("joints", file + ": the skeleton's joint count", static_cast<double>(order.size()));
  }
  return order;
}

// Per node (read for the skeleton's nodes and those above its root): the rest transform, the
// translation and rotation channels, and the uniform scale.
struct NodeData {
  std::vector<gltf::Trs> rest;
  std::vector<const Channel*> tchan, rchan;
  std::vector<double> uscale;
  std::vector<char> relevant;
};

// A constant scale is a rest scale; a changing one cannot be held by a skeleton of offsets.
Status check_constant_scale(const tinygltf::Model& m, const Channel& c, size_t n, const std::string& file) {
  for (size_t i = 0; i < c.values.size(); i += 3) {
    if (std::abs(c.values[i] - c.values[0]) > 1e-6 * std::abs(c.values[0]) ||
        std::abs(c.values[i + 1] - c.values[1]) > 1e-6 * std::abs(c.values[1]) ||
        std::abs(c.values[i + 2] - c.values[2]) > 1e-6 * std::abs(c.values[2])) {
      return Unsupported(file + ": node " + std::to_string(n) + " (" + m.nodes[n].name +
                         ") has an animated scale, which meo's skeletons (rigid bones) cannot hold");
    }
  }
  return Status::Ok();
}

// Rest transforms, channels per node, scale checks.
Expected<NodeData> node_data(const tinygltf::Model& m, const std::vector<Channel>& channels,
                             const std::vector<int>& order, const std::vector<int>& ancestors,
                             const std::string& file) {
  const size_t N = m.nodes.size();
  NodeData d;
  d.rest.resize(N);
  d.tchan.assign(N, nullptr);
  d.rchan.assign(N, nullptr);
  d.uscale.assign(N, 1.0);
  d.relevant.assign(N, 0);
  for (int n : order) d.relevant[static_cast<size_t>(n)] = 1;
  for (int n : ancestors) d.relevant[static_cast<size_t>(n)] = 1;
  for (size_t n = 0; n < N; ++n) {
    if (!d.relevant[n]) continue;
    auto r = gltf::node_rest(m, static_cast<int>(n), file);
    if (!r) return r.status();
    d.rest[n] = *r;
  }
  for (const auto& c : channels) {
    const size_t n = static_cast<size_t>(c.node);
    if (!d.relevant[n]) continue;
    if (c.path == Path::kTranslation) d.tchan[n] = &c;
    if (c.path == Path::kRotation) d.rchan[n] = &c;
    if (c.path == Path::kScale) {
      if (Status st = check_constant_scale(m, c, n, file); !st.ok()) return st;
      d.rest[n].s = Vec3(c.values[0], c.values[1], c.values[2]);
    }
  }
  for (size_t n = 0; n < N; ++n) {
    if (!d.relevant[n]) continue;
    const Vec3& s = d.rest[n].s;
    if (!(s.minCoeff() > 0) || s.maxCoeff() - s.minCoeff() > 1e-5 * s.maxCoeff()) {
      return Unsupported(file + ": node " + std::to_string(n) + " (" + m.nodes[n].name + ") has the scale " +
                         std::to_string(s.x()) + " " + std::to_string(s.y()) + " " + std::to_string(s.z()) +
                         "; meo reads uniform positive scales only");
    }
    d.uscale[n] = s.x();
  }
  return d;
}

// The frame rate of the densest channel's keys (their median step), 30 when it has none in range.
double detected_fps(const Channel* densest, const Limits& lim) {
  double fps = 30.0;
  if (densest && densest->times.size() >= 2) {
    std::vector<double> d;
    for (size_t i = 1; i < densest->times.size(); ++i) d.push_back(densest->times[i] - densest->times[i - 1]);
    std::nth_element(d.begin(), d.begin() + static_cast<long>(d.size() / 2), d.end());
    const double step = d[d.size() / 2];
    double detected = 1.0 / step;
    if (std::abs(detected - std::round(detected)) < 0.01) detected = std::round(detected);
    if (detected >= lim.min_fps && detected <= lim.max_fps) fps = detected;
  }
  return fps;
}

// The time range of the skeleton's keys, the frame rate (options.sample_fps, else detected) and the
// frame count.
struct Timing {
  double start = 0, fps = 30;
  int frames = 0;
};

Expected<Timing> timing_of(const std::vector<Channel>& channels, const NodeData& d, const GltfReadOptions& o,
                           size_t joints, const Limits& lim, const std::string& file) {
  double start = 0, end = 0;
  const Channel* densest = nullptr;
  bool any = false;
  for (const auto& c : channels) {
    if (!d.relevant[static_cast<size_t>(c.node)] || c.path == Path::kScale) continue;
    start = any ? std::min(start, c.times.front()) : c.times.front();
    end = any ? std::max(end, c.times.back()) : c.times.back();
    any = true;
    if (!densest || c.times.size() > densest->times.size()) densest = &c;
  }
  double fps = o.sample_fps;
  if (fps > 0) {
    const Status s = check_fps(fps, file + ": the sample rate");
    if (!s.ok()) return s;
  } else {
    fps = detected_fps(densest, lim);
  }
  const double span = (end - start) * fps;
  if (!(span < static_cast<double>(lim.frames))) {
    return limit_exceeded(
        "frames",
        file + ": the animation (" + std::to_string(end - start) + " s at " + std::to_string(fps) + " fps) frame count",
        span + 1);
  }
  const double whole = std::round(span);
  const int frames = static_cast<int>(std::abs(span - whole) < 1e-3 ? whole : std::ceil(span)) + 1;
  {
    const Status s = check_motion_size(frames, static_cast<double>(joints), file);
    if (!s.ok()) return s;
  }
  Timing t;
  t.start = start;
  t.fps = fps;
  t.frames = frames;
  return t;
}

// Node n's transform at time t: its channels' samples over its rest transform.
gltf::Trs trs_at(const NodeData& d, size_t n, double t) {
  gltf::Trs v = d.rest[n];
  double buf[4];
  if (d.tchan[n]) gltf::sample(*d.tchan[n], t, buf), v.t = Vec3(buf[0], buf[1], buf[2]);
  if (d.rchan[n]) gltf::sample(*d.rchan[n], t, buf), v.r = Quat(buf[3], buf[0], buf[1], buf[2]);
  return v;
}

Xform compose(Xform a, const gltf::Trs& v, double scl) {
  a.pos = a.pos + a.scl * (a.rot * v.t);
  a.rot = (a.rot * v.r).normalized();
  a.scl *= scl;
  return a;
}

// The scene transform above the root at time t (folded into the root). The nodes above the root,
// top first, with each run of unanimated ones folded into one constant transform, so that a deep
// still hierarchy costs nothing per frame; the animated ones left are bounded with the frames
// (frame_joints, docs/LIMITS.md).
class AboveRoot {
 public:
  AboveRoot(const std::vector<int>& ancestors, const NodeData& d) : d_(d) {
    for (auto it = ancestors.rbegin(); it != ancestors.rend(); ++it) {
      const size_t n = static_cast<size_t>(*it);
      if (d.tchan[n] || d.rchan[n]) {
        steps_.push_back({*it, Xform()});
        continue;
      }
      if (steps_.empty() || steps_.back().node >= 0) steps_.push_back({-1, Xform()});
      steps_.back().fixed = compose(steps_.back().fixed, d.rest[n], d.uscale[n]);
    }
  }
  size_t steps() const { return steps_.size(); }
  Xform at(double t) const {
    Xform a;
    for (const Step& step : steps_) {
      if (step.node < 0) {
        const gltf::Trs v{step.fixed.pos, step.fixed.rot, Vec3::Constant(step.fixed.scl)};
        a = compose(a, v, step.fixed.scl);
      } else {
        const size_t n = static_cast<size_t>(step.node);
        a = compose(a, trs_at(d_, n, t), d_.uscale[n]);
      }
    }
    return a;
  }

 private:
  struct Step {
    int node;  // -1: the constant `fixed`
    Xform fixed;
  };
  const NodeData& d_;
  std::vector<Step> steps_;
};

// A joint's channel layout: the writer's (node extras) when there, else rotations (none on an end
// site); position channels where the joint translates, rotations where it is no end site.
std::vector<meo::Channel> joint_layout(const tinygltf::Node& node, bool is_root, bool has_children, bool translated,
                                       bool rotated, bool* end_site_out) {
  bool end_site = false;
  std::vector<meo::Channel> layout;
  if (!extras_layout(node, &layout, &end_site)) {
    end_site = !has_children && !translated && !rotated && !is_root;
    layout.clear();
    if (!end_site) layout = {meo::Channel::kZrot, meo::Channel::kXrot, meo::Channel::kYrot};
  }
  if (end_site && (translated || rotated || has_children || is_root))
    end_site = false, layout = {meo::Channel::kZrot, meo::Channel::kXrot, meo::Channel::kYrot};
  const bool needs_position = is_root || translated;
  const bool has_position =
      std::any_of(layout.begin(), layout.end(), [](meo::Channel c) { return c <= meo::Channel::kZpos; });
  if (needs_position && !has_position) {
    layout.insert(layout.begin(), {meo::Channel::kXpos, meo::Channel::kYpos, meo::Channel::kZpos});
  }
  if (!end_site &&
      !std::any_of(layout.begin(), layout.end(), [](meo::Channel c) { return c >= meo::Channel::kXrot; })) {
    layout.insert(layout.end(), {meo::Channel::kZrot, meo::Channel::kXrot, meo::Channel::kYrot});
  }
  *end_site_out = end_site;
  return layout;
}

// The skeleton: BVH-safe unique names, offsets in metres with the scales above each joint
// (parent_scale, the cumulative scale above each joint, is kept for the frames), layouts.
Skeleton make_skeleton(const tinygltf::Model& m, const std::vector<int>& order, const std::vector<int>& parent,
                       const std::vector<char>& in, const NodeData& d, const Xform& rest_above,
                       std::vector<double>* parent_scale) {
  std::vector<int> meo_index(m.nodes.size(), -1);
  parent_scale->assign(order.size(), 1.0);
  Skeleton sk;
  std::set<std::string> used;
  for (size_t k = 0; k < order.size(); ++k) {
    const size_t n = static_cast<size_t>(order[k]);
    const tinygltf::Node& node = m.nodes[n];
    Joint j;
    // glTF names are free text; a BVH name holds no line break, brace or control character.
    const std::string base = node.name.empty() ? "node_" + std::to_string(n) : bvh_safe_name(node.name);
    j.name = base;
    for (int suffix = 2; used.count(j.name); ++suffix) j.name = base + "_" + std::to_string(suffix);
    used.insert(j.name);
    j.parent = k == 0 ? -1 : meo_index[static_cast<size_t>(parent[n])];
    (*parent_scale)[k] =
        k == 0 ? rest_above.scl
               : (*parent_scale)[static_cast<size_t>(j.parent)] * d.uscale[static_cast<size_t>(parent[n])];
    j.offset = k == 0 ? Vec3(rest_above.pos + rest_above.scl * (rest_above.rot * d.rest[n].t))
                      : Vec3((*parent_scale)[k] * d.rest[n].t);
    const bool has_children =
        std::any_of(node.children.begin(), node.children.end(), [&](int c) { return in[static_cast<size_t>(c)] != 0; });
    bool end_site = false;
    j.channels = joint_layout(node, k == 0, has_children, d.tchan[n] != nullptr, d.rchan[n] != nullptr, &end_site);
    j.end_site = end_site;
    meo_index[n] = sk.add_joint(std::move(j));
  }
  return sk;
}

// Every frame's pose: the root with the transform above it, the other joints' rotations and the
// translations of those that have position channels.
void fill_frames(const std::vector<int>& order, const NodeData& d, const AboveRoot& above,
                 const std::vector<double>& parent_scale, const Timing& timing, Motion* motion) {
  const Skeleton& s = motion->skeleton();
  for (int f = 0; f < timing.frames; ++f) {
    const double t = timing.start + f / timing.fps;
    const Xform a = above.at(t);
    for (size_t k = 0; k < order.size(); ++k) {
      const size_t n = static_cast<size_t>(order[k]);
      const int j = static_cast<int>(k);
      const gltf::Trs v = trs_at(d, n, t);
      if (k == 0) {
        motion->rotation(f, 0) = (a.rot * v.r).normalized();
        motion->set_root_translation(f, a.pos + a.scl * (a.rot * v.t));
        continue;
      }
      if (!s.joint(j).end_site) motion->rotation(f, j) = v.r;
      if (s.translation_slot(j) >= 0) motion->set_translation(f, j, parent_scale[k] * v.t);
    }
  }
}

// The source's metres per unit that meo's writer kept in the asset extras, else 1.
double source_unit_scale(const tinygltf::Model& m, const Limits& lim) {
  double unit = 1.0;
  if (m.asset.extras.IsObject() && m.asset.extras.Has("meo")) {
    const tinygltf::Value& e = m.asset.extras.Get("meo");
    if (e.IsObject() && e.Has("source_unit_scale") && e.Get("source_unit_scale").IsNumber()) {
      const double u = e.Get("source_unit_scale").GetNumberAsDouble();
      if (u >= lim.min_unit_scale && u <= lim.max_unit_scale) unit = u;
    }
  }
  return unit;
}

Expected<Motion> build_motion(const tinygltf::Model& m, const GltfReadOptions& o, const std::string& file) {
  const std::vector<int> parent = gltf::node_parents(m);
  const Limits lim = limits();
  auto chosen = choose_animation_and_skin(m, o, file);
  if (!chosen) return chosen.status();
  std::vector<Channel> channels;
  if (chosen->anim >= 0) {
    auto c = gltf::read_channels(m, chosen->anim, file);
    if (!c) return c.status();
    channels = std::move(c).value();
  }
  if (m.nodes.empty()) return ParseError(file + ": the file has no nodes, so no skeleton");

  // The skeleton's nodes and its root.
  std::vector<char> in(m.nodes.size(), 0);
  auto root = chosen->skin >= 0 ? skin_skeleton(m, parent, *chosen, file, &in)
                                : animated_skeleton(m, parent, channels, lim, file, &in);
  if (!root) return root.status();
  auto order = depth_first(m, *root, in, lim, file);
  if (!order) return order.status();
  std::vector<int> ancestors;  // the root's parent first, up to the scene root
  for (int n = parent[static_cast<size_t>(*root)]; n >= 0; n = parent[static_cast<size_t>(n)]) ancestors.push_back(n);
  auto d = node_data(m, channels, *order, ancestors, file);
  if (!d) return d.status();
  auto timing = timing_of(channels, *d, o, order->size(), lim, file);
  if (!timing) return timing.status();

  const AboveRoot above(ancestors, *d);
  const double per_frame = static_cast<double>(above.steps() + order->size());
  if (per_frame * timing->frames > static_cast<double>(lim.frame_joints)) {
    return limit_exceeded("frame_joints",
                          file + ": the animated nodes above the skeleton and its joints, times its frames",
                          per_frame * timing->frames);
  }
  std::vector<double> parent_scale;
  Motion motion(make_skeleton(m, *order, parent, in, *d, above.at(timing->start), &parent_scale), timing->fps,
                timing->frames);
  fill_frames(*order, *d, above, parent_scale, *timing, &motion);
  // Lengths no pose has (1e308, or a scale of 1e300 above the root) are refused here, as the BVH
  // reader refuses them, instead of reaching an edit, a report or a written file.
  if (Status st = check_lengths(motion, file); !st.ok()) return st;
  motion.set_source_unit_scale(source_unit_scale(m, lim));
  motion.set_source_name(file);
  return motion;
}

}  // namespace

Expected<Motion> read_gltf_memory(std::string_view bytes, const GltfReadOptions& options, const std::string& name,
                                  const std::string& base_dir) {
  auto model = gltf::load_model(bytes, name, base_dir);
  if (!model) return model.status();
  return build_motion(*model, options, name);
}

Expected<Motion> read_gltf_file(const std::string& path, const GltfReadOptions& options) {
  auto model = gltf::load_model_file(path);
  if (!model) return model.status();
  return build_motion(*model, options, path);
}

Expected<GltfContents> list_gltf_contents(const std::string& path) {
  auto model = gltf::load_model_file(path);
  if (!model) return model.status();
  GltfContents c;
  for (size_t i = 0; i < model->animations.size(); ++i)
    c.animations.push_back(object_name(model->animations[i].name, "animation", i));
  for (size_t i = 0; i < model->skins.size(); ++i) c.skins.push_back(object_name(model->skins[i].name, "skin", i));
  return c;
}

}  // namespace meo
