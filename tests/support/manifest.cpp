#include "manifest.hpp"

#include <fstream>
#include <sstream>
#include <stdexcept>

namespace meo::test {

std::string mocap_dir() { return MEO_MOCAP_DIR; }

std::string mocap_file(const std::string& relative) { return mocap_dir() + "/" + relative; }

std::vector<ManifestRow> read_manifest() {
  std::ifstream in(mocap_dir() + "/MANIFEST.tsv");
  if (!in) throw std::runtime_error("cannot open " + mocap_dir() + "/MANIFEST.tsv");
  std::vector<ManifestRow> rows;
  std::string line;
  std::getline(in, line);  // header
  while (std::getline(in, line)) {
    if (line.empty()) continue;
    std::vector<std::string> f;
    std::stringstream ss(line);
    std::string cell;
    while (std::getline(ss, cell, '\t')) f.push_back(cell);
    if (f.size() < 10) continue;
    ManifestRow r;
    r.path = mocap_file(f[0]);
    r.rig = f[1];
    r.frames = std::stoi(f[3]);
    r.true_fps = std::stod(f[5]);
    r.split = f[7];
    r.description = f[9];
    rows.push_back(r);
  }
  return rows;
}

}  // namespace meo::test
