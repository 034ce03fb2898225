// Test helper: the rows of ../shared/data/mocap/MANIFEST.tsv.
#pragma once

#include <string>
#include <vector>

namespace meo::test {

struct ManifestRow {
  std::string path;  // absolute
  std::string rig;
  int frames = 0;
  double true_fps = 0;
  std::string split;
  std::string description;
};

// Directory holding MANIFEST.tsv (MEO_MOCAP_DIR at build time).
std::string mocap_dir();
std::vector<ManifestRow> read_manifest();
// Absolute path of a file relative to the mocap dir.
std::string mocap_file(const std::string& relative);

}  // namespace meo::test
