// Writes the hostile glTF and FBX inputs of the second hardening round (docs/LIMITS.md, "Hostile files,
// rerun") into a folder, generated here in code so that no hostile binary is committed. The CLI test
// tests/tools/hostile_cli_test.py runs `meo` on each and checks the exit status, the message, the
// peak RSS, the time and that no output file is left.
// Usage: hostile_files DIR
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "../core/io/fbx_test_files.hpp"
#include "gltf_forge.hpp"

namespace {

using meo::testing::GltfForge;
using meo::testing::key_times;

std::filesystem::path g_dir;

void write(const std::string& name, const std::string& bytes) {
  std::ofstream out(g_dir / name, std::ios::binary);
  out << bytes;
  if (!out) std::fprintf(stderr, "hostile_files: cannot write %s\n", (g_dir / name).c_str());
}

GltfForge two_joints() {
  GltfForge g;
  const int root = g.add_node("hips");
  g.add_node("spine", root);
  g.node(root)["translation"] = {0.0, 1.0, 0.0};
  g.node(1)["translation"] = {0.0, 0.2, 0.0};
  const int times = g.add_accessor(key_times(3, 30), "SCALAR");
  const int rots = g.add_accessor({0, 0, 0, 1, 0, 0.1f, 0, 0.995f, 0, 0.2f, 0, 0.98f}, "VEC4");
  g.add_channel(g.add_sampler(times, rots), root, "rotation");
  return g;
}

// Defect 1: a rotation channel listed three times in extras.meo.channels.
void repeated_channels() {
  GltfForge g = two_joints();
  g.node(0)["extras"] = {{"meo", {{"channels", "Xrotation Xrotation Xrotation Yrotation Yrotation Yrotation"}}}};
  write("d01_repeated_channels.gltf", g.text());
}

// Defect 2: 20,000 levels of arrays in extras.
void deep_json() {
  GltfForge g = two_joints();
  std::string text = g.text();
  text.insert(text.rfind('}'), ",\"extras\":" + std::string(20000, '[') + std::string(20000, ']'));
  write("d02_deep_json.gltf", text);
}

// Defect 3: 20,000 channels sharing one 100,000-key sampler (about 1.5 MB).
void shared_sampler() {
  GltfForge g;
  const int root = g.add_node("root");
  const int times = g.add_accessor(key_times(100000, 30), "SCALAR");
  std::vector<float> rot(400000, 0.0f);
  for (size_t i = 3; i < rot.size(); i += 4) rot[i] = 1.0f;
  const int sampler = g.add_sampler(times, g.add_accessor(rot, "VEC4"));
  int parent = root;
  for (int c = 0; c < 20000; ++c) {
    const int n = g.add_node("n" + std::to_string(c), parent);
    g.add_channel(sampler, n, "rotation");
    if (c % 2 == 0) parent = n;
  }
  write("d03_shared_sampler.gltf", g.text());
}

// Defect 4: 60,000 ancestors over a skinned skeleton keyed for 1000 s at 30 fps, still or animated.
void tall(bool animated) {
  GltfForge g;
  int parent = -1;
  for (int i = 0; i < 60000; ++i) parent = g.add_node("a" + std::to_string(i), parent);
  const int root = g.add_node("hips", parent);
  g.add_skin({root, g.add_node("spine", root)});
  const int times = g.add_accessor({0.0f, 1000.0f}, "SCALAR");
  const int rots = g.add_accessor({0, 0, 0, 1, 0, 0.1f, 0, 0.995f}, "VEC4");
  const int sampler = g.add_sampler(times, rots);
  g.add_channel(sampler, root, "rotation");
  if (animated) {
    for (int a = 0; a < 60000; a += 2) g.add_channel(sampler, a, "rotation");
  }
  write(animated ? "d04_tall_animated.gltf" : "d04_tall_still.gltf", g.text());
}

// Defect 5: external buffers through a symlink to /etc/passwd, and one inside the folder.
void symlinks() {
  GltfForge g = two_joints();
  std::filesystem::create_directories(g_dir / "d05");
  write("d05/good.bin", std::string(g.buffer().begin(), g.buffer().end()));
  std::error_code ec;
  std::filesystem::remove(g_dir / "d05" / "link.bin", ec);
  std::filesystem::create_symlink("/etc/passwd", g_dir / "d05" / "link.bin");
  write("d05/outside_link.gltf", g.text_with_buffer_uri("link.bin"));
  write("d05/good.gltf", g.text_with_buffer_uri("good.bin"));
}

// Defect 6: FBX chains 1,500 and 10,000 deep, ASCII and binary.
void fbx_chains() {
  for (int depth : {1500, 10000}) {
    write("d06_chain" + std::to_string(depth) + ".fbx", meo::fbx_test::ascii_chain(depth));
    write("d06_chain" + std::to_string(depth) + ".bin.fbx", meo::fbx_test::binary_chain(depth));
  }
}

// Defect 9: a name that injects MOTION, a root marked as an End Site, an End Site with channels.
void names() {
  GltfForge g = two_joints();
  g.node(0)["name"] = "hips\nMOTION\nFrames: 1\nFrame Time: 1\n1 2 3";
  g.node(0)["extras"] = {{"meo", {{"end_site", true}}}};
  g.node(1)["name"] = "  {spine}  ";
  g.node(1)["extras"] = {{"meo", {{"end_site", true}, {"channels", "Xrotation Yrotation Zrotation"}}}};
  write("d09_names_end_sites.gltf", g.text());
}

// Defect 10: translations of 1e308 and 3e38, a scale of 1e300 above the skeleton.
void magnitudes() {
  for (const auto& [name, t] : {std::pair<const char*, double>{"d10_translation_1e308.gltf", 1e308},
                                std::pair<const char*, double>{"d10_translation_3e38.gltf", 3e38}}) {
    GltfForge g = two_joints();
    g.node(1)["translation"] = {t, 0.0, 0.0};
    write(name, g.text());
  }
  GltfForge g = two_joints();
  const int top = g.add_node("scene_root");
  g.json()["scenes"][0]["nodes"] = {top};
  g.node(top)["children"] = {0};
  g.node(top)["scale"] = {1e300, 1e300, 1e300};
  write("d10_scale_1e300.gltf", g.text());
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: hostile_files DIR\n");
    return 2;
  }
  g_dir = argv[1];
  std::filesystem::create_directories(g_dir);
  repeated_channels();
  deep_json();
  shared_sampler();
  tall(false);
  tall(true);
  symlinks();
  fbx_chains();
  names();
  magnitudes();
  std::printf("hostile files written to %s\n", g_dir.c_str());
  return 0;
}
