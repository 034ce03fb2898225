// Import costs on real clips: BVH parse, FK, retarget to the canonical body, BVH write.
// Prints milliseconds and frames per second per stage, and each stage's share, for one file
// per rig. Usage: import_bench [MOCAP_DIR]
#include <chrono>
#include <cstdio>
#include <string>

#include "meo/core/bvh/bvh_reader.hpp"
#include "meo/core/bvh/bvh_writer.hpp"
#include "meo/core/fk.hpp"
#include "meo/core/rig/retarget.hpp"

namespace {

double ms_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace

int main(int argc, char** argv) {
  const std::string dir = argc > 1 ? argv[1] : MEO_MOCAP_DIR;
  const char* files[] = {"cmu-cc/001_01.bvh", "cmu-daz/martial/03.bvh", "cmu-mb/01_01.bvh",
                         "bandai-eval/dataset-1_dance-short_normal_001.bvh"};
  std::printf("%-48s %7s %6s | %9s %9s %9s %9s | %s\n", "file", "frames", "joints", "parse ms", "fk ms", "retgt ms",
              "write ms", "retarget frames/s, share of total");
  for (const char* f : files) {
    const std::string path = dir + "/" + f;
    auto t0 = std::chrono::steady_clock::now();
    auto m = meo::read_bvh_file(path);
    const double parse = ms_since(t0);
    if (!m) {
      std::printf("%s: %s\n", f, m.status().message().c_str());
      return 1;
    }
    t0 = std::chrono::steady_clock::now();
    auto pos = meo::compute_world_positions(*m, 0, m->frame_count());
    const double fk = ms_since(t0);
    t0 = std::chrono::steady_clock::now();
    auto r = meo::retarget_to_canonical(*m);
    const double rt = ms_since(t0);
    t0 = std::chrono::steady_clock::now();
    const std::string text = meo::write_bvh_string(*m);
    const double wr = ms_since(t0);
    const double total = parse + fk + rt + wr;
    std::printf("%-48s %7d %6d | %9.1f %9.1f %9.1f %9.1f | %.0f, %.0f%%\n", f, m->frame_count(), m->joint_count(),
                parse, fk, rt, wr, m->frame_count() / (rt / 1000.0), 100.0 * rt / total);
    (void)pos;
  }
  return 0;
}
