// libFuzzer target for the FBX reader inside libmeo_fbx.so (meo/fbx/assimp_reader.hpp, linked here
// directly): the pre-scan of the records and then Assimp on its big-stack thread (docs/LIMITS.md,
// "FBX files"). Any input must give a motion or an error, never a crash, a hang or an unbounded
// allocation. With MEO_FUZZ_SEED_DIR set, LLVMFuzzerInitialize writes seeds made by the test
// generator (tests/core/io/fbx_test_files.hpp) into that folder: small chains in ASCII and binary
// FBX, chains past the fuzzer's node_depth, deep record nesting, many curves and keys.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <fstream>
#include <string>

#include "fbx_test_files.hpp"
#include "meo/core/limits.hpp"
#include "meo/fbx/assimp_reader.hpp"

namespace {

void write_seeds(const std::string& dir) {
  using namespace meo::fbx_test;
  struct Chain {
    int depth, animated, keys, links;
  };
  int n = 0;
  for (Chain c : {Chain{2, 1, 2, 1}, Chain{5, 3, 7, 1}, Chain{12, 12, 30, 1}, Chain{150, 1, 2, 1}, Chain{20, 1, 2, 2},
                  Chain{6, 6, 400, 1}}) {
    for (bool binary : {false, true}) {
      const std::string bytes = binary ? binary_chain(c.depth, c.animated, c.keys, c.links)
                                       : ascii_chain(c.depth, c.animated, c.keys, c.links);
      std::ofstream(dir + "/seed" + std::to_string(n++) + (binary ? ".bin.fbx" : ".fbx"), std::ios::binary) << bytes;
    }
  }
  std::ofstream(dir + "/nest.bin.fbx", std::ios::binary) << binary_nesting(300);
  std::ofstream(dir + "/nest.fbx", std::ios::binary) << ascii_nesting(300);
}

}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  // Small bounds so a hostile count is refused quickly rather than allocated.
  meo::Limits l = meo::limits();
  l.frames = 20000;
  l.joints = 300;
  l.frame_joints = 200000;
  l.node_depth = 100;
  l.animation_keys = 200000;
  (void)meo::set_limits(l);
  const char* dir = std::getenv("MEO_FUZZ_SEED_DIR");
  if (dir != nullptr) write_seeds(dir);
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string bytes(reinterpret_cast<const char*>(data), size);
  auto m = meo::fbx::read_fbx_memory_with_assimp(bytes, "fuzz.fbx", {});
  if (m.ok()) {
    if (m->joint_count() < 1 || m->joint_count() > 300 || m->frame_count() < 1) __builtin_trap();
    for (int j = 0; j < m->joint_count(); ++j) {
      if (!m->skeleton().joint(j).offset.allFinite()) __builtin_trap();
    }
  }
  return 0;
}
