// Structure-aware libFuzzer target for the glTF reader (docs/LIMITS.md): the fuzzer's bytes are not
// the file but the choices that build one with tests/support/gltf_forge.hpp, so nearly every input is
// a well-formed glTF that reaches the skeleton and animation code: node trees, names with line breaks
// and braces, extras layouts ("Xrotation Xrotation ..."), End Site flags, deep extras nesting, skins,
// samplers of every interpolation sharing accessors, sparse accessors and absurd magnitudes.
// Whatever the reader accepts must write as BVH and as glTF, and read back from both.
#include <fuzzer/FuzzedDataProvider.h>

#include <cstdint>
#include <cstdio>
#include <string>
#include <vector>

#include "gltf_forge.hpp"
#include "meo/core/bvh/bvh_reader.hpp"
#include "meo/core/bvh/bvh_writer.hpp"
#include "meo/core/gltf/gltf_reader.hpp"
#include "meo/core/gltf/gltf_writer.hpp"
#include "meo/core/limits.hpp"

namespace {

const char* const kNames[] = {
    "hips", "", "spine", "a\nMOTION\nFrames: 1", "{x}", " pad ", "hips", "hips_End", "\t", "l\r", "ok_name", "x_End2"};
const char* const kChannels[] = {"Xposition", "Yposition", "Zposition", "Xrotation",
                                 "Yrotation", "Zrotation", "bogus",     ""};
const char* const kPaths[] = {"translation", "rotation", "scale", "weights"};
const char* const kInterp[] = {"LINEAR", "STEP", "CUBICSPLINE", "LINEAR"};
const double kMagnitudes[] = {0.0, 1.0, -0.5, 0.2, 1e-300, 1e8, 1e9, 3e38, 1e300, 1e308, -1e308};

double pick_value(FuzzedDataProvider& in) {
  if (in.ConsumeBool()) return in.PickValueInArray(kMagnitudes);
  return in.ConsumeFloatingPointInRange<double>(-10.0, 10.0);
}

nlohmann::json nested(int depth) {
  nlohmann::json j = nlohmann::json::array();
  for (int i = 0; i < depth; ++i) j = nlohmann::json::array({j});
  return j;
}

std::string forge(FuzzedDataProvider& in) {
  meo::testing::GltfForge g;
  const int nodes = in.ConsumeIntegralInRange(1, 24);
  for (int i = 0; i < nodes; ++i) {
    const int parent = i == 0 ? -1 : in.ConsumeIntegralInRange(-1, i - 1);
    const int n = g.add_node(in.PickValueInArray(kNames), parent);
    nlohmann::json& node = g.node(n);
    if (in.ConsumeBool()) node["translation"] = {pick_value(in), pick_value(in), pick_value(in)};
    if (in.ConsumeBool()) node["rotation"] = {pick_value(in), pick_value(in), pick_value(in), pick_value(in)};
    if (in.ConsumeProbability<float>() < 0.15f) {
      const double s = pick_value(in);
      node["scale"] = {s, in.ConsumeBool() ? s : pick_value(in), s};
    }
    if (in.ConsumeBool()) {
      nlohmann::json meo = nlohmann::json::object();
      if (in.ConsumeBool()) {
        std::string channels;
        for (int k = in.ConsumeIntegralInRange(0, 8); k > 0; --k)
          channels += std::string(channels.empty() ? "" : " ") + in.PickValueInArray(kChannels);
        meo["channels"] = channels;
      }
      if (in.ConsumeBool()) meo["end_site"] = in.ConsumeBool();
      node["extras"] = {{"meo", meo}};
    }
    if (in.ConsumeProbability<float>() < 0.05f) node["extras"]["deep"] = nested(in.ConsumeIntegralInRange(1, 300));
  }
  if (in.ConsumeProbability<float>() < 0.3f) {
    std::vector<int> joints;
    for (int k = in.ConsumeIntegralInRange(1, nodes); k > 0; --k)
      joints.push_back(in.ConsumeIntegralInRange(0, nodes - 1));
    g.add_skin(joints);
  }
  std::vector<int> scalars, vec3s, vec4s;
  for (int a = in.ConsumeIntegralInRange(0, 4); a > 0; --a) {
    const int keys = in.ConsumeIntegralInRange(1, 40);
    const double fps = in.PickValueInArray({30.0, 60.0, 24.0, 0.5, 1e5});
    std::vector<float> t = meo::testing::key_times(keys, fps);
    if (in.ConsumeProbability<float>() < 0.1f && keys > 1) std::swap(t[0], t[1]);
    scalars.push_back(g.add_accessor(t, "SCALAR"));
    const int per_key = in.ConsumeBool() ? 1 : 3;
    std::vector<float> v3, v4;
    for (int k = 0; k < keys * per_key; ++k) {
      for (int c = 0; c < 3; ++c) v3.push_back(static_cast<float>(pick_value(in)));
      for (int c = 0; c < 4; ++c) v4.push_back(static_cast<float>(in.ConsumeFloatingPointInRange<double>(-1, 1)));
    }
    vec3s.push_back(g.add_accessor(v3, "VEC3"));
    vec4s.push_back(g.add_accessor(v4, "VEC4"));
    if (in.ConsumeProbability<float>() < 0.1f) {  // an accessor claiming more elements than its view holds
      scalars.push_back(g.alias_accessor(scalars.back(), in.ConsumeIntegralInRange<int64_t>(0, 1 << 20)));
    }
    if (in.ConsumeProbability<float>() < 0.1f) {         // a sparse override of the last VEC3 accessor
      const int idx = g.add_accessor({0.0f}, "SCALAR");  // before taking a reference into the array
      nlohmann::json& acc = g.json()["accessors"][static_cast<size_t>(vec3s.back())];
      acc["sparse"] = {
          {"count", 1},
          {"indices",
           {{"bufferView", g.json()["accessors"][static_cast<size_t>(idx)]["bufferView"]},
            {"componentType", in.PickValueInArray({5121, 5123, 5125})}}},
          {"values", {{"bufferView", g.json()["accessors"][static_cast<size_t>(vec3s.back())]["bufferView"]}}}};
    }
  }
  if (!scalars.empty()) {
    for (int c = in.ConsumeIntegralInRange(0, 12); c > 0; --c) {
      const std::string path = in.PickValueInArray(kPaths);
      const int input = scalars[in.ConsumeIntegralInRange<size_t>(0, scalars.size() - 1)];
      const auto& outs = path == "rotation" ? vec4s : vec3s;
      const int output = outs[in.ConsumeIntegralInRange<size_t>(0, outs.size() - 1)];
      const int sampler = g.add_sampler(input, output, in.PickValueInArray(kInterp));
      g.add_channel(sampler, in.ConsumeIntegralInRange(0, nodes - 1), path);
    }
  }
  return g.text();
}

}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  meo::Limits l = meo::limits();
  l.frames = 20000;
  l.joints = 300;
  l.frame_joints = 200000;
  l.animation_keys = 100000;
  (void)meo::set_limits(l);
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  FuzzedDataProvider in(data, size);
  const std::string text = forge(in);
  auto m = meo::read_gltf_memory(text, {}, "forged.gltf");
  if (!m.ok()) return 0;
  // What meo reads, meo writes and reads back: as BVH, and as glTF.
  const auto fail = [&](const char* step, const meo::Status& st) {
    std::fprintf(stderr, "gltf_struct_fuzz: %s failed: %s\n--- the forged file ---\n%s\n", step, st.message().c_str(),
                 text.substr(0, 4000).c_str());
    __builtin_trap();
  };
  auto bvh = meo::write_bvh_text(*m);
  if (!bvh.ok()) fail("writing BVH", bvh.status());
  auto from_bvh = meo::read_bvh_string(*bvh, {}, "rewritten.bvh");
  if (!from_bvh.ok()) fail("reading the BVH back", from_bvh.status());
  if (from_bvh->joint_count() != m->joint_count()) fail("the BVH's joint count", meo::InvalidArgument("differs"));
  auto gltf = meo::write_gltf_bytes(*m, {});
  if (!gltf.ok()) fail("writing glTF", gltf.status());
  auto from_gltf = meo::read_gltf_memory(*gltf, {}, "rewritten.gltf");
  if (!from_gltf.ok()) fail("reading the glTF back", from_gltf.status());
  if (from_gltf->joint_count() != m->joint_count()) fail("the glTF's joint count", meo::InvalidArgument("differs"));
  return 0;
}
