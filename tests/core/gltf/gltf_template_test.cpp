// glTF writing through a template (include/meo/core/gltf/gltf_writer.hpp, src/core/gltf/
// gltf_template.hpp): the template's time base is kept (keys starting at 1/60 s, as Blender
// exports them), its old animation is replaced, not kept beside the new one, and no accessor,
// buffer view or buffer byte only the old animation used is left; meshes and skins stay.
#include <gtest/gtest.h>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>

#include "manifest.hpp"
#include "meo/core/bvh/bvh_reader.hpp"
#include "meo/core/fk.hpp"
#include "meo/core/gltf/gltf_reader.hpp"
#include "meo/core/gltf/gltf_writer.hpp"

namespace meo {
namespace {

using nlohmann::json;

const char* kB64 = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";

std::string b64_decode(const std::string& s) {
  std::string out;
  unsigned v = 0;
  int bits = 0;
  for (char c : s) {
    const char* p = std::strchr(kB64, c);
    if (c == '=' || p == nullptr || c == 0) break;
    v = (v << 6) | static_cast<unsigned>(p - kB64);
    bits += 6;
    if (bits >= 8) {
      bits -= 8;
      out.push_back(static_cast<char>((v >> bits) & 0xff));
    }
  }
  return out;
}

std::string b64_encode(const std::string& raw) {
  std::string enc;
  for (size_t i = 0; i < raw.size(); i += 3) {
    unsigned v = static_cast<unsigned>(static_cast<unsigned char>(raw[i])) << 16;
    if (i + 1 < raw.size()) v |= static_cast<unsigned>(static_cast<unsigned char>(raw[i + 1])) << 8;
    if (i + 2 < raw.size()) v |= static_cast<unsigned char>(raw[i + 2]);
    enc += kB64[(v >> 18) & 63];
    enc += kB64[(v >> 12) & 63];
    enc += i + 1 < raw.size() ? kB64[(v >> 6) & 63] : '=';
    enc += i + 2 < raw.size() ? kB64[v & 63] : '=';
  }
  return enc;
}

const std::string kUriPrefix = "data:application/octet-stream;base64,";

std::string buffer_bytes(const json& j, size_t b) {
  const std::string uri = j["buffers"][b]["uri"];
  return b64_decode(uri.substr(uri.find(',') + 1));
}

// The JSON of a .gltf or the JSON chunk of a .glb.
json file_json(const std::string& path, std::string* bin = nullptr) {
  std::ifstream in(path, std::ios::binary);
  std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (bytes.compare(0, 4, "glTF") != 0) return json::parse(bytes);
  std::uint32_t len = 0;
  std::memcpy(&len, bytes.data() + 12, 4);
  if (bin != nullptr && bytes.size() > 20 + len + 8) *bin = bytes.substr(20 + len + 8);
  return json::parse(bytes.substr(20, len));
}

// Every accessor named by an animation sampler, a skin or a mesh; every view by an accessor.
void expect_nothing_orphaned(const json& o) {
  std::set<int> acc, views, buffers;
  for (const auto& a : o["animations"])
    for (const auto& s : a["samplers"]) {
      acc.insert(s["input"].get<int>());
      acc.insert(s["output"].get<int>());
    }
  for (const auto& s : o["skins"])
    if (s.contains("inverseBindMatrices")) acc.insert(s["inverseBindMatrices"].get<int>());
  if (o.contains("meshes"))
    for (const auto& m : o["meshes"])
      for (const auto& p : m["primitives"])
        for (const auto& kv : p["attributes"].items()) acc.insert(kv.value().get<int>());
  EXPECT_EQ(acc.size(), o["accessors"].size()) << "an accessor nothing uses";
  for (const auto& a : o["accessors"]) views.insert(a["bufferView"].get<int>());
  EXPECT_EQ(views.size(), o["bufferViews"].size()) << "a buffer view nothing uses";
  size_t used = 0;
  for (const auto& v : o["bufferViews"]) {
    buffers.insert(v["buffer"].get<int>());
    used += v["byteLength"].get<size_t>();
  }
  EXPECT_EQ(buffers.size(), o["buffers"].size()) << "a buffer nothing uses";
  size_t total = 0;
  for (const auto& b : o["buffers"]) total += b["byteLength"].get<size_t>();
  EXPECT_LE(total, used + 4 * o["bufferViews"].size()) << "buffer bytes no view covers";
}

TEST(GltfTemplate, KeepsTheTimeBaseAndDropsTheOldAnimation) {
  auto read = read_bvh_file(test::mocap_file("bandai-eval/dataset-1_walk_normal_001.bvh"));
  ASSERT_TRUE(read.ok()) << read.status().message();
  const Motion& m = *read;
  auto text = write_gltf_bytes(m);
  ASSERT_TRUE(text.ok()) << text.status().message();
  json j = json::parse(*text);
  // Keys start at 1/60 s, as Blender exports frame 1 of a 60 fps scene: shift the time accessor.
  const float t0 = 1.0f / 60.0f;
  const int input = j["animations"][0]["samplers"][0]["input"];
  const json& acc = j["accessors"][input];
  const json& view = j["bufferViews"][acc["bufferView"].get<int>()];
  std::string raw = buffer_bytes(j, 0);
  const size_t off = view.value("byteOffset", 0u) + acc.value("byteOffset", 0u);
  for (int f = 0; f < acc["count"].get<int>(); ++f) {
    float t = 0;
    std::memcpy(&t, raw.data() + off + 4 * static_cast<size_t>(f), 4);
    t += t0;
    std::memcpy(&raw[off + 4 * static_cast<size_t>(f)], &t, 4);
  }
  j["buffers"][0]["uri"] = kUriPrefix + b64_encode(raw);
  j["accessors"][input]["min"] = {t0};
  j["accessors"][input]["max"] = {acc["max"][0].get<double>() + t0};
  // A mesh in a second buffer, which must survive.
  const float tri[9] = {0, 0, 0, 0.1f, 0, 0, 0, 0.1f, 0};
  const std::string mesh_raw(reinterpret_cast<const char*>(tri), sizeof(tri));
  j["buffers"].push_back({{"byteLength", mesh_raw.size()}, {"uri", kUriPrefix + b64_encode(mesh_raw)}});
  j["bufferViews"].push_back({{"buffer", 1}, {"byteOffset", 0}, {"byteLength", mesh_raw.size()}});
  j["accessors"].push_back({{"bufferView", j["bufferViews"].size() - 1},
                            {"componentType", 5126},
                            {"count", 3},
                            {"type", "VEC3"},
                            {"min", {0, 0, 0}},
                            {"max", {0.1, 0.1, 0}}});
  j["meshes"] = {{{"name", "body"}, {"primitives", {{{"attributes", {{"POSITION", j["accessors"].size() - 1}}}}}}}};
  j["nodes"].push_back({{"name", "body"}, {"mesh", 0}, {"skin", 0}});
  j["scenes"][0]["nodes"].push_back(j["nodes"].size() - 1);
  const auto dir = std::filesystem::temp_directory_path() / ("meo_gltf_template_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const std::string tpl = (dir / "blender_like.gltf").string();
  std::ofstream(tpl) << j.dump();
  const size_t template_accessors = j["accessors"].size();

  auto templ = read_gltf_file(tpl);
  ASSERT_TRUE(templ.ok()) << templ.status().message();
  ASSERT_EQ(templ->frame_count(), m.frame_count());
  for (const char* ext : {".gltf", ".glb"}) {
    SCOPED_TRACE(ext);
    GltfWriteOptions w;
    w.template_path = tpl;
    w.binary = std::string(ext) == ".glb";
    const std::string out = (dir / (std::string("out") + ext)).string();
    ASSERT_TRUE(write_gltf_file(*templ, out, w).ok());
    const json o = file_json(out);
    ASSERT_EQ(o["animations"].size(), 1u);
    // The first key is the template's, to the float.
    const json& in0 = o["accessors"][o["animations"][0]["samplers"][0]["input"].get<int>()];
    EXPECT_EQ(static_cast<float>(in0["min"][0].get<double>()), t0);
    // The same channels as before: as many accessors as the template had, none orphaned.
    EXPECT_EQ(o["accessors"].size(), template_accessors);
    expect_nothing_orphaned(o);
    ASSERT_EQ(o["meshes"].size(), 1u);
    EXPECT_EQ(o["meshes"][0]["name"], "body");
    // It reads back as the motion written, frame 0 at the template's first key.
    auto back = read_gltf_file(out);
    ASSERT_TRUE(back.ok()) << back.status().message();
    ASSERT_EQ(back->frame_count(), templ->frame_count());
    double err = 0;
    WorldPose a, b;
    for (int f = 0; f < back->frame_count(); ++f) {
      compute_world_pose(*templ, f, &a);
      compute_world_pose(*back, f, &b);
      for (size_t k = 0; k < a.positions.size(); ++k) err = std::max(err, (a.positions[k] - b.positions[k]).norm());
    }
    EXPECT_LT(err, 1e-4) << "metres";
    // Written again through its own output as the template: the same size (nothing piles up).
    GltfWriteOptions again = w;
    again.template_path = out;
    const std::string out2 = (dir / (std::string("again") + ext)).string();
    ASSERT_TRUE(write_gltf_file(*back, out2, again).ok());
    EXPECT_EQ(std::filesystem::file_size(out2), std::filesystem::file_size(out));
  }
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace meo
