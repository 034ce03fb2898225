// glTF 2.0 (include/meo/core/gltf): every manifest BVH written as glTF and GLB reads back with its
// joint world positions within 0.1 mm, frame rate and frame count kept; interpolation modes, scene
// transforms above the root, templates with a mesh, the format by extension, and hostile files.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "manifest.hpp"
#include "meo/core/bvh/bvh_reader.hpp"
#include "meo/core/bvh/bvh_writer.hpp"
#include "meo/core/fk.hpp"
#include "meo/core/gltf/gltf_reader.hpp"
#include "meo/core/limits.hpp"
#include "meo/core/gltf/gltf_writer.hpp"
#include "meo/core/io/motion_file.hpp"

namespace meo {
namespace {

using nlohmann::json;

double max_fk_error(const Motion& a, const Motion& b, int step) {
  double err = 0;
  WorldPose pa, pb;
  for (int f = 0; f < a.frame_count(); f += step) {
    compute_world_pose(a, f, &pa);
    compute_world_pose(b, f, &pb);
    for (size_t j = 0; j < pa.positions.size(); ++j) err = std::max(err, (pa.positions[j] - pb.positions[j]).norm());
  }
  return err;
}

Motion load_bvh(const std::string& relative) {
  auto m = read_bvh_file(test::mocap_file(relative));
  EXPECT_TRUE(m.ok()) << m.status().message();
  return std::move(m).value();
}

std::string temp_dir() {
  const auto d = std::filesystem::temp_directory_path() / ("meo_gltf_test_" + std::to_string(::getpid()));
  std::filesystem::create_directories(d);
  return d.string();
}

TEST(GltfRoundTrip, EveryManifestFileAsGltfAndGlb) {
  const auto rows = test::read_manifest();
  ASSERT_GE(rows.size(), 100u);
  double worst = 0;
  std::string worst_file;
  for (const auto& row : rows) {
    SCOPED_TRACE(row.path);
    BvhReadOptions o;
    o.fps_override = row.true_fps;
    auto m = read_bvh_file(row.path, o);
    ASSERT_TRUE(m.ok()) << m.status().message();
    // Every frame of short files, every 7th of long ones (the reader resamples all of them).
    const int step = m->frame_count() > 3000 ? 7 : 1;
    for (bool binary : {false, true}) {
      GltfWriteOptions w;
      w.binary = binary;
      auto bytes = write_gltf_bytes(*m, w);
      ASSERT_TRUE(bytes.ok()) << bytes.status().message();
      auto back = read_gltf_memory(*bytes, {}, binary ? "written.glb" : "written.gltf");
      ASSERT_TRUE(back.ok()) << back.status().message();
      EXPECT_EQ(back->frame_count(), m->frame_count());
      EXPECT_DOUBLE_EQ(back->fps(), m->fps());
      ASSERT_EQ(back->joint_count(), m->joint_count());
      EXPECT_TRUE(back->skeleton().same_topology(m->skeleton()));
      EXPECT_DOUBLE_EQ(back->source_unit_scale(), m->source_unit_scale());
      const double err = max_fk_error(*m, *back, step);
      EXPECT_LT(err, 1e-4);
      if (err > worst) worst = err, worst_file = row.path;
    }
  }
  std::printf("glTF/GLB round trip over %zu files: max joint position error %.3g mm (%s)\n", rows.size(), worst * 1e3,
              worst_file.c_str());
}

TEST(GltfRoundTrip, BvhBackFromGltfIsTheSameText) {
  const Motion m = load_bvh("cmu-daz/standard.bvh");
  auto bytes = write_gltf_bytes(m);
  ASSERT_TRUE(bytes.ok());
  auto back = read_gltf_memory(*bytes);
  ASSERT_TRUE(back.ok()) << back.status().message();
  // The channel layout, end sites and unit come back, so the BVH header is identical.
  const std::string a = write_bvh_string(m), b = write_bvh_string(*back);
  EXPECT_EQ(a.substr(0, a.find("MOTION")), b.substr(0, b.find("MOTION")));
}

// glTF JSON of a written motion, for editing by hand.
json written_json(const Motion& m) {
  auto bytes = write_gltf_bytes(m);
  EXPECT_TRUE(bytes.ok());
  return json::parse(*bytes);
}

TEST(GltfRead, StepAndLinearAndCubicSpline) {
  const Motion m = load_bvh("cmu-cc/002_01.bvh");
  json j = written_json(m);
  // Sampled at twice the rate: LINEAR lies between keys, STEP holds the earlier key.
  GltfReadOptions o;
  o.sample_fps = 2 * m.fps();
  auto linear = read_gltf_memory(j.dump(), o, "linear.gltf");
  ASSERT_TRUE(linear.ok()) << linear.status().message();
  EXPECT_EQ(linear->frame_count(), 2 * m.frame_count() - 1);
  for (auto& s : j["animations"][0]["samplers"]) s["interpolation"] = "STEP";
  auto step = read_gltf_memory(j.dump(), o, "step.gltf");
  ASSERT_TRUE(step.ok()) << step.status().message();
  // The joint that turns most between frames.
  int joint = 0;
  double most = 0;
  for (int k = 0; k < m.joint_count(); ++k) {
    double turn = 0;
    for (int f = 0; f + 1 < m.frame_count(); ++f) turn += m.rotation(f, k).angularDistance(m.rotation(f + 1, k));
    if (turn > most) most = turn, joint = k;
  }
  double step_gap = 0, linear_gap = 0;
  for (int f = 0; f + 1 < m.frame_count(); ++f) {
    step_gap = std::max(step_gap, step->rotation(2 * f + 1, joint).angularDistance(m.rotation(f, joint)));
    linear_gap = std::max(linear_gap, linear->rotation(2 * f + 1, joint).angularDistance(m.rotation(f, joint)));
  }
  EXPECT_LT(step_gap, 1e-5);
  EXPECT_GT(linear_gap, 1e-3);
  // CUBICSPLINE with one value per key is refused naming the rule.
  for (auto& s : j["animations"][0]["samplers"]) s["interpolation"] = "CUBICSPLINE";
  auto cubic = read_gltf_memory(j.dump(), {}, "cubic.gltf");
  ASSERT_FALSE(cubic.ok());
  EXPECT_NE(cubic.status().message().find("CUBICSPLINE needs three per key"), std::string::npos)
      << cubic.status().message();
}

std::string base64(const std::string& raw) {
  static const char* b64 = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string enc;
  for (size_t i = 0; i < raw.size(); i += 3) {
    unsigned v = static_cast<unsigned>(static_cast<unsigned char>(raw[i])) << 16;
    if (i + 1 < raw.size()) v |= static_cast<unsigned>(static_cast<unsigned char>(raw[i + 1])) << 8;
    if (i + 2 < raw.size()) v |= static_cast<unsigned char>(raw[i + 2]);
    enc += b64[(v >> 18) & 63];
    enc += b64[(v >> 12) & 63];
    enc += i + 1 < raw.size() ? b64[(v >> 6) & 63] : '=';
    enc += i + 2 < raw.size() ? b64[v & 63] : '=';
  }
  return enc;
}

TEST(GltfRead, CubicSplineIsHermite) {
  // One node, two keys at 0 and 1 s: translation x from 0 to 1 with out-tangent 3 at key 0 and
  // in-tangent 0 at key 1; rotation about Y from 0 to 90 degrees with zero tangents.
  const float h = std::sqrt(0.5f);
  const std::vector<float> data = {0, 1,                                                  // times
                                   0, 0, 0, 0, 0, 0, 3, 0, 0, 0, 0, 0, 1, 0, 0, 0, 0, 0,  // translation a v b
                                   0, 0, 0, 0, 0, 0, 0, 1, 0, 0, 0, 0,                    // rotation key 0
                                   0, 0, 0, 0, 0, h, 0, h, 0, 0, 0, 0};                   // rotation key 1
  const std::string raw(reinterpret_cast<const char*>(data.data()), data.size() * 4);
  json j = {
      {"asset", {{"version", "2.0"}}},
      {"scenes", {{{"nodes", {0}}}}},
      {"nodes", {{{"name", "box"}}}},
      {"buffers", {{{"byteLength", raw.size()}, {"uri", "data:application/octet-stream;base64," + base64(raw)}}}},
      {"bufferViews",
       {{{"buffer", 0}, {"byteOffset", 0}, {"byteLength", 8}},
        {{"buffer", 0}, {"byteOffset", 8}, {"byteLength", 72}},
        {{"buffer", 0}, {"byteOffset", 80}, {"byteLength", 96}}}},
      {"accessors",
       {{{"bufferView", 0}, {"componentType", 5126}, {"count", 2}, {"type", "SCALAR"}, {"min", {0}}, {"max", {1}}},
        {{"bufferView", 1}, {"componentType", 5126}, {"count", 6}, {"type", "VEC3"}},
        {{"bufferView", 2}, {"componentType", 5126}, {"count", 6}, {"type", "VEC4"}}}},
      {"animations",
       {{{"samplers",
          {{{"input", 0}, {"output", 1}, {"interpolation", "CUBICSPLINE"}},
           {{"input", 0}, {"output", 2}, {"interpolation", "CUBICSPLINE"}}}},
         {"channels",
          {{{"sampler", 0}, {"target", {{"node", 0}, {"path", "translation"}}}},
           {{"sampler", 1}, {"target", {{"node", 0}, {"path", "rotation"}}}}}}}}}};
  GltfReadOptions o;
  o.sample_fps = 4;
  auto m = read_gltf_memory(j.dump(), o, "cubic.gltf");
  ASSERT_TRUE(m.ok()) << m.status().message();
  ASSERT_EQ(m->frame_count(), 5);
  // u = 0.5: h00 = h01 = 0.5, h10 = 0.125 (times dt 1 and out-tangent 3), h11 = -0.125 (tangent 0).
  EXPECT_NEAR(m->root_translation(2).x(), 0.5 + 0.125 * 3, 1e-6);
  // Zero tangents: the normalised mean of the two keys, 45 degrees.
  EXPECT_NEAR(m->rotation(2, 0).angularDistance(Quat(Eigen::AngleAxisd(M_PI / 4, Vec3::UnitY()))), 0, 1e-6);
  EXPECT_NEAR(m->root_translation(4).x(), 1.0, 1e-6);
}

TEST(GltfRead, SceneTransformAboveTheRootIsFoldedIn) {
  const Motion m = load_bvh("cmu-cc/002_01.bvh");
  json j = written_json(m);
  // An "Armature" node above the root: turned 90 degrees about X, scaled 0.01, moved.
  const double h = std::sqrt(0.5);
  json arm = {{"name", "Armature"},
              {"children", {0}},
              {"rotation", {h, 0, 0, h}},
              {"scale", {0.01, 0.01, 0.01}},
              {"translation", {1, 2, 3}}};
  j["nodes"].push_back(arm);
  j["scenes"][0]["nodes"] = {j["nodes"].size() - 1};
  auto back = read_gltf_memory(j.dump(), {}, "armature.gltf");
  ASSERT_TRUE(back.ok()) << back.status().message();
  const Quat r(h, h, 0, 0);
  double err = 0;
  WorldPose pa, pb;
  for (int f = 0; f < m.frame_count(); f += 5) {
    compute_world_pose(m, f, &pa);
    compute_world_pose(*back, f, &pb);
    for (size_t k = 0; k < pa.positions.size(); ++k) {
      const Vec3 expected = Vec3(1, 2, 3) + 0.01 * (r * pa.positions[k]);
      err = std::max(err, (expected - pb.positions[k]).norm());
    }
  }
  EXPECT_LT(err, 1e-6);
}

TEST(GltfRead, AnimationsAndSkinsByNameOrIndex) {
  const Motion a = load_bvh("cmu-cc/002_01.bvh");
  json j = written_json(a);
  json second = j["animations"][0];
  second["name"] = "second";
  second["samplers"].erase(second["samplers"].begin() + 1, second["samplers"].end());
  second["channels"].erase(second["channels"].begin() + 1, second["channels"].end());
  j["animations"][0]["name"] = "first";
  j["animations"].push_back(second);
  const std::string text = j.dump();
  GltfReadOptions o;
  o.animation = "second";
  EXPECT_TRUE(read_gltf_memory(text, o, "two.gltf").ok());
  o.animation = "1";
  EXPECT_TRUE(read_gltf_memory(text, o, "two.gltf").ok());
  o.animation = "third";
  auto missing = read_gltf_memory(text, o, "two.gltf");
  ASSERT_FALSE(missing.ok());
  EXPECT_NE(missing.status().message().find("no animation 'third'; the file has 0 'first', 1 'second'"),
            std::string::npos)
      << missing.status().message();
  o = {};
  o.skin = "nope";
  auto no_skin = read_gltf_memory(text, o, "two.gltf");
  ASSERT_FALSE(no_skin.ok());
  EXPECT_NE(no_skin.status().message().find("no skin 'nope'"), std::string::npos);
  // Without skins the node hierarchy under the animated nodes is the skeleton.
  j.erase("skins");
  auto hierarchy = read_gltf_memory(j.dump(), {}, "noskin.gltf");
  ASSERT_TRUE(hierarchy.ok()) << hierarchy.status().message();
  EXPECT_EQ(hierarchy->joint_count(), a.joint_count());
  EXPECT_LT(max_fk_error(a, *hierarchy, 3), 1e-4);
}

TEST(GltfWrite, TemplateKeepsMeshSkinAndMaterial) {
  const std::string dir = temp_dir();
  const Motion m = load_bvh("cmu-cc/002_01.bvh");
  json j = written_json(m);
  // A triangle mesh skinned to the skeleton, with a material, in a second buffer.
  const float tri[9] = {0, 0, 0, 0.1f, 0, 0, 0, 0.1f, 0};
  std::string raw(reinterpret_cast<const char*>(tri), sizeof(tri));
  const std::string enc = base64(raw);
  j["buffers"].push_back({{"byteLength", raw.size()}, {"uri", "data:application/octet-stream;base64," + enc}});
  j["bufferViews"].push_back({{"buffer", 1}, {"byteOffset", 0}, {"byteLength", raw.size()}});
  j["accessors"].push_back({{"bufferView", j["bufferViews"].size() - 1},
                            {"componentType", 5126},
                            {"count", 3},
                            {"type", "VEC3"},
                            {"min", {0, 0, 0}},
                            {"max", {0.1, 0.1, 0}}});
  j["materials"] = {{{"name", "skin_material"}}};
  j["meshes"] = {{{"name", "body"},
                  {"primitives", {{{"attributes", {{"POSITION", j["accessors"].size() - 1}}}, {"material", 0}}}}}};
  j["nodes"].push_back({{"name", "body"}, {"mesh", 0}});
  j["scenes"][0]["nodes"].push_back(j["nodes"].size() - 1);
  const std::string tpl = dir + "/with_mesh.gltf";
  std::ofstream(tpl) << j.dump();
  // Half the clip, so the animation is visibly the new one.
  Motion half(m.skeleton(), m.fps(), m.frame_count() / 2);
  for (int f = 0; f < half.frame_count(); ++f)
    for (int k = 0; k < m.joint_count(); ++k) {
      half.rotation(f, k) = m.rotation(2 * f, k);
      if (m.skeleton().translation_slot(k) >= 0) half.set_translation(f, k, m.translation(2 * f, k));
    }
  for (const char* ext : {".gltf", ".glb"}) {
    SCOPED_TRACE(ext);
    MotionWriteOptions w;
    w.template_path = tpl;
    const std::string out = dir + "/templated" + ext;
    ASSERT_TRUE(write_motion_file(half, out, w).ok());
    auto back = read_motion_file(out);
    ASSERT_TRUE(back.ok()) << back.status().message();
    EXPECT_EQ(back->frame_count(), half.frame_count());
    EXPECT_LT(max_fk_error(half, *back, 1), 1e-4);
    // The mesh, its material and the skin are still there, the animation replaced.
    std::ifstream in(out, std::ios::binary);
    std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    if (bytes.compare(0, 4, "glTF") == 0) {
      std::uint32_t len = 0;
      std::memcpy(&len, bytes.data() + 12, 4);
      bytes = bytes.substr(20, len);
    }
    const json o = json::parse(bytes);
    ASSERT_EQ(o["meshes"].size(), 1u);
    EXPECT_EQ(o["meshes"][0]["name"], "body");
    EXPECT_EQ(o["materials"][0]["name"], "skin_material");
    EXPECT_EQ(o["skins"].size(), 1u);
    EXPECT_EQ(o["animations"].size(), 1u);
  }
  // A motion with a joint the template lacks is refused naming it.
  Skeleton other = m.skeleton();
  other.joint(1).name = "not_in_template";
  Motion renamed(other, m.fps(), 2);
  MotionWriteOptions w;
  w.template_path = tpl;
  const Status s = write_motion_file(renamed, dir + "/refused.glb", w);
  EXPECT_FALSE(s.ok());
  EXPECT_NE(s.message().find("no node named 'not_in_template'"), std::string::npos) << s.message();
  EXPECT_FALSE(std::filesystem::exists(dir + "/refused.glb"));
  std::filesystem::remove_all(dir);
}

TEST(MotionFile, FormatFollowsTheExtension) {
  const std::string dir = temp_dir();
  const Motion m = load_bvh("cmu-daz/standard.bvh");
  // BVH through write_motion_file is byte for byte what write_bvh_file writes.
  ASSERT_TRUE(write_motion_file(m, dir + "/a.bvh").ok());
  ASSERT_TRUE(write_bvh_file(m, dir + "/b.bvh").ok());
  std::ifstream a(dir + "/a.bvh"), b(dir + "/b.bvh");
  EXPECT_EQ(std::string((std::istreambuf_iterator<char>(a)), {}), std::string((std::istreambuf_iterator<char>(b)), {}));
  ASSERT_TRUE(write_motion_file(m, dir + "/c.GLB").ok());
  auto glb = read_motion_file(dir + "/c.GLB");
  ASSERT_TRUE(glb.ok()) << glb.status().message();
  EXPECT_LT(max_fk_error(m, *glb, 1), 1e-4);
  const Status fbx = write_motion_file(m, dir + "/d.fbx");
  EXPECT_NE(fbx.message().find("does not write FBX"), std::string::npos);
  EXPECT_NE(fbx.message().find("glTF"), std::string::npos);
  const Status unknown = write_motion_file(m, dir + "/d.obj");
  EXPECT_NE(unknown.message().find("unknown extension '.obj'; meo writes bvh, gltf, glb"), std::string::npos)
      << unknown.message();
  auto unread = read_motion_file(dir + "/d.txt");
  ASSERT_FALSE(unread.ok());
  EXPECT_NE(unread.status().message().find("meo reads bvh, gltf, glb, fbx"), std::string::npos);
  auto contents = list_motion_file_contents(dir + "/c.GLB");
  ASSERT_TRUE(contents.ok());
  EXPECT_EQ(contents->animations.size(), 1u);
  EXPECT_EQ(contents->skins.size(), 1u);
  std::filesystem::remove_all(dir);
}

// Hostile files: each is an error naming the file and the problem, never a crash.
class GltfHostile : public ::testing::Test {
 protected:
  void SetUp() override {
    m_ = load_bvh("cmu-cc/002_01.bvh");
    j_ = written_json(m_);
    GltfWriteOptions w;
    w.binary = true;
    glb_ = write_gltf_bytes(m_, w).value();
  }
  void expect_error(const std::string& bytes, const std::string& needle) {
    auto r = read_gltf_memory(bytes, {}, "hostile.gltf");
    ASSERT_FALSE(r.ok()) << "accepted; expected an error with '" << needle << "'";
    EXPECT_NE(r.status().message().find("hostile.gltf"), std::string::npos) << r.status().message();
    EXPECT_NE(r.status().message().find(needle), std::string::npos) << r.status().message();
  }
  Motion m_;
  json j_;
  std::string glb_;
};

TEST_F(GltfHostile, TruncatedGlb) {
  for (size_t len : {size_t{0}, size_t{11}, size_t{30}, glb_.size() / 2, glb_.size() - 1}) {
    auto r = read_gltf_memory(glb_.substr(0, len), {}, "hostile.glb");
    ASSERT_FALSE(r.ok()) << len;
    EXPECT_NE(r.status().message().find("hostile.glb"), std::string::npos);
  }
}

TEST_F(GltfHostile, BadIndices) {
  json j = j_;
  j["animations"][0]["samplers"][0]["output"] = 999;
  expect_error(j.dump(), "accessor 999 does not exist");
  j = j_;
  j["bufferViews"][0]["buffer"] = 7;
  expect_error(j.dump(), "buffer 7");
  j = j_;
  j["accessors"][0]["bufferView"] = 4000;
  expect_error(j.dump(), "4000");
  j = j_;
  j["animations"][0]["channels"][0]["target"]["node"] = 100000;
  expect_error(j.dump(), "node 100000 does not exist");
  j = j_;
  j["animations"][0]["channels"][0]["sampler"] = -3;
  expect_error(j.dump(), "sampler");
}

TEST_F(GltfHostile, BufferViewOutOfRange) {
  json j = j_;
  j["bufferViews"][1]["byteOffset"] = 100000000;
  expect_error(j.dump(), "buffer view 1");
  j = j_;
  j["accessors"][1]["byteOffset"] = 4 * static_cast<int>(j["accessors"][1]["count"].get<int>());
  expect_error(j.dump(), "accessor 1");
}

TEST_F(GltfHostile, NanKeyTimes) {
  // The second key time of the first sampler's input, in the GLB's binary chunk, set to NaN.
  std::string g = glb_;
  std::uint32_t json_len = 0;
  std::memcpy(&json_len, g.data() + 12, 4);
  const json j = json::parse(g.substr(20, json_len));
  const int input = j["animations"][0]["samplers"][0]["input"];
  const int view = j["accessors"][input]["bufferView"];
  const size_t at = 20 + json_len + 8 + j["bufferViews"][view].value("byteOffset", 0) + 4;
  const float nan = std::nanf("");
  std::memcpy(&g[at], &nan, 4);
  auto r = read_gltf_memory(g, {}, "hostile.glb");
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.status().message().find("not a finite number"), std::string::npos) << r.status().message();
}

TEST_F(GltfHostile, SkinWithoutJoints) {
  json j = j_;
  j["skins"][0]["joints"] = json::array();
  expect_error(j.dump(), "skin 0 has no joints");
}

TEST_F(GltfHostile, CycleInNodeGraph) {
  json j = j_;
  j["nodes"][j["nodes"].size() - 1]["children"] = {0};
  expect_error(j.dump(), "cycle");
  j = j_;
  j["nodes"][2]["children"].push_back(1);  // node 1 has two parents
  expect_error(j.dump(), "two parents");
}

TEST_F(GltfHostile, HugeDeclaredCounts) {
  json j = j_;
  const int input = j["animations"][0]["samplers"][0]["input"];
  j["accessors"][input]["count"] = 100000000;
  expect_error(j.dump(), "past the animation_keys limit");  // counted over the channels before any copy
  ASSERT_TRUE(set_limit("animation_keys", 1e12).ok());
  expect_error(j.dump(), "declares 100000000 elements");  // and each accessor against the frames
  reset_limits();
  // Key times spanning years: the frame count is refused before allocating.
  j = j_;
  j["accessors"][input]["max"] = {1e9};
  std::string g = glb_;
  std::uint32_t json_len = 0;
  std::memcpy(&json_len, g.data() + 12, 4);
  const json gj = json::parse(g.substr(20, json_len));
  const int view = gj["accessors"][input]["bufferView"];
  const int count = gj["accessors"][input]["count"];
  const size_t at = 20 + json_len + 8 + gj["bufferViews"][view].value("byteOffset", 0) + 4 * (count - 1);
  const float late = 1e9f;
  std::memcpy(&g[at], &late, 4);
  auto r = read_gltf_memory(g, {}, "hostile.glb");
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.status().message().find("frames limit"), std::string::npos) << r.status().message();
}

TEST_F(GltfHostile, NotGltfAtAll) {
  expect_error("{\"asset\": {\"version\": \"1.0\"}}", "hostile.gltf");
  expect_error("not json", "glTF");
  expect_error("", "glTF");
}

}  // namespace
}  // namespace meo
