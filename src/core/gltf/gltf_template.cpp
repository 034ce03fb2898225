// A template model made ready for the writer's new animation (gltf_template.hpp).
#include "gltf_template.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <map>
#include <utility>
#include <vector>

namespace meo::gltf {

Expected<double> first_key_time(const tinygltf::Model& model, const std::string& name) {
  if (model.animations.empty()) return 0.0;
  double first = std::numeric_limits<double>::infinity();
  const auto& anim = model.animations[0];
  for (size_t s = 0; s < anim.samplers.size(); ++s) {
    auto times = read_accessor(model, anim.samplers[s].input, 1, false, std::numeric_limits<std::int32_t>::max(),
                               name + ": animation 0 sampler " + std::to_string(s) + " input");
    if (!times) return times.status();
    if (!times->empty()) first = std::min(first, *std::min_element(times->begin(), times->end()));
  }
  return std::isfinite(first) ? first : 0.0;
}

namespace {

constexpr const char* kDraco = "KHR_draco_mesh_compression";

void keep_accessor(int a, std::vector<char>* keep) {
  if (a >= 0 && static_cast<size_t>(a) < keep->size()) (*keep)[static_cast<size_t>(a)] = 1;
}

// The buffer view a primitive's KHR_draco_mesh_compression extension names, or -1.
int draco_view(const tinygltf::Primitive& p) {
  auto it = p.extensions.find(kDraco);
  if (it == p.extensions.end() || !it->second.IsObject() || !it->second.Has("bufferView")) return -1;
  const auto& v = it->second.Get("bufferView");
  return v.IsInt() ? v.Get<int>() : -1;
}

void set_draco_view(tinygltf::Primitive* p, int view) {
  auto it = p->extensions.find(kDraco);
  tinygltf::Value::Object o = it->second.Get<tinygltf::Value::Object>();
  o["bufferView"] = tinygltf::Value(view);
  it->second = tinygltf::Value(o);
}

// Old index -> new index (-1 dropped) for the kept flags.
std::vector<int> renumber(const std::vector<char>& keep) {
  std::vector<int> out(keep.size(), -1);
  int next = 0;
  for (size_t i = 0; i < keep.size(); ++i)
    if (keep[i]) out[i] = next++;
  return out;
}

template <typename T>
void erase_dropped(std::vector<T>* v, const std::vector<char>& keep) {
  std::vector<T> out;
  for (size_t i = 0; i < v->size(); ++i)
    if (keep[i]) out.push_back(std::move((*v)[i]));
  *v = std::move(out);
}

int remap(int i, const std::vector<int>& to) {
  return i >= 0 && static_cast<size_t>(i) < to.size() ? to[static_cast<size_t>(i)] : i;
}

// Compacts each buffer to the byte ranges the kept views cover; shifts the views.
void compact_buffers(tinygltf::Model* m) {
  for (size_t b = 0; b < m->buffers.size(); ++b) {
    std::vector<std::pair<size_t, size_t>> ranges;  // [start, end), start aligned down to 4
    for (const auto& v : m->bufferViews) {
      if (v.buffer != static_cast<int>(b)) continue;
      ranges.emplace_back(v.byteOffset & ~size_t{3}, v.byteOffset + v.byteLength);
    }
    std::sort(ranges.begin(), ranges.end());
    std::vector<std::pair<size_t, size_t>> merged;
    for (const auto& r : ranges) {
      if (!merged.empty() && r.first <= merged.back().second) {
        merged.back().second = std::max(merged.back().second, r.second);
      } else {
        merged.push_back(r);
      }
    }
    std::vector<unsigned char>& data = m->buffers[b].data;
    std::vector<unsigned char> out;
    std::map<size_t, std::pair<size_t, size_t>> moved;  // old start -> (old end, new start)
    for (const auto& r : merged) {
      while (out.size() % 4 != 0) out.push_back(0);
      moved[r.first] = {r.second, out.size()};
      const size_t end = std::min(r.second, data.size());
      if (end > r.first)
        out.insert(out.end(), data.begin() + static_cast<long>(r.first), data.begin() + static_cast<long>(end));
    }
    for (auto& v : m->bufferViews) {
      if (v.buffer != static_cast<int>(b)) continue;
      auto it = std::prev(moved.upper_bound(v.byteOffset));
      v.byteOffset = it->second.second + (v.byteOffset - it->first);
    }
    data = std::move(out);
  }
}

// The accessors to keep once the animations are gone: those no animation sampler named, and any
// that something else names too (it was not the animation's alone).
std::vector<char> accessors_kept(const tinygltf::Model& m) {
  std::vector<char> animated(m.accessors.size(), 0), keep_acc(m.accessors.size(), 0);
  for (const auto& anim : m.animations) {
    for (const auto& s : anim.samplers) {
      keep_accessor(s.input, &animated);
      keep_accessor(s.output, &animated);
    }
  }
  for (size_t a = 0; a < keep_acc.size(); ++a) keep_acc[a] = animated[a] ? 0 : 1;
  for (const auto& mesh : m.meshes) {
    for (const auto& p : mesh.primitives) {
      for (const auto& kv : p.attributes) keep_accessor(kv.second, &keep_acc);
      keep_accessor(p.indices, &keep_acc);
      for (const auto& target : p.targets)
        for (const auto& kv : target) keep_accessor(kv.second, &keep_acc);
    }
  }
  for (const auto& skin : m.skins) keep_accessor(skin.inverseBindMatrices, &keep_acc);
  return keep_acc;
}

// The buffer views to keep: those of kept accessors, images and Draco primitives; also a view no
// dropped accessor named (unreferenced in the template already), or one with its own extensions
// (EXT_meshopt_compression points at other buffers): left as the template had it.
std::vector<char> views_kept(const tinygltf::Model& m, const std::vector<char>& keep_acc) {
  std::vector<char> keep_view(m.bufferViews.size(), 0);
  const auto keep_v = [&](int v) {
    if (v >= 0 && static_cast<size_t>(v) < keep_view.size()) keep_view[static_cast<size_t>(v)] = 1;
  };
  for (size_t a = 0; a < m.accessors.size(); ++a) {
    if (!keep_acc[a]) continue;
    const auto& acc = m.accessors[a];
    keep_v(acc.bufferView);
    if (acc.sparse.isSparse) {
      keep_v(acc.sparse.indices.bufferView);
      keep_v(acc.sparse.values.bufferView);
    }
  }
  for (const auto& img : m.images) keep_v(img.bufferView);
  for (const auto& mesh : m.meshes)
    for (const auto& p : mesh.primitives) keep_v(draco_view(p));
  std::vector<char> dropped_names(m.bufferViews.size(), 0);
  const auto dropped_view = [&](int v) {
    if (v >= 0 && static_cast<size_t>(v) < dropped_names.size()) dropped_names[static_cast<size_t>(v)] = 1;
  };
  for (size_t a = 0; a < m.accessors.size(); ++a) {
    if (keep_acc[a]) continue;
    const auto& acc = m.accessors[a];
    dropped_view(acc.bufferView);
    if (acc.sparse.isSparse) {
      dropped_view(acc.sparse.indices.bufferView);
      dropped_view(acc.sparse.values.bufferView);
    }
  }
  for (size_t v = 0; v < m.bufferViews.size(); ++v)
    if (!dropped_names[v] || !m.bufferViews[v].extensions.empty()) keep_v(static_cast<int>(v));
  return keep_view;
}

// Every accessor and buffer view index of the model in the renumbered lists.
void renumber_references(const std::vector<int>& acc_to, const std::vector<int>& view_to, tinygltf::Model* m) {
  for (auto& acc : m->accessors) {
    acc.bufferView = remap(acc.bufferView, view_to);
    if (acc.sparse.isSparse) {
      acc.sparse.indices.bufferView = remap(acc.sparse.indices.bufferView, view_to);
      acc.sparse.values.bufferView = remap(acc.sparse.values.bufferView, view_to);
    }
  }
  for (auto& img : m->images) img.bufferView = remap(img.bufferView, view_to);
  for (auto& mesh : m->meshes) {
    for (auto& p : mesh.primitives) {
      for (auto& kv : p.attributes) kv.second = remap(kv.second, acc_to);
      p.indices = remap(p.indices, acc_to);
      for (auto& target : p.targets)
        for (auto& kv : target) kv.second = remap(kv.second, acc_to);
      const int dv = draco_view(p);
      if (dv >= 0) set_draco_view(&p, remap(dv, view_to));
    }
  }
  for (auto& skin : m->skins) skin.inverseBindMatrices = remap(skin.inverseBindMatrices, acc_to);
}

// Buffers left empty (a glTF buffer needs at least one byte), except buffer 0.
void drop_empty_buffers(tinygltf::Model* m) {
  std::vector<char> keep_buf(m->buffers.size(), 0);
  if (!keep_buf.empty()) keep_buf[0] = 1;
  for (const auto& v : m->bufferViews)
    if (v.buffer >= 0 && static_cast<size_t>(v.buffer) < keep_buf.size()) keep_buf[static_cast<size_t>(v.buffer)] = 1;
  const std::vector<int> buf_to = renumber(keep_buf);
  erase_dropped(&m->buffers, keep_buf);
  for (auto& v : m->bufferViews) v.buffer = remap(v.buffer, buf_to);
}

}  // namespace

void drop_animations(tinygltf::Model* m) {
  const std::vector<char> keep_acc = accessors_kept(*m);
  m->animations.clear();
  const std::vector<char> keep_view = views_kept(*m, keep_acc);
  const std::vector<int> acc_to = renumber(keep_acc), view_to = renumber(keep_view);
  erase_dropped(&m->accessors, keep_acc);
  erase_dropped(&m->bufferViews, keep_view);
  renumber_references(acc_to, view_to, m);
  compact_buffers(m);
  drop_empty_buffers(m);
}

}  // namespace meo::gltf
