// Test helper for the Blender import check (tests/blender/gltf_import_check.py): reads a motion
// (any format meo reads), writes it as GLB and writes meo's forward-kinematics joint positions
// (metres, glTF axes: Y up) for up to 120 evenly spaced frames as JSON.
// Usage: gltf_fk_dump IN OUT.glb OUT.json
#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>

#include "meo/core/fk.hpp"
#include "meo/core/io/motion_file.hpp"

int main(int argc, char** argv) {
  if (argc != 4) {
    std::fprintf(stderr, "usage: gltf_fk_dump IN OUT.glb OUT.json\n");
    return 2;
  }
  auto m = meo::read_motion_file(argv[1]);
  if (!m) {
    std::fprintf(stderr, "%s\n", m.status().message().c_str());
    return 1;
  }
  const meo::Status s = meo::write_motion_file(*m, argv[2]);
  if (!s.ok()) {
    std::fprintf(stderr, "%s\n", s.message().c_str());
    return 1;
  }
  nlohmann::json j;
  j["fps"] = m->fps();
  j["frames"] = m->frame_count();
  for (const auto& joint : m->skeleton().joints()) j["joints"].push_back(joint.name);
  const int step = std::max(1, m->frame_count() / 120);
  meo::WorldPose pose;
  for (int f = 0; f < m->frame_count(); f += step) {
    meo::compute_world_pose(*m, f, &pose);
    nlohmann::json frame = nlohmann::json::array();
    for (const auto& p : pose.positions) frame.push_back({p.x(), p.y(), p.z()});
    j["sampled"].push_back(f);
    j["positions"].push_back(frame);
  }
  std::ofstream(argv[3]) << j.dump();
  return 0;
}
