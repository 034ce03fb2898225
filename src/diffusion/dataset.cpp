#include "meo/diffusion/dataset.hpp"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "meo/core/bvh/bvh_reader.hpp"
#include "meo/core/fk.hpp"
#include "meo/core/query/motion_query.hpp"
#include "meo/core/resample.hpp"
#include "meo/core/rig/canonical_body.hpp"
#include "meo/core/rig/retarget.hpp"

namespace meo::diffusion {
using namespace canonical;
namespace fs = std::filesystem;

namespace {

Quat reflect(const Quat& q) { return Quat(q.w(), q.x(), -q.y(), -q.z()); }

// Heading (rotation about +Y) that turns the body's facing at a frame into +Z.
double heading(const WorldPose& p) {
  Vec3 left = p.positions[kLeftHip] - p.positions[kRightHip];
  left.y() = 0;
  if (left.norm() < 1e-9) return 0;
  const Vec3 fwd = left.normalized().cross(Vec3::UnitY());
  return std::atan2(fwd.x(), fwd.z());
}

void push6(std::vector<float>* out, const Quat& q) {
  const auto r = rot6d_from_quat(q);
  for (double v : r) out->push_back(static_cast<float>(v));
}

std::vector<float> features(const Motion& m, const std::vector<bool>& lc, const std::vector<bool>& rc, int first,
                            int frames, bool mirror) {
  std::vector<float> out;
  out.reserve(static_cast<size_t>(frames) * kChannels);
  Motion w = *clip(m, first, frames);
  std::vector<bool> l(lc.begin() + first, lc.begin() + first + frames),
      r(rc.begin() + first, rc.begin() + first + frames);
  if (mirror) {
    Motion mm = w;
    for (int f = 0; f < frames; ++f) {
      for (int j = 0; j < kJointCount; ++j) mm.rotation(f, j) = reflect(w.rotation(f, canonical::mirror(j)));
      const Vec3 t = w.root_translation(f);
      mm.set_root_translation(f, Vec3(-t.x(), t.y(), t.z()));
    }
    w = mm;
    std::swap(l, r);
  }
  WorldPose p0;
  compute_world_pose(w, 0, &p0);
  const Quat turn(Eigen::AngleAxisd(-heading(p0), Vec3::UnitY()));
  const Vec3 origin(w.root_translation(0).x(), 0, w.root_translation(0).z());
  for (int f = 0; f < frames; ++f) {
    const Vec3 root = turn * (w.root_translation(f) - origin);
    out.push_back(static_cast<float>(root.x()));
    out.push_back(static_cast<float>(root.y()));
    out.push_back(static_cast<float>(root.z()));
    push6(&out, turn * w.rotation(f, 0));
    for (int j = 1; j < kJointCount; ++j) push6(&out, w.rotation(f, j));
    out.push_back(l[static_cast<size_t>(f)] ? 1.0f : 0.0f);
    out.push_back(r[static_cast<size_t>(f)] ? 1.0f : 0.0f);
  }
  return out;
}

std::string layout_text() {
  std::string s = "root_x,root_y,root_z,root_rot6d[6]";
  for (int j = 1; j < kJointCount; ++j) s += std::string(",") + kNames[static_cast<size_t>(j)] + "_rot6d[6]";
  return s + ",left_contact,right_contact";
}

}  // namespace

Expected<std::vector<ManifestEntry>> read_manifest(const std::string& path) {
  std::ifstream in(path);
  if (!in) return IoError(path + ": cannot open the manifest");
  std::string line;
  std::getline(in, line);
  std::vector<std::string> header;
  {
    std::stringstream ss(line);
    std::string c;
    while (std::getline(ss, c, '\t')) header.push_back(c);
  }
  auto col = [&](const char* name) {
    for (size_t i = 0; i < header.size(); ++i) {
      if (header[i] == name) return static_cast<int>(i);
    }
    return -1;
  };
  const int cp = col("path"), cr = col("rig"), cf = col("true_fps"), cs = col("split");
  if (cp < 0 || cf < 0 || cs < 0) return ParseError(path + ": the manifest needs path, true_fps and split columns");
  std::vector<ManifestEntry> out;
  while (std::getline(in, line)) {
    std::vector<std::string> f;
    std::stringstream ss(line);
    std::string c;
    while (std::getline(ss, c, '\t')) f.push_back(c);
    if (static_cast<int>(f.size()) <= std::max({cp, cf, cs})) continue;
    ManifestEntry e;
    e.path = f[static_cast<size_t>(cp)];
    e.rig = cr >= 0 ? f[static_cast<size_t>(cr)] : "";
    e.true_fps = std::atof(f[static_cast<size_t>(cf)].c_str());
    e.split = f[static_cast<size_t>(cs)];
    out.push_back(e);
  }
  return out;
}

std::vector<float> window_features(const Motion& m, int first, int frames, bool mirror) {
  const MotionAnalysis a(m);
  return features(m, a.contacts(kLeftAnkle), a.contacts(kRightAnkle), first, frames, mirror);
}

WindowFrame window_frame(const Motion& m, int first) {
  WindowFrame w;
  WorldPose p;
  compute_world_pose(m, first, &p);
  w.heading = heading(p);
  w.origin = Vec3(m.root_translation(first).x(), 0, m.root_translation(first).z());
  return w;
}

void place_in_world(const WindowFrame& w, Motion* m) {
  const Quat back(Eigen::AngleAxisd(w.heading, Vec3::UnitY()));
  for (int f = 0; f < m->frame_count(); ++f) {
    m->set_root_translation(f, back * m->root_translation(f) + w.origin);
    m->rotation(f, 0) = back * m->rotation(f, 0);
  }
}

Motion motion_from_features(const std::vector<float>& x, int frames, const Skeleton& sk, double fps) {
  Motion m(sk, fps, frames);
  auto six = [&](size_t at) {
    std::array<double, 6> r{};
    for (size_t k = 0; k < 6; ++k) r[k] = x[at + k];
    return quat_from_rot6d(r);
  };
  for (int f = 0; f < frames; ++f) {
    const size_t base = static_cast<size_t>(f) * kChannels;
    m.set_root_translation(f, Vec3(x[base], x[base + 1], x[base + 2]));
    m.rotation(f, 0) = six(base + 3);
    for (int j = 1; j < kJointCount; ++j) m.rotation(f, j) = six(base + 9 + static_cast<size_t>(j - 1) * 6);
  }
  return m;
}

namespace {

Status check_dataset_options(const DatasetOptions& o) {
  if (o.split == "eval-only") return InvalidArgument("dataset: the eval-only split is never used for training data");
  if (o.window < 2 || o.stride < 1 || !(o.fps > 0))
    return InvalidArgument("dataset: window, stride and fps must be positive");
  if (o.speeds.empty()) return InvalidArgument("dataset: no playback speed given");
  for (double v : o.speeds) {
    if (!(v >= 0.25 && v <= 4)) {
      char text[64];
      std::snprintf(text, sizeof text, "dataset: speed %g is outside 0.25-4", v);
      return InvalidArgument(text);
    }
  }
  return Status::Ok();
}

// The windows of one canonical clip at each playback speed (and mirrored), appended to `all`;
// returns their count and adds the seconds played to `seconds`.
int clip_windows(const Motion& body, double body_height, const DatasetOptions& o, std::vector<float>* all,
                 double* seconds) {
  int windows = 0;
  for (double speed : o.speeds) {
    auto m = resample(body, o.fps / speed);
    if (!m.ok() || m->frame_count() < o.window) continue;
    m->set_fps(o.fps);
    const MotionAnalysis a(*m, body_height);
    for (int first = 0; first + o.window <= m->frame_count(); first += o.stride) {
      for (int mirrored = 0; mirrored < (o.mirror ? 2 : 1); ++mirrored) {
        const auto w = features(*m, a.contacts(kLeftAnkle), a.contacts(kRightAnkle), first, o.window, mirrored == 1);
        all->insert(all->end(), w.begin(), w.end());
        ++windows;
      }
    }
    *seconds += m->duration();
  }
  return windows;
}

// One manifest file read, retargeted and cut into windows; a file that cannot be is listed as
// skipped, with the reason.
void add_file(const ManifestEntry& e, const fs::path& root, const DatasetOptions& o, DatasetSummary* summary,
              std::vector<float>* all, std::vector<std::string>* used) {
  BvhReadOptions ro;
  ro.fps_override = e.true_fps;
  auto src = read_bvh_file((root / e.path).string(), ro);
  if (!src.ok()) {
    summary->skipped.push_back(e.path + ": " + src.status().message());
    return;
  }
  auto canon = retarget_to_canonical(*src);
  if (!canon.ok()) {
    summary->skipped.push_back(e.path + ": " + canon.status().message());
    return;
  }
  const int lead = canon->binding.lead_in_frames;
  auto body = clip(canon->motion, lead, canon->motion.frame_count() - lead);
  if (!body.ok()) {
    summary->skipped.push_back(e.path + ": " + body.status().message());
    return;
  }
  double seconds = 0;
  const int windows = clip_windows(*body, canon->binding.body_height, o, all, &seconds);
  if (windows == 0) {
    summary->skipped.push_back(e.path + ": shorter than one window");
    return;
  }
  ++summary->files;
  summary->windows += windows;
  summary->seconds_of_motion += seconds;
  used->push_back(e.path);
  if (o.progress) {
    o.progress(e.path + ": " + std::to_string(std::lround(seconds)) + " s, " + std::to_string(windows) + " windows");
  }
}

// Another dataset's per-channel normalisation (a holdout set uses the train set's).
Status read_normalisation(const std::string& path, std::vector<float>* mean, std::vector<float>* sd) {
  std::ifstream in(path);
  if (!in) return IoError(path + ": cannot open");
  try {
    const auto j = nlohmann::json::parse(in);
    *mean = j.at("mean").get<std::vector<float>>();
    *sd = j.at("std").get<std::vector<float>>();
  } catch (const std::exception& ex) {
    return ParseError(path + ": " + ex.what());
  }
  if (mean->size() != kChannels || sd->size() != kChannels) return ParseError(path + ": wrong channel count");
  return Status::Ok();
}

// This set's per-channel mean and standard deviation (at least 1e-3).
void compute_normalisation(const std::vector<float>& all, std::vector<float>* mean, std::vector<float>* sd) {
  const size_t rows = all.size() / kChannels;
  std::vector<double> s(kChannels, 0.0), s2(kChannels, 0.0);
  for (size_t r = 0; r < rows; ++r) {
    for (size_t c = 0; c < kChannels; ++c) {
      const double v = all[r * kChannels + c];
      s[c] += v;
      s2[c] += v * v;
    }
  }
  for (size_t c = 0; c < kChannels; ++c) {
    const double mu = s[c] / static_cast<double>(rows);
    const double var = std::max(0.0, s2[c] / static_cast<double>(rows) - mu * mu);
    (*mean)[c] = static_cast<float>(mu);
    (*sd)[c] = static_cast<float>(std::max(std::sqrt(var), 1e-3));
  }
}

// The windows in shards of o.windows_per_shard, each written whole (through a temporary file);
// returns the shard list of the header.
Expected<nlohmann::json> write_shards(const DatasetOptions& o, const std::vector<float>& all, DatasetSummary* summary) {
  std::error_code ec;
  const size_t per_window = static_cast<size_t>(o.window) * kChannels;
  nlohmann::json shards = nlohmann::json::array();
  for (int w0 = 0; w0 < summary->windows; w0 += o.windows_per_shard) {
    const int count = std::min(o.windows_per_shard, summary->windows - w0);
    char name[32];
    std::snprintf(name, sizeof name, "shard_%04d.f32", summary->shards);
    const fs::path file = fs::path(o.output_dir) / name;
    const fs::path tmp = file.string() + ".tmp";
    {
      std::ofstream out(tmp, std::ios::binary);
      out.write(reinterpret_cast<const char*>(all.data() + static_cast<size_t>(w0) * per_window),
                static_cast<std::streamsize>(static_cast<size_t>(count) * per_window * sizeof(float)));
      if (!out) return IoError(tmp.string() + ": cannot write");
    }
    fs::rename(tmp, file, ec);
    if (ec) return IoError(file.string() + ": cannot write (" + ec.message() + ")");
    shards.push_back({{"file", name}, {"windows", count}});
    ++summary->shards;
  }
  return shards;
}

// dataset.json: how the set was made, its normalisation, files and shards.
Status write_header(const DatasetOptions& o, const DatasetSummary& summary, const std::vector<std::string>& used,
                    const std::vector<float>& mean, const std::vector<float>& sd, const nlohmann::json& shards) {
  nlohmann::json header = {{"format", "meo-dataset"},
                           {"version", 1},
                           {"split", o.split},
                           {"fps", o.fps},
                           {"frames", o.window},
                           {"stride", o.stride},
                           {"mirrored", o.mirror},
                           {"speeds", o.speeds},
                           {"channels", kChannels},
                           {"layout", layout_text()},
                           {"dtype", "float32-le"},
                           {"normalisation", o.normalisation_from.empty() ? "this set" : o.normalisation_from},
                           {"mean", mean},
                           {"std", sd},
                           {"files", used},
                           {"skipped", summary.skipped},
                           {"windows", summary.windows},
                           {"seconds_of_motion", summary.seconds_of_motion},
                           {"shards", shards}};
  std::ofstream out(fs::path(o.output_dir) / "dataset.json");
  out << header.dump(2) << "\n";
  if (!out) return IoError(o.output_dir + "/dataset.json: cannot write");
  return Status::Ok();
}

}  // namespace

Expected<DatasetSummary> build_dataset(const DatasetOptions& o) {
  if (Status s = check_dataset_options(o); !s.ok()) return s;
  auto manifest = read_manifest(o.manifest);
  if (!manifest.ok()) return manifest.status();
  const fs::path root = fs::path(o.manifest).parent_path();
  DatasetSummary summary;
  std::vector<float> all;
  std::vector<std::string> used;
  for (const ManifestEntry& e : *manifest) {
    if (e.split != o.split) continue;
    if (o.max_files > 0 && summary.files >= o.max_files) break;
    add_file(e, root, o, &summary, &all, &used);
  }
  if (summary.windows == 0)
    return InvalidArgument("dataset: no windows: the split \"" + o.split + "\" has no usable file");

  // Per-channel normalisation: this set's, or another dataset's (a holdout set uses the train set's).
  std::vector<float> mean(kChannels, 0.0f), sd(kChannels, 1.0f);
  if (!o.normalisation_from.empty()) {
    if (Status s = read_normalisation(o.normalisation_from, &mean, &sd); !s.ok()) return s;
  } else {
    compute_normalisation(all, &mean, &sd);
  }
  for (size_t i = 0; i < all.size(); ++i) all[i] = (all[i] - mean[i % kChannels]) / sd[i % kChannels];

  std::error_code ec;
  fs::create_directories(o.output_dir, ec);
  if (ec) return IoError(o.output_dir + ": cannot create (" + ec.message() + ")");
  auto shards = write_shards(o, all, &summary);
  if (!shards.ok()) return shards.status();
  if (Status s = write_header(o, summary, used, mean, sd, *shards); !s.ok()) return s;
  return summary;
}

Expected<Dataset> load_dataset(const std::string& dir) {
  const fs::path head = fs::path(dir) / "dataset.json";
  std::ifstream in(head);
  if (!in) return IoError(head.string() + ": cannot open");
  Dataset d;
  try {
    const auto j = nlohmann::json::parse(in);
    if (j.at("format") != "meo-dataset" || j.at("version") != 1) {
      return Unsupported(head.string() + ": not a version 1 meo dataset");
    }
    d.frames = j.at("frames").get<int>();
    d.channels = j.at("channels").get<int>();
    d.fps = j.at("fps").get<double>();
    d.mean = j.at("mean").get<std::vector<float>>();
    d.std = j.at("std").get<std::vector<float>>();
    d.files = j.at("files").get<std::vector<std::string>>();
    for (const auto& s : j.at("shards")) {
      const int count = s.at("windows").get<int>();
      const fs::path file = fs::path(dir) / s.at("file").get<std::string>();
      const size_t n = static_cast<size_t>(count) * static_cast<size_t>(d.frames) * static_cast<size_t>(d.channels);
      std::ifstream bin(file, std::ios::binary);
      std::vector<float> chunk(n);
      bin.read(reinterpret_cast<char*>(chunk.data()), static_cast<std::streamsize>(n * sizeof(float)));
      if (!bin || bin.gcount() != static_cast<std::streamsize>(n * sizeof(float))) {
        return IoError(file.string() + ": truncated (expected " + std::to_string(count) + " windows)");
      }
      d.data.insert(d.data.end(), chunk.begin(), chunk.end());
      d.windows += count;
    }
  } catch (const nlohmann::json::exception& e) {
    return ParseError(head.string() + ": " + e.what());
  }
  return d;
}

}  // namespace meo::diffusion
