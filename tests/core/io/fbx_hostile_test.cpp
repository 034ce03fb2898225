// Hostile FBX files through the module libmeo_fbx.so (docs/LIMITS.md, "FBX files"), written here
// (tests/core/io/fbx_test_files.hpp) as ASCII and as binary FBX: Model chains 1,500 and 10,000 deep
// and records nested 100,000 deep are refused by the pre-scan naming node_depth, read on a thread
// with a 1 MiB stack (Assimp recursed per level and crashed there); a chain within raised limits
// reads on that stack because Assimp runs on its own; a Model linked twice per level, too many
// keys and arrays longer than their data are refused before Assimp allocates them.
#include <gtest/gtest.h>
#include <pthread.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <functional>

#include "fbx_test_files.hpp"
#include "meo/core/io/fbx_reader.hpp"
#include "meo/core/limits.hpp"

namespace meo {
namespace {

using fbx_test::ascii_chain;
using fbx_test::binary_chain;

// Files go to a fresh folder, or to $MEO_FBX_HOSTILE_DIR when set (kept there, for the CLI).
std::string write(const std::string& name, const std::string& bytes) {
  static const std::string dir = [] {
    const char* keep = std::getenv("MEO_FBX_HOSTILE_DIR");
    if (keep != nullptr && *keep) return std::string(keep);
    char tmpl[] = "/tmp/meo_fbx_hostile_test_XXXXXX";
    const char* d = ::mkdtemp(tmpl);
    return std::string(d ? d : "/tmp");
  }();
  const std::string path = dir + "/" + name;
  std::ofstream(path, std::ios::binary) << bytes;
  return path;
}

void on_small_stack(const std::function<void()>& body) {
  pthread_attr_t attr;
  ASSERT_EQ(pthread_attr_init(&attr), 0);
  ASSERT_EQ(pthread_attr_setstacksize(&attr, 1 << 20), 0);
  pthread_t thread;
  auto run = [](void* arg) -> void* {
    (*static_cast<const std::function<void()>*>(arg))();
    return nullptr;
  };
  ASSERT_EQ(pthread_create(&thread, &attr, run, const_cast<std::function<void()>*>(&body)), 0);
  pthread_join(thread, nullptr);
  pthread_attr_destroy(&attr);
}

class FbxHostile : public ::testing::Test {
 protected:
  void TearDown() override { reset_limits(); }
};

// Read on a 1 MiB stack: refused with `code`, naming the file and `words`, within 5 s.
void expect_refused(const std::string& path, StatusCode code, const std::string& words) {
  on_small_stack([&] {
    const auto start = std::chrono::steady_clock::now();
    auto r = read_fbx_file(path);
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    ASSERT_FALSE(r.ok()) << path << " was read";
    EXPECT_EQ(r.status().code(), code) << r.status().message();
    EXPECT_NE(r.status().message().find(path), std::string::npos) << r.status().message();
    EXPECT_NE(r.status().message().find(words), std::string::npos) << r.status().message();
    EXPECT_LT(seconds, 5.0) << path;
  });
}

TEST_F(FbxHostile, SmallChainsReadInBothEncodings) {
  for (bool binary : {false, true}) {
    const std::string path = write(binary ? "small.bin.fbx" : "small.fbx", binary ? binary_chain(3) : ascii_chain(3));
    on_small_stack([&] {
      auto r = read_fbx_file(path);
      ASSERT_TRUE(r.ok()) << r.status().message();
      EXPECT_EQ(r->joint_count(), 3);
      EXPECT_EQ(r->frame_count(), 31);
      EXPECT_EQ(r->skeleton().joint(2).name, "J2");
    });
  }
}

TEST_F(FbxHostile, DeepChainsAreRefusedNamingNodeDepth) {
  for (int depth : {1500, 10'000}) {
    expect_refused(write("chain" + std::to_string(depth) + ".fbx", ascii_chain(depth)), StatusCode::kOutOfRange,
                   "past the node_depth limit of 1000");
    expect_refused(write("chain" + std::to_string(depth) + ".bin.fbx", binary_chain(depth)), StatusCode::kOutOfRange,
                   "past the node_depth limit of 1000");
  }
}

TEST_F(FbxHostile, DeepRecordNestingIsRefusedNamingNodeDepth) {
  expect_refused(write("nest.bin.fbx", fbx_test::binary_nesting(100'000)), StatusCode::kOutOfRange,
                 "FBX records nest too deeply");
  expect_refused(write("nest.fbx", fbx_test::ascii_nesting(100'000)), StatusCode::kOutOfRange,
                 "FBX scopes nest too deeply");
}

// Within raised limits a 1,500-deep chain reads although the caller's stack is 1 MiB: Assimp runs
// on a thread with a stack sized from the pre-scan.
TEST_F(FbxHostile, DeepChainReadsOnASmallStackWhenTheLimitsAreRaised) {
  ASSERT_TRUE(set_limit("node_depth", 2000).ok());
  ASSERT_TRUE(set_limit("joints", 2000).ok());
  for (bool binary : {false, true}) {
    const std::string path =
        write(binary ? "raised.bin.fbx" : "raised.fbx", binary ? binary_chain(1500) : ascii_chain(1500));
    on_small_stack([&] {
      auto r = read_fbx_file(path);
      ASSERT_TRUE(r.ok()) << r.status().message();
      EXPECT_EQ(r->joint_count(), 1500);
    });
  }
}

// Each Model linked twice to its parent: Assimp would make 2^40 nodes.
TEST_F(FbxHostile, ModelsLinkedTwicePerLevelAreRefusedNamingJoints) {
  expect_refused(write("twice.fbx", ascii_chain(40, 1, 2, 2)), StatusCode::kOutOfRange, "past the joints limit");
  expect_refused(write("twice.bin.fbx", binary_chain(40, 1, 2, 2)), StatusCode::kOutOfRange, "past the joints limit");
}

// Found by fbx_fuzz (6.4 GB and 23 s in Assimp for 4.7 KB): the chain linked twice per level, with
// its link to the scene's root damaged so that the pre-scan's walk from the root saw no Model while
// Assimp's tokenizer still read the link. Paths above every Model are counted, root link or not.
TEST_F(FbxHostile, ModelsLinkedTwicePerLevelWithADamagedRootLinkAreRefused) {
  std::string text = ascii_chain(40, 1, 2, 2);
  const std::string link = "C: \"OO\", 1000, 0\n";
  const size_t at = text.find(link);
  ASSERT_NE(at, std::string::npos);
  text.replace(at, link.size(), "C: \"OO\", 1000, 0C \n\t\":OO\", 1000, 0\n");
  expect_refused(write("twice_damaged.fbx", text), StatusCode::kOutOfRange, "past the joints limit");
}

// Found by fbx_fuzz: a chain whose last Model is an animation stack's remains (no type, its take's
// name, a LocalStop) trips an internal check of Debian's Assimp (built with ai_assert on), whose
// handler aborted the process. meo's handler (src/fbx/assimp_assert.cpp) makes it a failed read.
std::string assimp_assert_file() {
  std::string t = "FBXHeaderExtension:  {\n\tFBXVersion: 7400\n}\nGlobalSettings:  {\n\tProperties70:  {\n\t}\n}\n";
  t += "Objects:  {\n";
  for (int i = 0; i < 9; ++i)
    t += "\tModel: " + std::to_string(1000 + i) + ", \"Model::J" + std::to_string(i) +
         "\", \"LimbNode\" {\n\t\tProperties70:  {\n\t\t}\n\t}\n";
  t += "\tModel: 1009, \"Model::J9::Take 001\", \"\" {\n\t\tProperties70:  {\n"
       "\t\t\tP: \"LocalStop\", \"KTime\", \"Time\", \"\", 46186158000\n}\t\t}\n";
  t += "\tAnimationLayer: 2, \"AnimLayer::BaseLayer\", \"\" {\n\t}\n";
  t += "\tAnimationCurveNode: 500000, \"AnimCurveNode::R\", \"\" {\n\t\tProperties70:  {\n\t\t}\n\t}\n";
  t += "\tAnimationCurve: 700000, \"AnimCurve::\", \"\" {\n\t\tKeyTime: *2 {\n\t\t\ta: 0,46186158000\n\t\t}\n"
       "\t\tKeyValueFloat: *2 {\n\t\t\ta: 0,90\n\t\t}\n\t\tKeyAttrFlags: *1 {\n\t\t\ta: 8452\n\t\t}\n"
       "\t\tKeyAttrDataFloat: *4 {\n\t\t\ta: 0,0,0,0\n\t\t}\n\t\tKeyAttrRefCount: *1 {\n\t\t\ta: 2\n\t\t}\n\t}\n}\n";
  t += "Connections:  {\n\tC: \"OO\", 1000, 0\n";
  for (int i = 1; i < 10; ++i) t += "\tC: \"OO\", " + std::to_string(1000 + i) + ", " + std::to_string(999 + i) + "\n";
  return t + "}\n";
}

TEST_F(FbxHostile, AnInternalCheckOfAssimpIsAFailedReadNotAnAbort) {
  const std::string path = write("assimp_assert.fbx", assimp_assert_file());
  auto r = read_fbx_file(path);
  ASSERT_FALSE(r.ok()) << path << " was read";
  EXPECT_NE(r.status().message().find(path), std::string::npos) << r.status().message();
  EXPECT_NE(r.status().message().find("internal check of Assimp failed"), std::string::npos) << r.status().message();
  // The process goes on: a good file still reads after it.
  EXPECT_TRUE(read_fbx_file(write("after_assert.fbx", ascii_chain(3, 1, 2))).ok());
}

TEST_F(FbxHostile, TooManyKeysAreRefusedNamingAnimationKeys) {
  ASSERT_TRUE(set_limit("animation_keys", 100).ok());
  expect_refused(write("keys.fbx", ascii_chain(4, 4, 50)), StatusCode::kOutOfRange,
                 "past the animation_keys limit of 100");
  expect_refused(write("keys.bin.fbx", binary_chain(4, 4, 50)), StatusCode::kOutOfRange,
                 "past the animation_keys limit of 100");
  reset_limits();
  EXPECT_TRUE(read_fbx_file(write("keys_ok.fbx", ascii_chain(4, 4, 50))).ok());
}

TEST_F(FbxHostile, ArraysLongerThanTheirDataAreRefused) {
  std::string text = ascii_chain(3);
  const std::string from = "KeyTime: *2 {";
  text.replace(text.find(from), from.size(), "KeyTime: *2000000000 {");
  expect_refused(write("long_array.fbx", text), StatusCode::kParseError, "declares 2000000000 values but holds 2");
  // Binary: 2^30 + 1 floats whose 32-bit byte count wraps to the 4 bytes stored.
  using namespace fbx_test;
  BinaryWriter w;
  header(w);
  std::string wrapped("f", 1);
  for (uint32_t v : {(1u << 30) + 1, 0u, 4u}) wrapped.append(reinterpret_cast<const char*>(&v), 4);
  wrapped.append(4, '\0');
  w.open("Objects", {});
  w.leaf("Geometry", {Raw(wrapped)});
  w.close();
  expect_refused(write("wrapped_array.bin.fbx", w.finish()), StatusCode::kParseError, "but stores 4 bytes");
}

// A binary chain whose last curve holds `v` at key 7: a value of -2.8e19 degrees (found by the FBX
// fuzzer: Assimp's converter adds a key per 180 degrees of a step, allocated 2 GiB and ran out of
// memory after minutes) and a NaN are refused before Assimp reads the file.
std::string with_curve_value(float v) {
  std::string bytes = binary_chain(6, 6, 400);
  const size_t at = bytes.rfind("KeyValueFloat");
  EXPECT_NE(at, std::string::npos);
  const size_t data = at + std::string("KeyValueFloat").size() + 1 + 12;  // type, count, encoding, length
  std::memcpy(&bytes[data + 7 * sizeof(float)], &v, sizeof(float));
  return bytes;
}

// The same in ASCII: the first value of the last curve's "a:" replaced by `v`.
std::string ascii_with_curve_value(const std::string& v) {
  std::string text = ascii_chain(6, 6, 400);
  const size_t a = text.find("a:", text.rfind("KeyValueFloat"));
  EXPECT_NE(a, std::string::npos);
  size_t from = a + 2;
  while (text[from] == ' ') ++from;
  text.replace(from, text.find(',', from) - from, v);
  return text;
}

TEST_F(FbxHostile, CurveValuesAssimpWouldSubdivideWithoutEndAreRefused) {
  EXPECT_TRUE(read_fbx_file(write("curve_ok.fbx", ascii_with_curve_value("45"))).ok());
  expect_refused(write("curve_huge.fbx", ascii_with_curve_value("-2.8e19")), StatusCode::kOutOfRange,
                 "the FBX animation curves hold too many keys");
  expect_refused(write("curve_nan.fbx", ascii_with_curve_value("nan")), StatusCode::kParseError, "not finite");
  EXPECT_TRUE(read_fbx_file(write("curve_ok.bin.fbx", with_curve_value(45.0F))).ok());
  expect_refused(write("curve_huge.bin.fbx", with_curve_value(-2.8e19F)), StatusCode::kOutOfRange,
                 "the FBX animation curves hold too many keys");
  expect_refused(write("curve_nan.bin.fbx", with_curve_value(std::nanf(""))), StatusCode::kParseError, "not finite");
}

}  // namespace
}  // namespace meo
