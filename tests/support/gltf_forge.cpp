#include "gltf_forge.hpp"

#include <algorithm>
#include <cstring>

namespace meo::testing {
namespace {

std::string base64(const std::vector<uint8_t>& in) {
  static const char* k = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((in.size() + 2) / 3 * 4);
  for (size_t i = 0; i < in.size(); i += 3) {
    uint32_t v = static_cast<uint32_t>(in[i]) << 16;
    if (i + 1 < in.size()) v |= static_cast<uint32_t>(in[i + 1]) << 8;
    if (i + 2 < in.size()) v |= in[i + 2];
    out += k[(v >> 18) & 63];
    out += k[(v >> 12) & 63];
    out += i + 1 < in.size() ? k[(v >> 6) & 63] : '=';
    out += i + 2 < in.size() ? k[v & 63] : '=';
  }
  return out;
}

int width(const std::string& type) { return type == "SCALAR" ? 1 : type == "VEC3" ? 3 : type == "VEC4" ? 4 : 16; }

}  // namespace

GltfForge::GltfForge() {
  doc_ = {{"asset", {{"version", "2.0"}}},
          {"scene", 0},
          {"scenes", nlohmann::json::array({nlohmann::json{{"nodes", nlohmann::json::array()}}})},
          {"nodes", nlohmann::json::array()},
          {"accessors", nlohmann::json::array()},
          {"bufferViews", nlohmann::json::array()},
          {"buffers", nlohmann::json::array()}};
}

int GltfForge::add_node(const std::string& name, int parent) {
  const int i = static_cast<int>(doc_["nodes"].size());
  doc_["nodes"].push_back({{"name", name}});
  if (parent < 0) {
    doc_["scenes"][0]["nodes"].push_back(i);
  } else {
    nlohmann::json& p = node(parent);
    if (!p.contains("children")) p["children"] = nlohmann::json::array();
    p["children"].push_back(i);
  }
  return i;
}

int GltfForge::add_accessor(const std::vector<float>& values, const std::string& type) {
  const size_t offset = bytes_.size();
  bytes_.resize(offset + values.size() * 4);
  if (!values.empty()) std::memcpy(bytes_.data() + offset, values.data(), values.size() * 4);
  const int view = static_cast<int>(doc_["bufferViews"].size());
  doc_["bufferViews"].push_back({{"buffer", 0}, {"byteOffset", offset}, {"byteLength", values.size() * 4}});
  const int i = static_cast<int>(doc_["accessors"].size());
  nlohmann::json a = {{"bufferView", view},
                      {"componentType", 5126},
                      {"count", values.size() / static_cast<size_t>(width(type))},
                      {"type", type}};
  if (type == "SCALAR" && !values.empty()) {
    float lo = values[0], hi = values[0];
    for (float v : values) lo = std::min(lo, v), hi = std::max(hi, v);
    a["min"] = {lo};
    a["max"] = {hi};
  }
  doc_["accessors"].push_back(a);
  return i;
}

int GltfForge::alias_accessor(int like, int64_t count) {
  nlohmann::json a = doc_["accessors"][static_cast<size_t>(like)];
  a["count"] = count;
  const int i = static_cast<int>(doc_["accessors"].size());
  doc_["accessors"].push_back(a);
  return i;
}

int GltfForge::add_sampler(int input, int output, const std::string& interpolation) {
  if (!doc_.contains("animations")) {
    doc_["animations"] = nlohmann::json::array(
        {{{"name", "take"}, {"samplers", nlohmann::json::array()}, {"channels", nlohmann::json::array()}}});
  }
  nlohmann::json& s = doc_["animations"][0]["samplers"];
  s.push_back({{"input", input}, {"output", output}, {"interpolation", interpolation}});
  return static_cast<int>(s.size()) - 1;
}

void GltfForge::add_channel(int sampler, int node, const std::string& path) {
  doc_["animations"][0]["channels"].push_back({{"sampler", sampler}, {"target", {{"node", node}, {"path", path}}}});
}

void GltfForge::add_skin(const std::vector<int>& joints) {
  if (!doc_.contains("skins")) doc_["skins"] = nlohmann::json::array();
  doc_["skins"].push_back({{"joints", joints}});
}

std::string GltfForge::text_with_buffer_uri(const std::string& uri) const {
  nlohmann::json d = doc_;
  d["buffers"] = nlohmann::json::array({{{"byteLength", bytes_.size()}, {"uri", uri}}});
  if (bytes_.empty()) d["buffers"] = nlohmann::json::array(), d["bufferViews"] = nlohmann::json::array();
  return d.dump();
}

std::string GltfForge::text() const {
  return text_with_buffer_uri("data:application/octet-stream;base64," + base64(bytes_));
}

std::vector<float> key_times(int keys, double fps) {
  std::vector<float> t(static_cast<size_t>(keys));
  for (int i = 0; i < keys; ++i) t[static_cast<size_t>(i)] = static_cast<float>(i / fps);
  return t;
}

}  // namespace meo::testing
