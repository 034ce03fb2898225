// Reading a glTF accessor as doubles, every byte it touches checked first (docs/FORMATS.md,
// "glTF 2.0").
#include <cmath>
#include <cstring>

#include "gltf_internal.hpp"
#include "meo/core/limits.hpp"

namespace meo::gltf {

namespace {

int component_bytes(int type) {
  switch (type) {
    case TINYGLTF_COMPONENT_TYPE_BYTE:
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE:
      return 1;
    case TINYGLTF_COMPONENT_TYPE_SHORT:
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT:
      return 2;
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT:
    case TINYGLTF_COMPONENT_TYPE_FLOAT:
      return 4;
    default:
      return 0;
  }
}

int type_components(int type) {
  switch (type) {
    case TINYGLTF_TYPE_SCALAR:
      return 1;
    case TINYGLTF_TYPE_VEC2:
      return 2;
    case TINYGLTF_TYPE_VEC3:
      return 3;
    case TINYGLTF_TYPE_VEC4:
      return 4;
    case TINYGLTF_TYPE_MAT4:
      return 16;
    default:
      return 0;
  }
}

// One component at p, as a double (normalized integers as the glTF specification maps them).
double component(const unsigned char* p, int type) {
  switch (type) {
    case TINYGLTF_COMPONENT_TYPE_FLOAT: {
      float f;
      std::memcpy(&f, p, 4);
      return f;
    }
    case TINYGLTF_COMPONENT_TYPE_BYTE:
      return std::max(static_cast<signed char>(*p) / 127.0, -1.0);
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE:
      return *p / 255.0;
    case TINYGLTF_COMPONENT_TYPE_SHORT: {
      std::int16_t v;
      std::memcpy(&v, p, 2);
      return std::max(v / 32767.0, -1.0);
    }
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: {
      std::uint16_t v;
      std::memcpy(&v, p, 2);
      return v / 65535.0;
    }
    default: {
      std::uint32_t v;
      std::memcpy(&v, p, 4);
      return v;
    }
  }
}

// Reads `count` elements of `width` bytes from buffer view `view` at `offset`, stride checked.
// `each(i, ptr)` receives a pointer to element i.
template <typename F>
Status read_elements(const tinygltf::Model& m, int view, size_t offset, size_t count, size_t width,
                     const std::string& what, F each) {
  const auto& v = m.bufferViews[static_cast<size_t>(view)];
  const size_t stride = v.byteStride != 0 ? v.byteStride : width;
  if (stride < width)
    return ParseError(what + ": byte stride " + std::to_string(stride) + " is smaller than an element");
  if (count > 0) {
    // offset + stride * (count - 1) + width <= byteLength, without overflow.
    if (offset > v.byteLength || width > v.byteLength - offset ||
        (count - 1) > (v.byteLength - offset - width) / stride) {
      return ParseError(what + ": " + std::to_string(count) + " elements from byte " + std::to_string(offset) +
                        " run past the end of buffer view " + std::to_string(view) + " (" +
                        std::to_string(v.byteLength) + " bytes)");
    }
  }
  const unsigned char* base = m.buffers[static_cast<size_t>(v.buffer)].data.data() + v.byteOffset + offset;
  for (size_t i = 0; i < count; ++i) each(i, base + i * stride);
  return Status::Ok();
}

}  // namespace

Expected<std::vector<double>> read_accessor(const tinygltf::Model& m, int index, int components, bool allow_normalized,
                                            std::int64_t max_count, const std::string& what_in) {
  const std::string what = what_in + " (accessor " + std::to_string(index) + ")";
  if (index < 0 || static_cast<size_t>(index) >= m.accessors.size()) {
    return ParseError(what_in + ": accessor " + std::to_string(index) + " does not exist");
  }
  const auto& a = m.accessors[static_cast<size_t>(index)];
  if (type_components(a.type) != components) {
    return ParseError(what + ": expected " + std::to_string(components) + " components per element, the accessor has " +
                      std::to_string(type_components(a.type)));
  }
  const int cb = component_bytes(a.componentType);
  if (cb == 0) return ParseError(what + ": unknown component type " + std::to_string(a.componentType));
  if (a.componentType != TINYGLTF_COMPONENT_TYPE_FLOAT &&
      (!allow_normalized || !a.normalized || a.componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT)) {
    return ParseError(what + ": expected float components" +
                      std::string(allow_normalized ? " (or normalized integers)" : ""));
  }
  if (a.count > static_cast<size_t>(max_count)) {
    return OutOfRange(what + ": declares " + std::to_string(a.count) + " elements, more than the " +
                      std::to_string(max_count) + " allowed (the frames limit, docs/LIMITS.md)");
  }
  const size_t n = a.count, k = static_cast<size_t>(components), width = k * static_cast<size_t>(cb);
  std::vector<double> out(n * k, 0.0);
  if (a.bufferView != -1) {
    const Status s =
        read_elements(m, a.bufferView, a.byteOffset, n, width, what, [&](size_t i, const unsigned char* p) {
          for (size_t c = 0; c < k; ++c) out[i * k + c] = component(p + c * static_cast<size_t>(cb), a.componentType);
        });
    if (!s.ok()) return s;
  }
  if (a.sparse.isSparse) {
    const auto& sp = a.sparse;
    if (sp.count < 0 || static_cast<size_t>(sp.count) > n)
      return ParseError(what + ": sparse count " + std::to_string(sp.count) + " is out of range");
    const int ib = component_bytes(sp.indices.componentType);
    if (ib == 0 || sp.indices.componentType == TINYGLTF_COMPONENT_TYPE_BYTE ||
        sp.indices.componentType == TINYGLTF_COMPONENT_TYPE_SHORT ||
        sp.indices.componentType == TINYGLTF_COMPONENT_TYPE_FLOAT) {
      return ParseError(what + ": sparse indices must be unsigned integers");
    }
    const auto valid_view = [&](int v) { return v >= 0 && static_cast<size_t>(v) < m.bufferViews.size(); };
    if (!valid_view(sp.indices.bufferView) || !valid_view(sp.values.bufferView)) {
      return ParseError(what + ": a sparse buffer view does not exist");
    }
    std::vector<size_t> idx(static_cast<size_t>(sp.count));
    Status s = read_elements(m, sp.indices.bufferView, static_cast<size_t>(sp.indices.byteOffset), idx.size(),
                             static_cast<size_t>(ib), what + " sparse indices", [&](size_t i, const unsigned char* p) {
                               idx[i] = static_cast<size_t>(
                                   component(p, sp.indices.componentType) *
                                       (sp.indices.componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE    ? 255.0
                                        : sp.indices.componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT ? 65535.0
                                                                                                             : 1.0) +
                                   0.5);
                             });
    if (!s.ok()) return s;
    for (size_t i : idx)
      if (i >= n)
        return ParseError(what + ": sparse index " + std::to_string(i) + " is past the accessor's " +
                          std::to_string(n) + " elements");
    s = read_elements(m, sp.values.bufferView, static_cast<size_t>(sp.values.byteOffset), idx.size(), width,
                      what + " sparse values", [&](size_t i, const unsigned char* p) {
                        for (size_t c = 0; c < k; ++c)
                          out[idx[i] * k + c] = component(p + c * static_cast<size_t>(cb), a.componentType);
                      });
    if (!s.ok()) return s;
  }
  for (size_t i = 0; i < out.size(); ++i) {
    if (!std::isfinite(out[i])) {
      return ParseError(what + ": element " + std::to_string(i / k) + " is not a finite number");
    }
  }
  return out;
}

}  // namespace meo::gltf
