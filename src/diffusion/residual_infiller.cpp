// The residual in-betweener as an Infiller, and its model files (docs/DIFFUSION.md, "Residual
// in-betweener").
#include "meo/diffusion/residual_infiller.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <mutex>
#include <nlohmann/json.hpp>

#include "meo/core/engine/spline_infiller.hpp"
#include "meo/core/resample.hpp"
#include "meo/diffusion/dataset.hpp"
#include "meo/diffusion/diffusion_infiller.hpp"
#include "meo/diffusion/overlay.hpp"

namespace meo::diffusion {
namespace fs = std::filesystem;
namespace {

// The sidecar's config and features, range-checked before any tensor is built.
Status read_sidecar(const fs::path& path, InbetweenerConfig* config, ResidualModel* m) {
  std::ifstream in(path);
  if (!in) return IoError(path.string() + ": no in-betweener here (train one with `meo train --role inbetween`)");
  try {
    const auto j = nlohmann::json::parse(in);
    if (j.at("format").get<std::string>() != "meo-inbetweener") {
      return InvalidArgument(path.string() + ": not a meo-inbetweener sidecar");
    }
    if (j.at("version").get<int>() != 1) return Unsupported(path.string() + ": format version is not 1");
    const auto& c = j.at("config");
    config->width = c.at("width").get<int>();
    config->blocks = c.at("blocks").get<int>();
    config->kernel = c.at("kernel").get<int>();
    const auto& f = j.at("features");
    m->fps = f.at("fps").get<double>();
    m->frames = f.at("frames").get<int>();
    m->mean = f.at("mean").get<std::vector<float>>();
    m->std = f.at("std").get<std::vector<float>>();
    m->steps = j.value("steps", 0);
  } catch (const std::exception& e) {
    return IoError(path.string() + ": damaged sidecar (" + std::string(e.what()).substr(0, 200) + ")");
  }
  const bool sizes_ok = config->width >= 8 && config->width <= 2048 && config->blocks >= 1 && config->blocks <= 64 &&
                        config->kernel >= 1 && config->kernel <= 31 && config->kernel % 2 == 1 && m->fps > 0 &&
                        m->fps <= 240 && m->frames >= 8 && m->frames <= 100000;
  bool features_ok = m->mean.size() == static_cast<size_t>(kChannels) && m->std.size() == m->mean.size();
  for (size_t i = 0; features_ok && i < m->mean.size(); ++i)
    features_ok = std::isfinite(m->mean[i]) && std::isfinite(m->std[i]) && m->std[i] > 0;
  if (!sizes_ok || !features_ok) return InvalidArgument(path.string() + ": config or features out of range");
  return Status::Ok();
}

// One gap of the 20 fps samples: the known samples `from` and `to` around a run of unknown ones,
// with the known samples strictly between them as keys.
struct SampleGap {
  int from = 0, to = 0;
  std::vector<int> keys;
};

std::vector<SampleGap> sample_gaps(const ConstraintSet& c, const std::vector<char>& known, double fps, double mfps) {
  std::vector<SampleGap> out;
  const int N = static_cast<int>(known.size());
  for (const Window& w : c.windows) {
    const int a = std::clamp(static_cast<int>(std::floor(w.first / fps * mfps)), 0, N - 1);
    const int b = std::clamp(static_cast<int>(std::ceil(w.last / fps * mfps)), 0, N - 1);
    int first = -1, last = -1;
    for (int i = a; i <= b; ++i) {
      if (known[static_cast<size_t>(i)]) continue;
      if (first < 0) first = i;
      last = i;
    }
    if (first <= 0 || last >= N - 1) continue;  // no known sample on a side: left to the spline
    SampleGap g{first - 1, last + 1, {}};
    for (int i = first; i < last; ++i) {
      if (known[static_cast<size_t>(i)]) g.keys.push_back(i);
    }
    out.push_back(g);
  }
  return out;
}

}  // namespace

Expected<std::shared_ptr<const ResidualModel>> load_residual_model(const std::string& dir) {
  auto model = std::make_shared<ResidualModel>();
  model->dir = dir;
  InbetweenerConfig config;
  if (Status s = read_sidecar(fs::path(dir) / "inbetween.json", &config, model.get()); !s.ok()) return s;
  const fs::path weights = fs::path(dir) / "inbetween.pt";
  if (!fs::is_regular_file(weights)) return IoError(weights.string() + ": missing (its sidecar is inbetween.json)");
  try {
    model->net = std::make_unique<ResidualInbetweener>(config);
    if (Status s = model->net->load(weights.string()); !s.ok()) return s;
  } catch (const std::exception& e) {
    return InvalidArgument(weights.string() + ": cannot build the network (" + std::string(e.what()).substr(0, 200) +
                           ")");
  }
  return std::shared_ptr<const ResidualModel>(model);
}

Expected<std::shared_ptr<const ResidualModel>> shared_residual_model(const std::string& dir_in) {
  static std::mutex mutex;
  static std::map<std::string, Expected<std::shared_ptr<const ResidualModel>>> loaded;
  std::string dir = dir_in;
  if (dir.empty()) {
    std::string looked;
    for (const std::string& d : model_dir_candidates(library_dir_for_models())) {
      if (fs::exists(fs::path(d) / "inbetween.json")) {
        dir = d;
        break;
      }
      looked += (looked.empty() ? "" : ", ") + d;
    }
    if (dir.empty()) return IoError("no in-betweener (inbetween.json, inbetween.pt) found; looked in " + looked);
  }
  std::lock_guard<std::mutex> lock(mutex);
  auto it = loaded.find(dir);
  if (it == loaded.end()) it = loaded.emplace(dir, load_residual_model(dir)).first;
  return it->second;
}

ResidualInfiller::ResidualInfiller(std::shared_ptr<const ResidualModel> model) : model_(std::move(model)) {}

Expected<Motion> ResidualInfiller::infill(const ConstraintSet& c) {
  // libtorch reports by exception; none may leave the infill.
  try {
    return infill_gaps(c);
  } catch (const std::exception& e) {
    const std::string what = e.what();
    return Status(StatusCode::kInternal, "residual in-betweener (model " + model_->dir +
                                             "): " + what.substr(0, std::min(what.find('\n'), size_t{300})));
  }
}

Expected<Motion> ResidualInfiller::infill_gaps(const ConstraintSet& c) {
  SplineInfiller spline;
  auto filled = spline.infill(c);
  if (!filled.ok() || c.windows.empty() || !c.motion_unknown) return filled;
  // Only the stretch around the windows (1.5 s beyond them, more than a chunk's context) is
  // resampled and infilled: the cost follows the gap, not the clip's length.
  Motion& S = *filled;
  const double fps = S.fps();
  const int pad = static_cast<int>(std::ceil(1.5 * fps));
  const int first = std::max(0, c.windows.front().first - pad);
  const int last = std::min(S.frame_count() - 1, c.windows.back().last + pad);
  ConstraintSet local = c;
  for (Window& w : local.windows) w = {w.first - first, w.last - first, w.open_start, w.open_end};
  for (auto* frames : {&local.keyframes, &local.preserved}) {
    std::vector<int> kept;
    for (int f : *frames) {
      if (f >= first && f <= last) kept.push_back(f - first);
    }
    *frames = kept;
  }
  auto stretch = clip(S, first, last - first + 1);
  if (!stretch.ok()) return stretch.status();
  auto done = infill_stretch(local, *stretch);
  if (!done.ok()) return done.status();
  for (const Window& w : local.windows) {
    for (int f = std::max(0, w.first); f <= std::min(done->frame_count() - 1, w.last); ++f) {
      for (int j = 0; j < S.joint_count(); ++j) S.rotation(f + first, j) = done->rotation(f, j);
      S.set_root_translation(f + first, done->root_translation(f));
    }
  }
  return filled;
}

Expected<Motion> ResidualInfiller::infill_stretch(const ConstraintSet& c, const Motion& S) {
  const ResidualModel& model = *model_;
  const double fps = S.fps(), mfps = model.fps;
  auto s20 = resample(S, mfps);
  if (!s20.ok()) return s20.status();
  const int N = s20->frame_count();
  Motion D = *s20;
  const std::vector<char> known = known_samples(c, fps, mfps, N);
  for (const SampleGap& g : sample_gaps(c, known, fps, mfps)) {
    // Up to 1 s of known motion on each side, within the training windows' length.
    const int ctx = std::clamp((model.frames - 1 - (g.to - g.from)) / 2, 5, static_cast<int>(std::lround(mfps)));
    const int start = std::max(0, g.from - ctx), end = std::min(N - 1, g.to + ctx), L = end - start + 1;
    const Motion chunk = *clip(D, start, L);
    const WindowFrame where = window_frame(chunk, 0);
    std::vector<float> x = window_features(chunk, 0, L, false), extra, mask;
    for (size_t at = 0; at < x.size(); ++at) x[at] = (x[at] - model.mean[at % kChannels]) / model.std[at % kChannels];
    GapFrames local{g.from - start, g.to - start, {}};
    for (int k : g.keys) local.keys.push_back(k - start);
    gap_channels(local, L, mfps, &extra, &mask);
    std::vector<float> out = model.net->infill(x, extra, L);
    for (size_t at = 0; at < out.size(); ++at)
      out[at] = out[at] * model.std[at % kChannels] + model.mean[at % kChannels];
    Motion decoded = motion_from_features(out, L, D.skeleton(), mfps);
    place_in_world(where, &decoded);
    for (int s = g.from + 1; s < g.to; ++s) {
      if (known[static_cast<size_t>(s)]) continue;
      for (int j = 0; j < D.joint_count(); ++j) D.rotation(s, j) = decoded.rotation(s - start, j);
      D.set_root_translation(s, decoded.root_translation(s - start));
    }
  }
  // No fade beyond the known frames themselves: the net was trained to meet them (its loss counts
  // the velocity into and out of every known frame). On the train split's validation gaps
  // (docs/BENCHMARKS.md, "Residual in-betweener") this was a little better in joint, velocity and
  // acceleration error on every row than the diffusion infill's 0.1 s fade.
  return lay_difference(c, S, *s20, D, mfps, 0.0);
}

}  // namespace meo::diffusion
