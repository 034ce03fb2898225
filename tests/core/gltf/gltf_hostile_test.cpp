// Hostile glTF files (the second hardening round, docs/LIMITS.md), each generated here in code with
// tests/support/gltf_forge.hpp: every one ends in a clear status naming the limit or the problem, or in
// a motion that meo writes as BVH and reads back; never a crash, a stack overflow or a huge allocation.
#include <gtest/gtest.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include "gltf_forge.hpp"
#include "meo/core/bvh/bvh_layout.hpp"
#include "meo/core/bvh/bvh_reader.hpp"
#include "meo/core/bvh/bvh_writer.hpp"
#include "meo/core/gltf/gltf_reader.hpp"
#include "meo/core/gltf/gltf_writer.hpp"
#include "meo/core/limits.hpp"
#include "small_stack.hpp"

namespace meo {
namespace {

using testing::GltfForge;
using testing::key_times;

class GltfHostile : public ::testing::Test {
 protected:
  void SetUp() override { reset_limits(); }
  void TearDown() override { reset_limits(); }
};

void expect_refused(const Status& s, std::initializer_list<const char*> fragments) {
  ASSERT_FALSE(s.ok());
  for (const char* f : fragments)
    EXPECT_NE(s.message().find(f), std::string::npos) << "'" << f << "' in: " << s.message();
}

// A two-joint skeleton with a rotation channel on its root, three keys at 30 fps.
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

// What the glTF reader made is a motion that the BVH writer writes and the BVH reader reads back.
void expect_bvh_round_trip(const Motion& m) {
  auto text = write_bvh_text(m);
  ASSERT_TRUE(text.ok()) << text.status().message();
  auto back = read_bvh_string(*text, {}, "rewritten.bvh");
  ASSERT_TRUE(back.ok()) << back.status().message() << "\n" << text->substr(0, 400);
  EXPECT_EQ(back->joint_count(), m.joint_count());
  EXPECT_EQ(back->frame_count(), m.frame_count());
}

// Defect 1: a layout listing a rotation channel three times overflowed the writer's arrays.
TEST_F(GltfHostile, RepeatedChannelsInExtrasFallBackToTheDefaultLayout) {
  GltfForge g = two_joints();
  g.node(0)["extras"] = {{"meo", {{"channels", "Xrotation Xrotation Xrotation Yrotation Yrotation Yrotation"}}}};
  auto m = read_gltf_memory(g.text(), {}, "repeated.gltf");
  ASSERT_TRUE(m.ok()) << m.status().message();
  const auto& ch = m->skeleton().joint(0).channels;
  ASSERT_EQ(ch.size(), 6u);  // the default: positions, then Z X Y rotations
  for (size_t a = 0; a < ch.size(); ++a)
    for (size_t b = a + 1; b < ch.size(); ++b) EXPECT_NE(ch[a], ch[b]);
  expect_bvh_round_trip(*m);
  // meo's own glTF writer keeps the layout it was given: it reads back the same.
  auto bytes = write_gltf_bytes(*m, {});
  ASSERT_TRUE(bytes.ok());
  auto again = read_gltf_memory(*bytes, {}, "again.gltf");
  ASSERT_TRUE(again.ok());
  expect_bvh_round_trip(*again);
}

// The writer checks the layout itself, whoever made the motion.
TEST_F(GltfHostile, TheBvhWriterRefusesALayoutTheReaderWouldRefuse) {
  const auto motion_with = [](auto change) {
    Skeleton sk;
    Joint root;
    root.name = "root";
    root.channels = {Channel::kXpos, Channel::kYpos, Channel::kZpos, Channel::kZrot, Channel::kXrot, Channel::kYrot};
    Joint leaf;
    leaf.name = "leaf";
    leaf.parent = 0;
    leaf.offset = Vec3(0, 0.3, 0);
    leaf.channels = {Channel::kZrot, Channel::kXrot, Channel::kYrot};
    change(&root, &leaf);
    sk.add_joint(root);
    sk.add_joint(leaf);
    return Motion(sk, 30, 4);
  };
  const auto refused = [](const Motion& m, const char* fragment) {
    auto text = write_bvh_text(m);
    ASSERT_FALSE(text.ok()) << fragment;
    EXPECT_NE(text.status().message().find(fragment), std::string::npos) << text.status().message();
  };
  refused(motion_with([](Joint*, Joint* l) {
            l->channels = {Channel::kXrot, Channel::kXrot, Channel::kXrot,
                           Channel::kYrot, Channel::kYrot, Channel::kYrot};
          }),
          "lists a channel twice");
  refused(motion_with([](Joint*, Joint* l) { l->name = "leaf\nMOTION\nFrames: 1"; }), "control character");
  refused(motion_with([](Joint* r, Joint*) { r->end_site = true, r->channels.clear(); }), "End Site");
  refused(motion_with([](Joint*, Joint* l) { l->end_site = true; }), "End Site with 3 channels");
  refused(motion_with([](Joint*, Joint* l) { l->name = "root"; }), "already has");
  refused(motion_with([](Joint*, Joint* l) { l->offset = Vec3(1e308, 0, 0); }), "bvh_value");
  refused(motion_with([](Joint*, Joint* l) { l->name = " leaf"; }), "blank");
  // And a good one writes.
  EXPECT_TRUE(write_bvh_text(motion_with([](Joint*, Joint*) {})).ok());
}

// Defect 9: names, a root marked as an End Site, an End Site with channels.
TEST_F(GltfHostile, NamesAndEndSitesFromExtrasWriteBvhThatReadsBack) {
  GltfForge g = two_joints();
  g.node(0)["name"] = "hips\nMOTION\nFrames: 1\nFrame Time: 1\n1 2 3";
  g.node(0)["extras"] = {{"meo", {{"end_site", true}}}};
  g.node(1)["name"] = "  {spine}  ";
  g.node(1)["extras"] = {{"meo", {{"end_site", true}, {"channels", "Xrotation Yrotation Zrotation"}}}};
  auto m = read_gltf_memory(g.text(), {}, "names.gltf");
  ASSERT_TRUE(m.ok()) << m.status().message();
  EXPECT_FALSE(m->skeleton().joint(0).end_site);
  for (const Joint& j : m->skeleton().joints()) EXPECT_EQ(bvh_name_problem(j.name), nullptr) << j.name;
  expect_bvh_round_trip(*m);
}

// Defect 10: lengths no pose has are refused on reading, not written.
TEST_F(GltfHostile, AbsurdTranslationsAndScalesAreRefused) {
  for (double t : {1e308, 3e38}) {
    GltfForge g = two_joints();
    g.node(1)["translation"] = {t, 0.0, 0.0};
    auto m = read_gltf_memory(g.text(), {}, "far.gltf");
    ASSERT_FALSE(m.ok()) << t;
    expect_refused(m.status(), {"far.gltf", "spine"});
  }
  GltfForge g = two_joints();
  const int top = g.add_node("scene_root");
  g.json()["scenes"][0]["nodes"] = {top};
  g.node(top)["children"] = {0};
  g.node(top)["scale"] = {1e300, 1e300, 1e300};
  auto m = read_gltf_memory(g.text(), {}, "huge.gltf");
  ASSERT_FALSE(m.ok());
  expect_refused(m.status(), {"huge.gltf"});
}

// Defect 2: nesting that tinygltf's recursive parser would follow until the stack runs out.
TEST_F(GltfHostile, DeepJsonNestingIsRefusedBeforeParsing) {
  for (int depth : {5000, 20000}) {
    GltfForge g = two_joints();
    std::string text = g.text();
    const std::string nest =
        std::string(static_cast<size_t>(depth), '[') + std::string(static_cast<size_t>(depth), ']');
    text.insert(text.rfind('}'), ",\"extras\":" + nest);
    testing::on_stack_of(1 << 20, [&] {
      auto m = read_gltf_memory(text, {}, "deep.gltf");
      ASSERT_FALSE(m.ok());
      expect_refused(m.status(), {"deep.gltf", "json_depth", "nests"});
    });
  }
  // Brackets inside strings are not nesting.
  GltfForge g = two_joints();
  g.node(1)["extras"] = {{"note", std::string(10000, '[')}};
  EXPECT_TRUE(read_gltf_memory(g.text(), {}, "strings.gltf").ok());
}

// Defect 3: channels x keys bounded before any key is copied.
TEST_F(GltfHostile, ManyChannelsSharingOneLongSamplerAreRefused) {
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
  ASSERT_TRUE(set_limit("joints", 30000).ok());
  const auto start = std::chrono::steady_clock::now();
  auto m = read_gltf_memory(g.text(), {}, "shared.gltf");
  ASSERT_FALSE(m.ok());
  expect_refused(m.status(), {"shared.gltf", "animation_keys", "20000 channels"});
  std::printf("20000 channels x 100000 keys refused in %.2f s\n",
              std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
}

// Defect 4: a long chain of nodes above the skeleton costs nothing per frame when it does not move,
// and is bounded with the frames when it does.
TEST_F(GltfHostile, DeepAncestorsAreFoldedOrBounded) {
  for (bool animated : {false, true}) {
    GltfForge g;
    int parent = -1;
    for (int i = 0; i < 60000; ++i) parent = g.add_node("a" + std::to_string(i), parent);
    const int root = g.add_node("hips", parent);
    g.add_skin({root, g.add_node("spine", root)});  // the skin, not the animated nodes, is the skeleton
    const int times = g.add_accessor({0.0f, 1000.0f}, "SCALAR");
    const int rots = g.add_accessor({0, 0, 0, 1, 0, 0.1f, 0, 0.995f}, "VEC4");
    const int sampler = g.add_sampler(times, rots);
    g.add_channel(sampler, root, "rotation");
    if (animated) {
      for (int a = 0; a < 60000; a += 2) g.add_channel(sampler, a, "rotation");
    }
    const auto start = std::chrono::steady_clock::now();
    auto m = read_gltf_memory(g.text(), {}, "tall.gltf");
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::printf("60000 ancestors (%s) x 30001 frames: %s in %.2f s\n", animated ? "animated" : "still",
                m.ok() ? "read" : "refused", s);
    if (animated) {
      ASSERT_FALSE(m.ok());
      expect_refused(m.status(), {"tall.gltf", "frame_joints"});
    } else {
      ASSERT_TRUE(m.ok()) << m.status().message();
      EXPECT_EQ(m->frame_count(), 30001);
    }
  }
}

// Defect 5: an external buffer that is a symlink out of the folder is not read, and the message says
// nothing about the file it points to.
TEST_F(GltfHostile, ExternalBuffersThroughSymlinksOutOfTheFolderAreNotRead) {
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / ("meo_gltf_link_" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir / "inner");
  GltfForge g = two_joints();
  std::ofstream(dir / "good.bin", std::ios::binary)
      .write(reinterpret_cast<const char*>(g.buffer().data()), static_cast<std::streamsize>(g.buffer().size()));
  std::filesystem::create_symlink("/etc/passwd", dir / "link.bin");
  std::filesystem::create_symlink(dir / "good.bin", dir / "alias.bin");
  std::filesystem::create_symlink(dir / "good.bin", dir / "inner" / "ok.bin");
  const auto write = [&](const std::string& file, const std::string& uri) {
    std::ofstream(dir / file) << g.text_with_buffer_uri(uri);
    return read_gltf_file((dir / file).string());
  };
  auto bad = write("bad.gltf", "link.bin");
  ASSERT_FALSE(bad.ok());
  expect_refused(bad.status(), {"link.bin", "inside the glTF's folder"});
  EXPECT_EQ(bad.status().message().find("passwd"), std::string::npos) << bad.status().message();
  EXPECT_EQ(bad.status().message().find(std::to_string(std::filesystem::file_size("/etc/passwd"))), std::string::npos)
      << bad.status().message();
  EXPECT_TRUE(write("good.gltf", "good.bin").ok());
  // A link that stays inside the folder is fine; one that leaves it for the folder above is not.
  EXPECT_TRUE(write("alias.gltf", "alias.bin").ok());
  auto inner = write("inner/uses_link.gltf", "ok.bin");
  EXPECT_FALSE(inner.ok()) << "inner/ok.bin resolves outside inner/";
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace meo
