// libFuzzer target for the glTF/GLB reader (include/meo/core/gltf/gltf_reader.hpp): any input must
// give a motion or an error, never a crash, a hang or an unbounded allocation; whatever reads must
// write as glTF and read back. With MEO_FUZZ_SEED_DIR set, LLVMFuzzerInitialize writes seeds made
// by meo's own writer (a small skeleton, as .gltf and .glb) into that folder.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <fstream>
#include <string>
#include <string_view>

#include "meo/core/gltf/gltf_reader.hpp"
#include "meo/core/gltf/gltf_writer.hpp"
#include "meo/core/limits.hpp"

namespace {

meo::Motion seed_motion(int joints, int frames) {
  meo::Skeleton sk;
  for (int j = 0; j < joints; ++j) {
    meo::Joint joint;
    joint.name = "j" + std::to_string(j);
    joint.parent = j - 1;
    joint.offset = meo::Vec3(0, j == 0 ? 1.0 : 0.2, 0.01 * j);
    joint.channels = {meo::Channel::kZrot, meo::Channel::kXrot, meo::Channel::kYrot};
    if (j == 0)
      joint.channels.insert(joint.channels.begin(), {meo::Channel::kXpos, meo::Channel::kYpos, meo::Channel::kZpos});
    if (j == joints - 1) joint.channels.clear(), joint.end_site = true;
    sk.add_joint(joint);
  }
  meo::Motion m(sk, 30, frames);
  for (int f = 0; f < frames; ++f) {
    m.set_root_translation(f, meo::Vec3(0.01 * f, 1, 0));
    for (int j = 0; j + 1 < joints; ++j)
      m.rotation(f, j) = meo::Quat(Eigen::AngleAxisd(0.1 * f + j, meo::Vec3::UnitX()));
  }
  return m;
}

}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  // Small bounds so a hostile count is refused quickly rather than allocated.
  meo::Limits l = meo::limits();
  l.frames = 20000;
  l.joints = 300;
  l.frame_joints = 200000;
  (void)meo::set_limits(l);
  const char* dir = std::getenv("MEO_FUZZ_SEED_DIR");
  if (dir == nullptr) return 0;
  int n = 0;
  for (auto [joints, frames] : {std::pair{2, 1}, std::pair{4, 6}, std::pair{8, 3}}) {
    for (bool binary : {false, true}) {
      meo::GltfWriteOptions o;
      o.binary = binary;
      auto bytes = meo::write_gltf_bytes(seed_motion(joints, frames), o);
      if (bytes.ok())
        std::ofstream(std::string(dir) + "/seed" + std::to_string(n++) + (binary ? ".glb" : ".gltf")) << *bytes;
    }
  }
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  auto m = meo::read_gltf_memory(std::string_view(reinterpret_cast<const char*>(data), size), {}, "fuzz");
  if (m.ok()) {
    meo::GltfWriteOptions o;
    o.binary = size % 2 == 0;
    auto bytes = meo::write_gltf_bytes(*m, o);
    if (!bytes.ok()) __builtin_trap();
    auto again = meo::read_gltf_memory(*bytes, {}, "fuzz-rewritten");
    if (!again.ok() || again->joint_count() != m->joint_count()) __builtin_trap();
  }
  return 0;
}
