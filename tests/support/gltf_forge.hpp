// A small glTF writer for tests and fuzzers: nodes, accessors and animation channels assembled as JSON
// with one embedded buffer, so that a hostile file (docs/LIMITS.md) is generated in code, never committed.
#pragma once

#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace meo::testing {

class GltfForge {
 public:
  GltfForge();

  // A node; `parent` (-1: a scene root) must already exist. Returns its index.
  int add_node(const std::string& name, int parent = -1);
  nlohmann::json& node(int i) { return doc_["nodes"][static_cast<size_t>(i)]; }

  // An accessor over float values appended to the buffer ("SCALAR", "VEC3", "VEC4"); returns its index.
  int add_accessor(const std::vector<float>& values, const std::string& type);
  // An accessor of `count` elements whose buffer view is shared with accessor `like` (no new bytes).
  int alias_accessor(int like, int64_t count);

  // A sampler of animation 0 and a channel through it ("translation", "rotation", "scale").
  int add_sampler(int input, int output, const std::string& interpolation = "LINEAR");
  void add_channel(int sampler, int node, const std::string& path);

  // A skin over `joints`.
  void add_skin(const std::vector<int>& joints);

  nlohmann::json& json() { return doc_; }
  // The glTF text, its buffer as a base64 data: URI.
  std::string text() const;
  // The glTF text with the buffer named by `uri` instead (an external .bin the caller writes).
  std::string text_with_buffer_uri(const std::string& uri) const;
  const std::vector<uint8_t>& buffer() const { return bytes_; }

 private:
  nlohmann::json doc_;
  std::vector<uint8_t> bytes_;
};

// Times 0, 1/fps, 2/fps, ... (`keys` of them).
std::vector<float> key_times(int keys, double fps);

}  // namespace meo::testing
