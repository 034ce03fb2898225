// Load options version 2 of the C ABI (include/meo/meo_motion.h, docs/C_API.md "Load options"):
// choosing the animation of a glTF that holds two (made here from two real CMU/Bandai clips),
// resampling with sample_fps, the errors for an animation or skin the file lacks, version 1
// structs from older callers, options refused for formats they do not apply to, and glTF/GLB from
// memory (equal to the file load; truncated bytes are errors, never a crash).
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#define TINYGLTF_NO_STB_IMAGE
#define TINYGLTF_NO_STB_IMAGE_WRITE
#define TINYGLTF_NO_EXTERNAL_IMAGE
#include <tiny_gltf.h>  // the implementation is meo_core's (src/core/gltf/tinygltf_impl.cpp)

#include "manifest.hpp"
#include "meo/core/bvh/bvh_reader.hpp"
#include "meo/core/fk.hpp"
#include "meo/core/gltf/gltf_writer.hpp"
#include "meo/core/io/motion_file.hpp"
#include "meo/meo.h"

namespace {

struct MotionFree {
  void operator()(meo_motion* m) const { meo_motion_free(m); }
};
using MotionPtr = std::unique_ptr<meo_motion, MotionFree>;

// Two clips of the same Bandai rig, 30 fps: a bow (138 frames) and a short run (24 frames).
const char* kBow = "bandai-eval/dataset-1_bow_normal_001.bvh";
const char* kRun = "bandai-eval/dataset-1_run_normal_001.bvh";

std::string last_error() { return meo_last_error_message(); }
bool mentions(const std::string& text, const std::string& word) { return text.find(word) != std::string::npos; }

std::string temp_dir() {
  const auto d = std::filesystem::temp_directory_path() / ("meo_load_options_test_" + std::to_string(::getpid()));
  std::filesystem::create_directories(d);
  return d.string();
}

void write_file(const std::string& path, const std::string& bytes) {
  std::ofstream f(path, std::ios::binary);
  f << bytes;
  ASSERT_TRUE(f.good()) << path;
}

tinygltf::Model parse_gltf_json(const std::string& json) {
  tinygltf::TinyGLTF loader;
  tinygltf::Model m;
  std::string err, warn;
  EXPECT_TRUE(loader.LoadASCIIFromString(&m, &err, &warn, json.data(), static_cast<unsigned>(json.size()), "")) << err;
  return m;
}

// meo's writer writes one animation per file; this puts the second clip's animation into the
// first's file (same rig: nodes matched by name), one buffer, animations named "bow" and "run".
tinygltf::Model two_animation_model() {
  auto bow = meo::read_bvh_file(meo::test::mocap_file(kBow));
  auto run = meo::read_bvh_file(meo::test::mocap_file(kRun));
  EXPECT_TRUE(bow.ok() && run.ok());
  auto a_json = meo::write_gltf_bytes(*bow);
  auto b_json = meo::write_gltf_bytes(*run);
  EXPECT_TRUE(a_json.ok() && b_json.ok());
  tinygltf::Model a = parse_gltf_json(*a_json);
  const tinygltf::Model b = parse_gltf_json(*b_json);
  EXPECT_EQ(a.animations.size(), 1u);
  EXPECT_EQ(b.animations.size(), 1u);
  EXPECT_EQ(a.buffers.size(), 1u);
  std::map<std::string, int> node_of;
  for (size_t i = 0; i < a.nodes.size(); ++i) node_of[a.nodes[i].name] = static_cast<int>(i);
  std::vector<size_t> buffer_offset;
  for (const auto& buf : b.buffers) {
    auto& data = a.buffers[0].data;
    while (data.size() % 4 != 0) data.push_back(0);
    buffer_offset.push_back(data.size());
    data.insert(data.end(), buf.data.begin(), buf.data.end());
  }
  a.buffers[0].uri.clear();  // the writer's data: URI; cleared, the GLB writer puts it in the BIN chunk
  const int views = static_cast<int>(a.bufferViews.size());
  const int accessors = static_cast<int>(a.accessors.size());
  for (auto v : b.bufferViews) {
    v.byteOffset += buffer_offset[static_cast<size_t>(v.buffer)];
    v.buffer = 0;
    a.bufferViews.push_back(v);
  }
  for (auto acc : b.accessors) {
    if (acc.bufferView >= 0) acc.bufferView += views;
    a.accessors.push_back(acc);
  }
  tinygltf::Animation anim = b.animations[0];
  for (auto& s : anim.samplers) {
    s.input += accessors;
    s.output += accessors;
  }
  for (auto& c : anim.channels) {
    const auto it = node_of.find(b.nodes[static_cast<size_t>(c.target_node)].name);
    EXPECT_NE(it, node_of.end());
    c.target_node = it->second;
  }
  a.animations[0].name = "bow";
  anim.name = "run";
  a.animations.push_back(anim);
  a.skins[0].name = "body";
  return a;
}

std::string serialize(const tinygltf::Model& m, bool binary) {
  tinygltf::TinyGLTF writer;
  std::ostringstream out;
  EXPECT_TRUE(writer.WriteGltfSceneToStream(&m, out, false, binary));
  return out.str();
}

struct Files {
  std::string dir, glb_path, gltf_path, glb, gltf;
};

const Files& files() {
  static const Files f = [] {
    Files r;
    r.dir = temp_dir();
    const tinygltf::Model m = two_animation_model();
    r.glb = serialize(m, true);
    r.gltf = serialize(m, false);
    r.glb_path = r.dir + "/two_clips.glb";
    r.gltf_path = r.dir + "/two_clips.gltf";
    write_file(r.glb_path, r.glb);
    write_file(r.gltf_path, r.gltf);
    return r;
  }();
  return f;
}

meo_motion_load_options options(const char* animation, const char* skin = nullptr, double sample_fps = 0) {
  meo_motion_load_options o;
  EXPECT_EQ(meo_motion_load_options_init(&o, MEO_MOTION_LOAD_OPTIONS_VERSION), MEO_OK);
  o.animation = animation;
  o.skin = skin;
  o.sample_fps = sample_fps;
  return o;
}

MotionPtr load(const std::string& path, const meo_motion_load_options* o) {
  meo_motion* m = nullptr;
  const meo_status st = meo_motion_load(&m, path.c_str(), o);
  EXPECT_EQ(st, MEO_OK) << path << ": " << last_error();
  return MotionPtr(m);
}

MotionPtr load_memory(const std::string& bytes, const char* name, const meo_motion_load_options* o) {
  meo_motion* m = nullptr;
  const meo_status st = meo_motion_load_memory(&m, bytes.data(), bytes.size(), name, o);
  EXPECT_EQ(st, MEO_OK) << (name ? name : "<memory>") << ": " << last_error();
  return MotionPtr(m);
}

std::vector<double> positions(const meo_motion* m) {
  if (m == nullptr) return {};
  const int32_t frames = meo_motion_frame_count(m), joints = meo_motion_joint_count(m);
  std::vector<double> p(static_cast<size_t>(frames) * static_cast<size_t>(joints) * 3);
  EXPECT_EQ(meo_motion_joint_positions(p.data(), p.size(), m, 0, frames), MEO_OK) << last_error();
  return p;
}

double max_diff(const std::vector<double>& a, const std::vector<double>& b) {
  EXPECT_EQ(a.size(), b.size());
  if (a.size() != b.size()) return INFINITY;
  double d = 0;
  for (size_t i = 0; i < a.size(); ++i) d = std::max(d, std::abs(a[i] - b[i]));
  return d;
}

// The same positions through the C++ reader (include/meo/core/io/motion_file.hpp).
std::vector<double> cpp_positions(const std::string& path, const std::string& animation, double sample_fps = 0) {
  meo::MotionReadOptions o;
  o.animation = animation;
  o.sample_fps = sample_fps;
  auto m = meo::read_motion_file(path, o);
  EXPECT_TRUE(m.ok()) << m.status().message();
  if (!m.ok()) return {};
  std::vector<double> out;
  for (const meo::Vec3& p : meo::compute_world_positions(*m, 0, m->frame_count()))
    out.insert(out.end(), {p.x(), p.y(), p.z()});
  return out;
}

TEST(LoadOptions, ChoosesTheAnimationByIndexAndName) {
  const Files& f = files();
  MotionPtr bow_bvh = load(meo::test::mocap_file(kBow), nullptr);
  MotionPtr run_bvh = load(meo::test::mocap_file(kRun), nullptr);
  ASSERT_TRUE(bow_bvh && run_bvh);
  ASSERT_EQ(meo_motion_frame_count(bow_bvh.get()), 138);
  ASSERT_EQ(meo_motion_frame_count(run_bvh.get()), 24);

  MotionPtr first = load(f.glb_path, nullptr);  // NULL options: the first animation
  const auto o1 = options("1");
  MotionPtr by_index = load(f.glb_path, &o1);
  const auto on = options("run");
  MotionPtr by_name = load(f.glb_path, &on);
  const auto o0 = options("");  // "" is the first too
  MotionPtr empty = load(f.glb_path, &o0);
  ASSERT_TRUE(first && by_index && by_name && empty);

  EXPECT_EQ(meo_motion_frame_count(first.get()), 138);
  EXPECT_EQ(meo_motion_frame_count(empty.get()), 138);
  EXPECT_EQ(meo_motion_frame_count(by_index.get()), 24);
  EXPECT_EQ(meo_motion_frame_count(by_name.get()), 24);
  EXPECT_DOUBLE_EQ(meo_motion_fps(by_index.get()), 30.0);

  // Each animation is its clip: world positions within 0.1 mm of the BVH's (the glTF round trip's
  // tolerance, tests/core/gltf), and the two differ (frame 0's joints are metres apart: the bow
  // starts where the run does not).
  const auto p_first = positions(first.get()), p_run = positions(by_index.get());
  EXPECT_LT(max_diff(p_first, positions(bow_bvh.get())), 1e-4);
  EXPECT_LT(max_diff(p_run, positions(run_bvh.get())), 1e-4);
  EXPECT_EQ(max_diff(p_run, positions(by_name.get())), 0.0);
  const size_t frame0 = static_cast<size_t>(meo_motion_joint_count(first.get())) * 3;
  double apart = 0;
  for (size_t i = 0; i < frame0; ++i) apart = std::max(apart, std::abs(p_first[i] - p_run[i]));
  EXPECT_GT(apart, 0.05);

  // And the C ABI gives what the C++ reader gives.
  EXPECT_LT(max_diff(p_run, cpp_positions(f.glb_path, "1")), 1e-9);
  EXPECT_LT(max_diff(p_first, cpp_positions(f.glb_path, "")), 1e-9);
  // The skin by name and by index reads the same skeleton.
  const auto os = options("run", "body"), oi = options("run", "0");
  MotionPtr skin_name = load(f.glb_path, &os), skin_index = load(f.glb_path, &oi);
  EXPECT_EQ(max_diff(positions(skin_name.get()), p_run), 0.0);
  EXPECT_EQ(max_diff(positions(skin_index.get()), p_run), 0.0);
}

TEST(LoadOptions, SampleFpsResamples) {
  const Files& f = files();
  const auto o30 = options("run"), o60 = options("run", nullptr, 60.0);
  MotionPtr at30 = load(f.glb_path, &o30), at60 = load(f.glb_path, &o60);
  ASSERT_TRUE(at30 && at60);
  // 24 frames at 30 fps span 23/30 s; at 60 fps that is 46 intervals: 47 frames.
  EXPECT_EQ(meo_motion_frame_count(at60.get()), 2 * 24 - 1);
  EXPECT_DOUBLE_EQ(meo_motion_fps(at60.get()), 60.0);
  // Every second frame at 60 fps lies on a 30 fps key.
  const auto p30 = positions(at30.get()), p60 = positions(at60.get());
  const size_t per_frame = static_cast<size_t>(meo_motion_joint_count(at30.get())) * 3;
  double err = 0;
  for (size_t k = 0; k < 24; ++k)
    for (size_t i = 0; i < per_frame; ++i)
      err = std::max(err, std::abs(p30[k * per_frame + i] - p60[2 * k * per_frame + i]));
  EXPECT_LT(err, 1e-6);
  EXPECT_LT(max_diff(p60, cpp_positions(f.glb_path, "run", 60.0)), 1e-9);

  const auto bad = options("run", nullptr, -1.0);
  meo_motion* m = reinterpret_cast<meo_motion*>(1);
  EXPECT_EQ(meo_motion_load(&m, f.glb_path.c_str(), &bad), MEO_ERROR_INVALID_ARGUMENT);
  EXPECT_EQ(m, nullptr);
  EXPECT_TRUE(mentions(last_error(), "sample_fps")) << last_error();
  const auto nan = options("run", nullptr, std::nan(""));
  EXPECT_EQ(meo_motion_load(&m, f.glb_path.c_str(), &nan), MEO_ERROR_INVALID_ARGUMENT);
}

TEST(LoadOptions, AMissingAnimationOrSkinNamesTheFilesOnes) {
  const Files& f = files();
  meo_motion* m = nullptr;
  const auto jump = options("jump");
  EXPECT_EQ(meo_motion_load(&m, f.glb_path.c_str(), &jump), MEO_ERROR_INVALID_ARGUMENT);
  EXPECT_EQ(m, nullptr);
  std::string e = last_error();
  EXPECT_TRUE(mentions(e, "two_clips.glb") && mentions(e, "'jump'") && mentions(e, "0 'bow'") && mentions(e, "1 'run'"))
      << e;
  const auto two = options("2");  // one past the last index
  EXPECT_EQ(meo_motion_load(&m, f.glb_path.c_str(), &two), MEO_ERROR_INVALID_ARGUMENT);
  EXPECT_TRUE(mentions(last_error(), "1 'run'")) << last_error();
  const auto skin = options(nullptr, "face");
  EXPECT_EQ(meo_motion_load(&m, f.glb_path.c_str(), &skin), MEO_ERROR_INVALID_ARGUMENT);
  e = last_error();
  EXPECT_TRUE(mentions(e, "skin 'face'") && mentions(e, "0 'body'")) << e;
  // Through memory too.
  EXPECT_EQ(meo_motion_load_memory(&m, f.glb.data(), f.glb.size(), "asset.glb", &jump), MEO_ERROR_INVALID_ARGUMENT);
  e = last_error();
  EXPECT_TRUE(mentions(e, "asset.glb") && mentions(e, "1 'run'")) << e;
}

// What a caller built against version 1 of the header passes: the smaller struct.
struct LoadOptionsV1 {
  unsigned int version;
  double fps_override;
  double unit_scale;
};

TEST(LoadOptions, VersionOneStructsKeepWorking) {
  const std::string bvh = meo::test::mocap_file(kRun);
  // Init with version 1 writes only version 1's fields: the bytes after the struct stay.
  struct {
    LoadOptionsV1 v1;
    unsigned char after[32];
  } guard;
  std::memset(&guard, 0xAB, sizeof guard);
  ASSERT_EQ(meo_motion_load_options_init(reinterpret_cast<meo_motion_load_options*>(&guard.v1), 1), MEO_OK);
  EXPECT_EQ(guard.v1.version, 1u);
  EXPECT_EQ(guard.v1.fps_override, 0.0);
  EXPECT_EQ(guard.v1.unit_scale, 0.0);
  for (unsigned char c : guard.after) ASSERT_EQ(c, 0xAB);

  // A version 1 struct loads (and is read no further than its fields: the heap copy ends there,
  // which AddressSanitizer would catch).
  auto v1 = std::make_unique<LoadOptionsV1>(LoadOptionsV1{1, 60.0, 0.0});
  meo_motion* m = nullptr;
  ASSERT_EQ(meo_motion_load(&m, bvh.c_str(), reinterpret_cast<const meo_motion_load_options*>(v1.get())), MEO_OK)
      << last_error();
  MotionPtr loaded(m);
  EXPECT_EQ(meo_motion_frame_count(m), 24);
  EXPECT_DOUBLE_EQ(meo_motion_fps(m), 60.0);  // fps_override of version 1 is honoured
  std::ifstream in(bvh, std::ios::binary);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  ASSERT_EQ(meo_motion_load_memory(&m, text.data(), text.size(), "run.bvh",
                                   reinterpret_cast<const meo_motion_load_options*>(v1.get())),
            MEO_OK)
      << last_error();
  MotionPtr from_memory(m);
  EXPECT_DOUBLE_EQ(meo_motion_fps(m), 60.0);
  EXPECT_EQ(max_diff(positions(loaded.get()), positions(from_memory.get())), 0.0);
  // Version 1 has no animation field: a glTF loads its first animation.
  v1->fps_override = 0;
  ASSERT_EQ(meo_motion_load(&m, files().glb_path.c_str(), reinterpret_cast<const meo_motion_load_options*>(v1.get())),
            MEO_OK)
      << last_error();
  MotionPtr glb(m);
  EXPECT_EQ(meo_motion_frame_count(m), 138);

  // Unknown versions: refused before anything else is read, naming the known ones.
  meo_motion_load_options o;
  EXPECT_EQ(meo_motion_load_options_init(&o, 3), MEO_ERROR_UNSUPPORTED);
  EXPECT_TRUE(mentions(last_error(), "versions 1 and 2")) << last_error();
  EXPECT_EQ(meo_motion_load_options_init(&o, 0), MEO_ERROR_UNSUPPORTED);
  LoadOptionsV1 v3{3, 0, 0};
  EXPECT_EQ(meo_motion_load(&m, bvh.c_str(), reinterpret_cast<const meo_motion_load_options*>(&v3)),
            MEO_ERROR_UNSUPPORTED);
  EXPECT_EQ(m, nullptr);
  EXPECT_TRUE(mentions(last_error(), "version 3") && mentions(last_error(), "versions 1 and 2")) << last_error();
  EXPECT_EQ(meo_motion_load_memory(&m, text.data(), text.size(), "run.bvh",
                                   reinterpret_cast<const meo_motion_load_options*>(&v3)),
            MEO_ERROR_UNSUPPORTED);
  // Version 2 init fills every field.
  std::memset(&o, 0xAB, sizeof o);
  ASSERT_EQ(meo_motion_load_options_init(&o, 2), MEO_OK);
  EXPECT_EQ(o.version, 2u);
  EXPECT_EQ(o.animation, nullptr);
  EXPECT_EQ(o.skin, nullptr);
  EXPECT_EQ(o.sample_fps, 0.0);
}

TEST(LoadOptions, OptionsThatDoNotApplyAreRefused) {
  const std::string bvh = meo::test::mocap_file(kRun);
  meo_motion* m = nullptr;
  const auto anim = options("1");
  EXPECT_EQ(meo_motion_load(&m, bvh.c_str(), &anim), MEO_ERROR_INVALID_ARGUMENT);
  EXPECT_EQ(m, nullptr);
  EXPECT_TRUE(mentions(last_error(), "options.animation") && mentions(last_error(), "run_normal_001.bvh"))
      << last_error();
  const auto skin = options(nullptr, "body");
  EXPECT_EQ(meo_motion_load(&m, bvh.c_str(), &skin), MEO_ERROR_INVALID_ARGUMENT);
  EXPECT_TRUE(mentions(last_error(), "options.skin")) << last_error();
  const auto fps = options(nullptr, nullptr, 60);
  EXPECT_EQ(meo_motion_load(&m, bvh.c_str(), &fps), MEO_ERROR_INVALID_ARGUMENT);
  EXPECT_TRUE(mentions(last_error(), "options.sample_fps") && mentions(last_error(), "fps_override")) << last_error();
  std::ifstream in(bvh, std::ios::binary);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_EQ(meo_motion_load_memory(&m, text.data(), text.size(), "run.bvh", &anim), MEO_ERROR_INVALID_ARGUMENT);
  EXPECT_TRUE(mentions(last_error(), "run.bvh") && mentions(last_error(), "options.animation")) << last_error();

  // glTF: fps_override and a unit scale other than 1 are BVH's.
  auto o = options(nullptr);
  o.fps_override = 24;
  EXPECT_EQ(meo_motion_load(&m, files().glb_path.c_str(), &o), MEO_ERROR_INVALID_ARGUMENT);
  EXPECT_TRUE(mentions(last_error(), "fps_override")) << last_error();
  EXPECT_EQ(meo_motion_load_memory(&m, files().glb.data(), files().glb.size(), "a.glb", &o),
            MEO_ERROR_INVALID_ARGUMENT);
  EXPECT_TRUE(mentions(last_error(), "fps_override")) << last_error();
  o = options(nullptr);
  o.unit_scale = 0.01;
  EXPECT_EQ(meo_motion_load_memory(&m, files().glb.data(), files().glb.size(), "a.glb", &o),
            MEO_ERROR_INVALID_ARGUMENT);
  EXPECT_TRUE(mentions(last_error(), "unit_scale")) << last_error();
  // FBX: fps_override and skin are refused before the file is opened (the reader would not use them).
  o = options(nullptr, "body");
  EXPECT_EQ(meo_motion_load(&m, "/nonexistent/character.fbx", &o), MEO_ERROR_INVALID_ARGUMENT);
  EXPECT_TRUE(mentions(last_error(), "character.fbx") && mentions(last_error(), "options.skin")) << last_error();
  o = options("Take 001");
  o.fps_override = 30;
  EXPECT_EQ(meo_motion_load(&m, "/nonexistent/character.fbx", &o), MEO_ERROR_INVALID_ARGUMENT);
  EXPECT_TRUE(mentions(last_error(), "fps_override")) << last_error();
  o = options(nullptr);
  o.unit_scale = 1;  // metres: glTF's own unit, accepted
  MotionPtr ok = load_memory(files().glb, "a.glb", &o);
  EXPECT_TRUE(ok);
}

TEST(LoadOptions, GlbFromMemoryEqualsTheFile) {
  const Files& f = files();
  for (const char* anim : {"", "1"}) {
    const auto o = options(anim);
    MotionPtr file = load(f.glb_path, &o);
    MotionPtr named = load_memory(f.glb, "asset.glb", &o);
    MotionPtr unnamed = load_memory(f.glb, nullptr, &o);  // GLB by its magic, whatever the name
    MotionPtr other_name = load_memory(f.glb, "asset.bvh", &o);
    ASSERT_TRUE(file && named && unnamed && other_name);
    EXPECT_EQ(meo_motion_frame_count(named.get()), meo_motion_frame_count(file.get()));
    EXPECT_EQ(meo_motion_joint_count(named.get()), meo_motion_joint_count(file.get()));
    EXPECT_LT(max_diff(positions(named.get()), positions(file.get())), 1e-9);
    EXPECT_LT(max_diff(positions(unnamed.get()), positions(file.get())), 1e-9);
    EXPECT_LT(max_diff(positions(other_name.get()), positions(file.get())), 1e-9);
    // The JSON form: by a name ending in .gltf (any case), with its data: URI buffer.
    MotionPtr json = load_memory(f.gltf, "Asset.GLTF", &o);
    MotionPtr json_file = load(f.gltf_path, &o);
    ASSERT_TRUE(json && json_file);
    EXPECT_LT(max_diff(positions(json.get()), positions(file.get())), 1e-9);
    EXPECT_LT(max_diff(positions(json_file.get()), positions(file.get())), 1e-9);
  }
  // JSON without a .gltf name is read as BVH, which it is not: a parse error.
  meo_motion* m = nullptr;
  EXPECT_EQ(meo_motion_load_memory(&m, f.gltf.data(), f.gltf.size(), "asset.txt", nullptr), MEO_ERROR_PARSE);
  EXPECT_EQ(m, nullptr);
}

TEST(LoadOptions, ExternalBufferFromMemoryIsNamed) {
  // A .gltf whose buffer is an external file: from memory, no file is read, and the error names it
  // (even when the file exists next to the test's working directory).
  tinygltf::Model model = parse_gltf_json(*meo::write_gltf_bytes(*meo::read_bvh_file(meo::test::mocap_file(kRun))));
  const std::string dir = temp_dir();
  write_file(dir + "/clip_buffer.bin", std::string(model.buffers[0].data.begin(), model.buffers[0].data.end()));
  std::string json = serialize(model, false);
  const size_t at = json.find("data:application/octet-stream;base64,");
  ASSERT_NE(at, std::string::npos);
  const size_t end = json.find('"', at);
  json.replace(at, end - at, "clip_buffer.bin");
  write_file(dir + "/external.gltf", json);
  MotionPtr from_file = load(dir + "/external.gltf", nullptr);  // the file form reads its neighbour
  ASSERT_TRUE(from_file);
  EXPECT_EQ(meo_motion_frame_count(from_file.get()), 24);
  const auto cwd = std::filesystem::current_path();
  std::filesystem::current_path(dir);
  meo_motion* m = nullptr;
  const meo_status st = meo_motion_load_memory(&m, json.data(), json.size(), "external.gltf", nullptr);
  std::filesystem::current_path(cwd);
  EXPECT_EQ(st, MEO_ERROR_PARSE);
  EXPECT_EQ(m, nullptr);
  const std::string e = last_error();
  EXPECT_TRUE(mentions(e, "external.gltf") && mentions(e, "clip_buffer.bin") && mentions(e, "data: URI")) << e;
}

TEST(LoadOptions, TruncatedGlbIsAnErrorNotACrash) {
  const std::string& glb = files().glb;
  std::vector<size_t> lengths = {0, 3, 4, 11, 12, 19, 20, 27, 28, 100, glb.size() / 2, glb.size() - 4, glb.size() - 1};
  for (size_t n : lengths) {
    // A heap copy of exactly n bytes, so that a read past the end is caught by the sanitizers.
    std::unique_ptr<char[]> copy(new char[n == 0 ? 1 : n]);
    std::memcpy(copy.get(), glb.data(), n);
    meo_motion* m = reinterpret_cast<meo_motion*>(1);
    const meo_status st = meo_motion_load_memory(&m, copy.get(), n, "cut.glb", nullptr);
    EXPECT_TRUE(st == MEO_ERROR_PARSE || st == MEO_ERROR_INVALID_ARGUMENT) << n << " bytes: status " << st;
    EXPECT_EQ(m, nullptr);
    const std::string e = last_error();
    EXPECT_TRUE(mentions(e, "cut.glb")) << n << " bytes: " << e;
  }
  // A length field that claims more than the buffer holds.
  std::string lying = glb;
  const uint32_t huge = 0x7fffffff;
  std::memcpy(&lying[8], &huge, 4);
  meo_motion* m = nullptr;
  const meo_status st = meo_motion_load_memory(&m, lying.data(), lying.size(), "lying.glb", nullptr);
  EXPECT_TRUE(st == MEO_ERROR_PARSE || st == MEO_ERROR_INVALID_ARGUMENT) << st;
  EXPECT_EQ(m, nullptr);
}

// Bytes the name calls FBX or GLB but that are not GLB get a message that says so, not a BVH
// parse error about their first line.
TEST(LoadOptions, FbxOrFakeGlbFromMemoryIsNamedForWhatItIs) {
  const std::string fbx = std::string("Kaydara FBX Binary  ") + std::string(40, '\0');
  meo_motion* m = nullptr;
  EXPECT_EQ(meo_motion_load_memory(&m, fbx.data(), fbx.size(), "rig.fbx", nullptr), MEO_ERROR_UNSUPPORTED);
  EXPECT_TRUE(mentions(last_error(), "FBX is read from files only")) << last_error();
  EXPECT_EQ(meo_motion_load_memory(&m, fbx.data(), fbx.size(), nullptr, nullptr), MEO_ERROR_UNSUPPORTED);
  EXPECT_EQ(m, nullptr);
  const std::string text = "HIERARCHY\nROOT Hips\n";
  EXPECT_EQ(meo_motion_load_memory(&m, text.data(), text.size(), "Asset.GLB", nullptr), MEO_ERROR_PARSE);
  EXPECT_TRUE(mentions(last_error(), "not a GLB")) << last_error();
  EXPECT_EQ(m, nullptr);
}

// The temporary files go when the tests end.
class RemoveTempDir : public ::testing::Environment {
 public:
  void TearDown() override {
    std::error_code ec;
    std::filesystem::remove_all(temp_dir(), ec);
  }
};
const auto* const kRemoveTempDir = ::testing::AddGlobalTestEnvironment(new RemoveTempDir);

}  // namespace
