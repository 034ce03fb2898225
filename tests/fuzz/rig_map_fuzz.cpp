// libFuzzer target for the JSON rig map reader (parse_rig_map_json): any input gives a map or an
// error, never a crash, an uncaught exception or a hang; a map that parses resolves against a
// skeleton (or fails with a status) without a crash. With MEO_FUZZ_SEED_DIR set, the built-in maps
// are first written there as JSON seeds (tests/fuzz/run_rig_map_fuzz.sh).
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "meo/core/rig/canonical_body.hpp"
#include "meo/core/rig/rig_map.hpp"
#include "meo/core/skeleton.hpp"

namespace {

// A skeleton named the way the "cc" map's first candidates are, so parsed maps can resolve.
meo::Skeleton make_skeleton() {
  meo::Skeleton s;
  const meo::RigMap* cc = &meo::builtin_rig_maps().front();
  int previous = -1;
  for (size_t c = 0; c < cc->candidates.size(); ++c) {
    meo::Joint j;
    j.name = cc->candidates[c].empty() ? "unmapped_" + std::to_string(c) : cc->candidates[c].front();
    j.parent = previous;
    j.offset = meo::Vec3(0, 0.1, 0);
    j.channels = {meo::Channel::kZrot, meo::Channel::kXrot, meo::Channel::kYrot};
    previous = s.add_joint(j);
  }
  return s;
}

}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  const char* dir = std::getenv("MEO_FUZZ_SEED_DIR");
  if (!dir) return 0;
  for (const meo::RigMap& m : meo::builtin_rig_maps()) {
    nlohmann::json joints = nlohmann::json::object();
    for (size_t c = 0; c < m.candidates.size(); ++c) {
      if (!m.candidates[c].empty()) joints[meo::canonical::kNames[c]] = m.candidates[c];
    }
    nlohmann::json doc = {{"format", "meo-rig-map"}, {"version", 1}, {"name", m.name}, {"joints", joints}};
    std::ofstream(std::string(dir) + "/builtin_" + m.name + ".json") << doc.dump(1);
  }
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const meo::Skeleton skeleton = make_skeleton();
  const std::string text(reinterpret_cast<const char*>(data), size);
  auto map = meo::parse_rig_map_json(text, "fuzz.json");
  if (!map.ok()) {
    if (map.status().message().rfind("fuzz.json: ", 0) != 0) __builtin_trap();  // errors name the file
    return 0;
  }
  auto resolved = meo::resolve_rig_map(*map, skeleton);
  if (resolved.ok()) {
    for (int j : resolved->source_joint) {
      if (j < -1 || j >= skeleton.joint_count()) __builtin_trap();
    }
  }
  return 0;
}
