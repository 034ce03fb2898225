// The training data for the diffusion infill (docs/DIFFUSION.md, "The training data"): clips of a split of
// ../shared/data/mocap/MANIFEST.tsv, imported and retargeted to the canonical body, resampled to
// 20 fps, cut into overlapping 60-frame windows, each also mirrored left/right, canonicalised (root
// at the origin and facing +Z at the window's first frame) and normalised per channel.
//
// Per frame, 137 channels: root position (3, window frame), root rotation (6D: the first two
// columns of the matrix), the 21 other joints' local rotations (6D each), left/right foot contact
// (2, 0 or 1). On disk: `dataset.json` (format "meo-dataset", version 1: layout, normalisation,
// the files used, counts) and raw little-endian float32 shards of windows x frames x channels.
// Never reads the `eval-only` split; the normalisation of a holdout set is the train set's.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "meo/core/motion.hpp"
#include "meo/core/status.hpp"

namespace meo::diffusion {

constexpr int kRootChannels = 3 + 6;  // root position and rotation, the first channels
constexpr int kChannels = kRootChannels + 21 * 6 + 2;
// The first of a joint's 6 rotation channels (joints 1-21; the pelvis's are the root's).
constexpr int joint_channel(int joint) { return kRootChannels + 6 * (joint - 1); }

struct ManifestEntry {
  std::string path;  // relative to the manifest's folder
  std::string rig;
  double true_fps = 0;
  std::string split;
};

Expected<std::vector<ManifestEntry>> read_manifest(const std::string& manifest_path);

// One window of a canonical motion as channels (frames x kChannels, row-major), unnormalised.
// `mirror` reflects it left/right first. Contacts come from the body's foot heights and speeds.
std::vector<float> window_features(const Motion& canonical_20fps, int first, int frames, bool mirror);

// Where window_features puts a window: its first frame's root on the floor at the origin, facing +Z.
struct WindowFrame {
  double heading = 0;  // radians about +Y of the first frame's facing
  Vec3 origin = Vec3::Zero();
};
WindowFrame window_frame(const Motion& canonical, int first);
// Undoes the canonicalisation of a motion made by motion_from_features: back where `frame` was.
void place_in_world(const WindowFrame& frame, Motion* motion);

// The inverse: a canonical motion (22 joints) from unnormalised channels, with `skeleton`'s bones.
Motion motion_from_features(const std::vector<float>& features, int frames, const Skeleton& canonical_skeleton,
                            double fps);

struct DatasetOptions {
  std::string manifest;  // .../MANIFEST.tsv
  std::string split = "train";
  std::string output_dir;  // created if missing
  double fps = 20;
  int window = 60;
  int stride = 20;
  bool mirror = true;
  // Each file also played at these speeds (resampled, then read as fps again): 1.25 is a quarter
  // faster. Augments the small train split with plausible faster and slower takes.
  std::vector<double> speeds = {1.0};
  int max_files = 0;               // 0: all files of the split
  std::string normalisation_from;  // another dataset.json whose mean/std to use (holdout sets)
  int windows_per_shard = 1024;
  std::function<void(const std::string&)> progress;  // one line per file
};

struct DatasetSummary {
  int files = 0, windows = 0, shards = 0;
  double seconds_of_motion = 0;
  std::vector<std::string> skipped;  // files that could not be used, with why
};

Expected<DatasetSummary> build_dataset(const DatasetOptions& options);

// A built dataset, read back (for the trainer and tests).
struct Dataset {
  int frames = 0, channels = 0, windows = 0;
  double fps = 0;
  std::vector<float> mean, std;
  std::vector<float> data;  // normalised, windows x frames x channels
  std::vector<std::string> files;
};

Expected<Dataset> load_dataset(const std::string& dir);

}  // namespace meo::diffusion
