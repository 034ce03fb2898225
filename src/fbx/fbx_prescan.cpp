// The FBX pre-scan (meo/fbx/fbx_prescan.hpp; docs/LIMITS.md, "FBX files"): the walkers feed an FbxGraph,
// which then walks the Model tree the way Assimp's converter will, iteratively and within budget.
#include "meo/fbx/fbx_prescan.hpp"

#include <algorithm>
#include <cstdlib>
#include <unordered_map>
#include <utility>

#include "fbx_records.hpp"

namespace meo::fbx {

int64_t max_fbx_nodes(const Limits& lim) { return 16 * lim.joints + 1024; }

std::string fbx_id_text(std::string_view token) {
  if (token.size() >= 2 && token.front() == '"' && token.back() == '"') token = token.substr(1, token.size() - 2);
  const bool digits = !token.empty() && token.size() < 20 &&
                      std::all_of(token.begin(), token.end(), [](char c) { return c >= '0' && c <= '9'; });
  if (!digits) return std::string(token);
  return std::to_string(std::strtoull(std::string(token).c_str(), nullptr, 10));
}

void FbxGraph::add(const FbxRecord& r) {
  if (r.depth == 2 && r.parent == "Objects" && !r.values.empty()) {
    char k = 0;
    if (r.key == "Model") k = 'M';
    if (r.key == "AnimationCurve") k = 'C', last_curve_ = r.values[0];
    if (r.key == "AnimationCurveNode") k = 'N';
    if (r.key == "AnimationLayer") k = 'L';
    if (r.key == "AnimationStack") k = 'S';
    if (k != 0) kind_[r.values[0]] = k;
  } else if (r.depth == 3 && r.parent == "AnimationCurve" && r.key == "KeyTime" && r.first_array > 0) {
    curve_keys_[last_curve_] += static_cast<double>(r.first_array);
  } else if (r.value_steps > 0) {  // a curve's KeyValueFloat (binary) or its "a:" (ASCII)
    curve_keys_[last_curve_] += r.value_steps;
  } else if (r.depth == 2 && r.parent == "Connections" && r.key == "C" && r.values.size() >= 3 && r.values[0] != "PP") {
    // Assimp: "PP" is ignored, "OP" carries a property, any other type links two objects.
    links_.push_back({r.values[1], r.values[2], r.values[0] != "OP"});
  }
}

char FbxGraph::kind(const std::string& id) const {
  auto it = kind_.find(id);
  return it == kind_.end() ? char{0} : it->second;
}

// However the links to the scene's root read (a damaged one may read differently to Assimp's
// tokenizer), a Model is made once per path of object links above it: count those paths for every
// Model, taking a Model with no Model above it as under the root, so a chain linked twice per level
// (2^depth copies) is refused before Assimp makes them. A cycle would never end.
Status FbxGraph::count_model_paths(const std::string& path, const Limits& lim) const {
  const int64_t max_nodes = max_fbx_nodes(lim);
  std::unordered_map<std::string, std::vector<const std::string*>> parents;
  for (const Link& l : links_) {
    if (l.object_link && kind(l.child) == 'M' && kind(l.parent) == 'M') parents[l.child].push_back(&l.parent);
  }
  std::unordered_map<std::string, double> paths;  // finished Models
  std::unordered_map<std::string, bool> open;     // Models on the walk's stack
  double total = 0;
  for (const auto& [id, k] : kind_) {
    if (k != 'M' || paths.count(id)) continue;
    std::vector<std::pair<const std::string*, size_t>> walk{{&id, 0}};
    open[id] = true;
    while (!walk.empty()) {
      auto& [node, next] = walk.back();
      auto it = parents.find(*node);
      if (it != parents.end() && next < it->second.size()) {
        const std::string* p = it->second[next++];
        if (open[*p]) {
          return limit_exceeded("node_depth", path + ": the FBX Model links form a cycle (through Model " + *p + ")",
                                static_cast<double>(lim.node_depth) + 1);
        }
        if (!paths.count(*p)) {
          open[*p] = true;
          walk.push_back({p, 0});
        }
        continue;
      }
      double n = 0;  // a Model with no Model above it is taken as under the root: one path
      if (it != parents.end()) {
        for (const std::string* p : it->second) n += paths[*p];
      }
      if (n == 0) n = 1;
      paths[*node] = std::min(n, 1e18);
      open[*node] = false;
      total += paths[*node];
      walk.pop_back();
      if (total > static_cast<double>(max_nodes)) {
        return limit_exceeded("joints",
                              path +
                                  ": the scene's nodes (FBX Model objects, once per path of links above them) "
                                  "are too many",
                              total);
      }
    }
  }
  return Status::Ok();
}

// The Model tree: Assimp's ConvertNodes visits a Model once per object link to a visited parent,
// so a Model linked twice is made twice, and a cycle forever; this walk stops at the bounds.
Status FbxGraph::walk_model_tree(const std::string& path, const Limits& lim, FbxCensus* census) const {
  std::unordered_map<std::string, std::vector<const std::string*>> children;
  for (const Link& l : links_) {
    if (l.object_link && kind(l.child) == 'M') children[l.parent].push_back(&l.child);
  }
  const int64_t max_nodes = max_fbx_nodes(lim);
  std::vector<std::pair<const std::string*, int64_t>> stack;
  const std::string root = "0";
  stack.push_back({&root, 0});
  while (!stack.empty()) {
    auto [id, depth] = stack.back();
    stack.pop_back();
    census->model_depth = std::max(census->model_depth, depth);
    if (depth > lim.node_depth) {
      return limit_exceeded("node_depth",
                            path + ": the FBX node chain (Model objects linked under the scene's root) is too deep",
                            static_cast<double>(depth));
    }
    if (depth > 0 && ++census->nodes > max_nodes) {
      return limit_exceeded("joints",
                            path + ": the scene's nodes (FBX Model objects, once per link from the root) are too many",
                            static_cast<double>(census->nodes));
    }
    auto it = children.find(*id);
    if (it == children.end()) continue;
    for (const std::string* c : it->second) stack.push_back({c, depth + 1});
    // Every entry waiting will be made too: refuse before a wide fan-out fills memory.
    if (census->nodes + static_cast<int64_t>(stack.size()) > max_nodes) {
      return limit_exceeded("joints",
                            path + ": the scene's nodes (FBX Model objects, once per link from the root) are too many",
                            static_cast<double>(census->nodes + static_cast<int64_t>(stack.size())));
    }
  }
  return Status::Ok();
}

Status FbxGraph::count_curve_keys(const std::string& path, const Limits& lim, FbxCensus* census) const {
  // Keys: each curve's keys once per stack that reaches it (curve -> curve node -> layer -> stack).
  std::unordered_map<std::string, double> stacks_of_layer, uses_of_node, uses_of_curve;
  for (const Link& l : links_) {
    if (kind(l.child) == 'L' && kind(l.parent) == 'S') stacks_of_layer[l.child] += 1;
  }
  for (const Link& l : links_) {
    if (kind(l.child) == 'N' && kind(l.parent) == 'L') uses_of_node[l.child] += stacks_of_layer[l.parent];
  }
  for (const Link& l : links_) {
    if (kind(l.child) == 'C' && kind(l.parent) == 'N') uses_of_curve[l.child] += uses_of_node[l.parent];
  }
  for (const auto& [curve, keys] : curve_keys_) {
    census->keys += keys * std::max(1.0, uses_of_curve[curve]);
  }
  if (census->keys > static_cast<double>(lim.animation_keys)) {
    return limit_exceeded("animation_keys", path + ": the FBX animation curves hold too many keys", census->keys);
  }
  return Status::Ok();
}

Status FbxGraph::finish(const std::string& path, const Limits& lim, FbxCensus* census) const {
  Status st = count_model_paths(path, lim);
  if (st.ok()) st = walk_model_tree(path, lim, census);
  if (st.ok()) st = count_curve_keys(path, lim, census);
  return st;
}

Status prescan_fbx(std::string_view bytes, const std::string& path, const Limits& lim, FbxCensus* census) {
  *census = {};
  FbxGraph graph;
  static constexpr std::string_view kBinary = "Kaydara FBX Binary";
  const bool binary = bytes.substr(0, kBinary.size()) == kBinary;
  Status st =
      binary ? walk_binary_fbx(bytes, path, lim, &graph, census) : walk_ascii_fbx(bytes, path, lim, &graph, census);
  if (!st.ok()) return st;
  return graph.finish(path, lim, census);
}

}  // namespace meo::fbx
