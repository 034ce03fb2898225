// Test helper for the Blender import check (tests/blender/gltf_import_check.py): reads a motion
// (any format meo reads), writes it as GLB and writes meo's forward-kinematics joint positions
// (metres, glTF axes: Y up) for up to 120 evenly spaced frames as JSON.
// Usage: gltf_fk_dump IN OUT.glb OUT.json
//        gltf_fk_dump --compare A B: the largest world-position difference of the joints A and B
//        share by name, over every frame (both read by meo; for a file another program wrote).
#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "meo/core/fk.hpp"
#include "meo/core/io/motion_file.hpp"

namespace {

int compare(const char* a_path, const char* b_path) {
  auto a = meo::read_motion_file(a_path);
  auto b = meo::read_motion_file(b_path);
  if (!a || !b) {
    std::fprintf(stderr, "%s\n", (!a ? a : b).status().message().c_str());
    return 1;
  }
  if (a->frame_count() != b->frame_count() || a->fps() != b->fps()) {
    std::fprintf(stderr, "%s: %d frames at %g fps, %s: %d at %g\n", a_path, a->frame_count(), a->fps(), b_path,
                 b->frame_count(), b->fps());
    return 1;
  }
  double worst = 0;
  int shared = 0;
  meo::WorldPose pa, pb;
  for (int f = 0; f < a->frame_count(); ++f) {
    meo::compute_world_pose(*a, f, &pa);
    meo::compute_world_pose(*b, f, &pb);
    shared = 0;
    for (int j = 0; j < a->joint_count(); ++j) {
      const int k = b->skeleton().find(a->skeleton().joint(j).name);
      if (k < 0) continue;
      ++shared;
      worst = std::max(worst, (pa.positions[static_cast<size_t>(j)] - pb.positions[static_cast<size_t>(k)]).norm());
    }
  }
  std::printf("meo: %s read back: %d of %d joints shared, %d frames, max position difference %.4f mm\n", b_path, shared,
              a->joint_count(), a->frame_count(), worst * 1e3);
  return shared == a->joint_count() && worst < 1e-3 ? 0 : 1;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc == 4 && std::string(argv[1]) == "--compare") return compare(argv[2], argv[3]);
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
