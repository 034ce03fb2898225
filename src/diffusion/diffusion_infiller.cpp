#include "meo/diffusion/diffusion_infiller.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <mutex>
#include <nlohmann/json.hpp>
#include <optional>

#include "meo/core/engine/spline_infiller.hpp"
#include "meo/core/log.hpp"
#include "meo/core/module_loader.hpp"
#include "meo/core/resample.hpp"
#include "meo/diffusion/dataset.hpp"
#include "meo/diffusion/model_file.hpp"
#include "meo/diffusion/overlay.hpp"
#include "meo/diffusion/sidecar.hpp"

namespace meo::diffusion {
namespace fs = std::filesystem;

namespace {

// The first line of an exception's message (torch's carry a backtrace after it).
std::string first_line(const std::exception& e) {
  const std::string what = e.what();
  return what.substr(0, std::min(what.find('\n'), size_t{300}));
}

// A sidecar file, read and validated (sidecar.hpp): it must be a regular file of at most
// kMaxSidecarBytes.
Expected<Sidecar> read_sidecar_file(const fs::path& path, const std::string& stem) {
  std::error_code ec;
  const auto st = fs::status(path, ec);
  if (!fs::exists(st)) {
    return IoError(path.string() + ": no model file here (train one with `meo train --role " + stem + "`)");
  }
  if (!fs::is_regular_file(st)) return IoError(path.string() + ": not a regular file");
  std::ifstream in(path, std::ios::binary);
  if (!in) return IoError(path.string() + ": cannot be read");
  // In chunks, up to just past the cap (parse_sidecar names the size then): a sidecar is tens of
  // KB, and a buffer of the cap's size costs 16 MB of zeroed pages per role at every model load.
  std::string text;
  char chunk[1 << 16];
  while (text.size() <= kMaxSidecarBytes) {
    in.read(chunk, sizeof chunk);
    text.append(chunk, static_cast<size_t>(in.gcount()));
    if (!in) break;
  }
  if (in.bad()) return IoError(path.string() + ": cannot be read");
  return parse_sidecar(text, path.string());
}

// One sidecar and its weights, checked against each other and against this build's features.
// No tensor is built before the whole sidecar has been validated; whatever libtorch throws while
// building and loading the network comes back as a status naming the file.
Status load_role(const fs::path& dir, Role role, std::unique_ptr<Denoiser>* out, Sidecar* meta) {
  const std::string stem = role_name(role);
  const fs::path sidecar = dir / (stem + ".json"), weights = dir / (stem + ".pt");
  auto read = read_sidecar_file(sidecar, stem);
  if (!read.ok()) return read.status();
  const DenoiserConfig& config = read->config;
  if (config.role != role) {
    return InvalidArgument(sidecar.string() + ": holds a \"" + role_name(config.role) + "\" model, not \"" + stem +
                           "\"");
  }
  if (config.channels != kChannels) {
    return InvalidArgument(sidecar.string() + ": config.channels is " + std::to_string(config.channels) +
                           "; this meo's features have " + std::to_string(kChannels));
  }
  std::error_code ec;
  const auto st = fs::status(weights, ec);
  if (!fs::exists(st)) return IoError(weights.string() + ": missing (its sidecar is " + sidecar.string() + ")");
  if (!fs::is_regular_file(st)) return IoError(weights.string() + ": not a regular file");
  try {
    auto d = std::make_unique<Denoiser>(config);
    const Status s = d->load(weights.string());
    if (!s.ok()) return s;
    *out = std::move(d);
  } catch (const std::exception& e) {
    return InvalidArgument(weights.string() + ": cannot build the network " + sidecar.string() + " describes (" +
                           first_line(e) + ")");
  }
  *meta = std::move(*read);
  return Status::Ok();
}

}  // namespace

Expected<std::shared_ptr<const DiffusionModel>> load_model(const std::string& dir) {
  auto model = std::make_shared<DiffusionModel>();
  model->dir = dir;
  Sidecar root_meta, body_meta;
  Status s = load_role(dir, Role::kRoot, &model->root, &root_meta);
  if (!s.ok()) return s;
  s = load_role(dir, Role::kBody, &model->body, &body_meta);
  if (!s.ok()) return s;
  if (root_meta.fps != body_meta.fps || root_meta.mean != body_meta.mean || root_meta.std != body_meta.std) {
    return InvalidArgument(dir + ": root.json and body.json were trained on different features");
  }
  model->mean = std::move(root_meta.mean);
  model->std = std::move(root_meta.std);
  model->fps = root_meta.fps;
  model->frames = model->body->config().frames;
  model->root_steps = root_meta.steps;
  model->body_steps = body_meta.steps;
  model->limb_masks = body_meta.limb_share > 0;
  if (model->root->config().frames != model->frames) {
    return InvalidArgument(dir + ": root and body windows differ (config.frames " +
                           std::to_string(model->root->config().frames) + " and " + std::to_string(model->frames) +
                           ")");
  }
  return std::shared_ptr<const DiffusionModel>(model);
}

std::vector<std::string> model_dir_candidates(const std::string& library_dir) {
  std::vector<std::string> dirs;
  if (const char* env = std::getenv("MEO_MODEL_DIR"); env && *env) dirs.emplace_back(env);
  if (!library_dir.empty()) {
    dirs.push_back((fs::path(library_dir) / MEO_LIBDIR_TO_DATADIR / "meo" / "models").lexically_normal().string());
  }
  for (const char* dir : {MEO_INSTALLED_MODEL_DIR, MEO_SOURCE_MODEL_DIR}) {
    if (std::find(dirs.begin(), dirs.end(), dir) == dirs.end()) dirs.emplace_back(dir);
  }
  return dirs;
}

std::string default_model_dir(const std::string& library_dir) {
  // A folder named in the environment wins even when it holds no model: its load error names it.
  if (const char* env = std::getenv("MEO_MODEL_DIR"); env && *env) return env;
  for (const std::string& dir : model_dir_candidates(library_dir)) {
    if (fs::exists(fs::path(dir) / "root.json")) return dir;
  }
  return "";
}

namespace {
std::mutex& library_dir_mutex() {
  static std::mutex m;
  return m;
}
std::string& library_dir_value() {
  static std::string dir;
  return dir;
}
}  // namespace

void set_library_dir(const std::string& dir) {
  std::lock_guard<std::mutex> lock(library_dir_mutex());
  library_dir_value() = dir;
}

std::string library_dir_for_models() {
  {
    std::lock_guard<std::mutex> lock(library_dir_mutex());
    if (!library_dir_value().empty()) return library_dir_value();
  }
  return core_library_dir();
}

Expected<std::shared_ptr<const DiffusionModel>> shared_model(const std::string& dir_in) {
  static std::mutex mutex;
  static std::map<std::string, Expected<std::shared_ptr<const DiffusionModel>>> loaded;
  std::string dir = dir_in;
  if (dir.empty()) {
    const std::string library_dir = library_dir_for_models();
    dir = default_model_dir(library_dir);
    if (dir.empty()) {
      // Only reached with $MEO_MODEL_DIR unset (a set one wins, found or not).
      std::string looked = "$MEO_MODEL_DIR (not set)";
      if (library_dir.empty()) looked += ", beside libmeo (not loaded through libmeo)";
      for (const std::string& d : model_dir_candidates(library_dir)) looked += ", " + d;
      return IoError("no diffusion model (root.json, root.pt, body.json, body.pt) found; looked in " + looked +
                     "; set MEO_MODEL_DIR or pass a model folder");
    }
  }
  bool first = false;
  std::optional<Expected<std::shared_ptr<const DiffusionModel>>> result;
  {
    std::lock_guard<std::mutex> lock(mutex);
    auto it = loaded.find(dir);
    if (it == loaded.end()) {
      it = loaded.emplace(dir, load_model(dir)).first;
      first = true;
    }
    result = it->second;
  }
  // Say once which folder the default lookup chose (docs/INSTALL.md, "Installing the build").
  if (first && dir_in.empty() && result->ok()) log(LogLevel::kInfo, "diffusion model: " + dir);
  return std::move(*result);
}

DiffusionInfiller::DiffusionInfiller(std::shared_ptr<const DiffusionModel> model, DiffusionOptions options)
    : model_(std::move(model)), options_(options) {}

Expected<Motion> DiffusionInfiller::infill(const ConstraintSet& c) {
  // libtorch reports by exception; none may leave the infill (the CLI and a host would abort).
  try {
    return infill_unguarded(c);
  } catch (const std::exception& e) {
    return Status(StatusCode::kInternal, std::string("diffusion infill (model ") + model_->dir + "): " + first_line(e));
  }
}

namespace {

// What the edit moved, from the spline solution S against the source: per window its root (as
// 20 fps samples in root_edited), and which limbs anywhere. Where a window's root did not move (an
// arm edit, say), the spline's root is the source's own, and the root model would only re-invent
// what was never asked to change; with a body model trained for it, the limbs no window moved stay
// known too.
void edited_parts(const ConstraintSet& c, const Motion& S, double fps, double mfps, int N,
                  std::vector<char>* root_edited, std::vector<char>* limb_edited) {
  const int n = S.frame_count();
  auto sample_of = [&](int frame) { return frame / fps * mfps; };
  root_edited->assign(static_cast<size_t>(N), 0);
  limb_edited->assign(kLimbs, 0);
  for (const Window& w : c.windows) {
    bool root_moved = c.motion_unknown;
    if (c.motion_unknown) std::fill(limb_edited->begin(), limb_edited->end(), 1);
    for (int f = std::max(0, w.first); f <= std::min(n - 1, w.last); ++f) {
      root_moved = root_moved || (S.root_translation(f) - c.source->root_translation(f)).norm() > 1e-6 ||
                   S.rotation(f, 0).angularDistance(c.source->rotation(f, 0)) > 1e-6;
      for (int j = 1; j < S.joint_count(); ++j) {
        if (S.rotation(f, j).angularDistance(c.source->rotation(f, j)) > 1e-6) (*limb_edited)[limb_of(j)] = 1;
      }
    }
    if (!root_moved) continue;
    const double a = sample_of(w.first - 1), b = sample_of(w.last + 1);
    for (int i = std::max(0, static_cast<int>(std::floor(a))); i < N && i <= b; ++i)
      (*root_edited)[static_cast<size_t>(i)] = 1;
  }
}

// The first sample of the chunk of L samples over the unknown run [i, end]: centred on it with its
// context when it fits, else starting ctx samples before it.
int chunk_start(int i, int end, int ctx, int L, int N) {
  if (end - i + 1 + 2 * ctx <= L) return std::clamp((i + end + 1) / 2 - L / 2, 0, std::max(0, N - L));
  return std::max(0, i - ctx);
}

// The chunk of L samples of D from `start` (padded with its last sample, known, when the clip is
// shorter than L), denoised: stage 1 the root trajectory (or the spline's, single-stage, or when
// no root is to fill), stage 2 the body on that root. Returned in the chunk's place in the world.
Motion sample_chunk(const DiffusionModel& model, const DiffusionOptions& options, const Motion& D, int start,
                    const std::vector<char>& known, bool root_to_fill, const std::vector<char>& limb_edited, int seed) {
  const double mfps = model.fps;
  const int L = model.frames, N = D.frame_count();
  const size_t C = kChannels;
  Motion chunk(D.skeleton(), mfps, L);
  for (int k = 0; k < L; ++k) {
    const int from = std::min(start + k, N - 1);
    for (int j = 0; j < D.joint_count(); ++j) chunk.rotation(k, j) = D.rotation(from, j);
    chunk.set_root_translation(k, D.root_translation(from));
  }
  const WindowFrame where = window_frame(chunk, 0);
  std::vector<float> x = window_features(chunk, 0, L, false), mask(x.size(), 1.0f);
  for (int k = 0; k < L; ++k) {
    const bool is_known = start + k >= N || known[static_cast<size_t>(start + k)];
    for (size_t ch = 0; ch < C; ++ch) {
      const size_t at = static_cast<size_t>(k) * C + ch;
      x[at] = (x[at] - model.mean[ch]) / model.std[ch];
      if (!is_known) mask[at] = 0.0f;
    }
  }
  std::vector<float> with_root = x;
  if (options.two_stage && root_to_fill) {
    with_root = model.root->sample(x, mask, &x, options.steps, options.guide_weight, seed);
  }
  std::vector<float> body_mask = mask;
  for (int k = 0; k < L; ++k) {
    for (size_t ch = 0; ch < kRootChannels; ++ch) body_mask[static_cast<size_t>(k) * C + ch] = 1.0f;
    for (int j = 1; j < D.joint_count() && model.limb_masks; ++j) {
      if (limb_edited[static_cast<size_t>(limb_of(j))]) continue;
      for (size_t ch = 0; ch < 6; ++ch) body_mask[static_cast<size_t>(k) * C + joint_channel(j) + ch] = 1.0f;
    }
  }
  std::vector<float> out = model.body->sample(with_root, body_mask, &x, options.steps, options.guide_weight, seed + 1);
  for (size_t at = 0; at < out.size(); ++at) out[at] = out[at] * model.std[at % C] + model.mean[at % C];
  Motion decoded = motion_from_features(out, L, D.skeleton(), mfps);
  place_in_world(where, &decoded);
  return decoded;
}

}  // namespace

Expected<Motion> DiffusionInfiller::infill_unguarded(const ConstraintSet& c) {
  SplineInfiller spline;
  auto filled = spline.infill(c);
  if (!filled.ok() || c.windows.empty()) return filled;
  const Motion& S = *filled;
  const DiffusionModel& model = *model_;
  const double fps = S.fps(), mfps = model.fps;
  const int L = model.frames;
  auto s20 = resample(S, mfps);
  if (!s20.ok()) return s20.status();
  const int N = s20->frame_count();
  Motion D = *s20;

  // Known 20 fps samples: outside the windows, and the two around every keyframe and preserved frame.
  std::vector<char> known = known_samples(c, fps, mfps, N);
  std::vector<char> root_edited, limb_edited;
  edited_parts(c, S, fps, mfps, N, &root_edited, &limb_edited);

  // Chunks of L samples over each run of unknown samples with its context, in order; a chunk sees
  // what earlier chunks filled as known.
  const int ctx = static_cast<int>(std::lround(options_.context_seconds * mfps));
  int chunk_index = 0;
  for (int i = 0; i < N;) {
    if (known[static_cast<size_t>(i)]) {
      ++i;
      continue;
    }
    int end = i;
    while (end + 1 < N && !known[static_cast<size_t>(end + 1)]) ++end;
    const int start = chunk_start(i, end, ctx, L, N);
    const int seed = options_.seed + 7919 * chunk_index++;
    bool root_to_fill = false;
    for (int k = i; k <= end && !root_to_fill; ++k) root_to_fill = root_edited[static_cast<size_t>(k)];
    const Motion decoded = sample_chunk(model, options_, D, start, known, root_to_fill, limb_edited, seed);
    const int last = std::min(N - 1, start + L - 1);
    for (int s = start; s <= last; ++s) {
      if (known[static_cast<size_t>(s)]) continue;
      for (int j = 0; j < D.joint_count(); ++j) D.rotation(s, j) = decoded.rotation(s - start, j);
      D.set_root_translation(s, decoded.root_translation(s - start));
      known[static_cast<size_t>(s)] = 1;
    }
    i = last + 1;
  }

  // Lay the 20 fps difference from the spline over the spline at the clip's rate, faded in over
  // 0.1 s from every known frame so seams, keyframes and preserved frames stay exact and smooth.
  return lay_difference(c, S, *s20, D, mfps);
}

}  // namespace meo::diffusion
