// meo train --role inbetween (docs/DIFFUSION.md, "Residual in-betweener"): Adam on random gaps of
// the train windows, the learning rate on a cosine from LR to LR/10, checkpoints every --every steps
// (weights, optimiser state, sidecar with the loss history), resumable, deterministic for a --seed:
// the batch of step s depends only on the seed and s. The holdout loss is measured on fixed gaps of
// the holdout windows, with the spline's own error beside it; the lowest is kept as inbetween.best.pt.
#include "train_inbetween.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <optional>

#include "meo/core/bvh/bvh_reader.hpp"
#include "meo/core/rig/retarget.hpp"
#include "meo/diffusion/denoiser.hpp"
#include "meo/diffusion/residual_inbetweener.hpp"
#include "meo/meo_common.h"

namespace meo::cli {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;
using diffusion::GapBatch;

struct Settings {
  double steps = 6000, batch = 32, lr = 1e-3, width = 128, layers = 8, kernel = 5, every = 250, seed = 1, threads = 1,
         fraction = 1, position_weight = 1, velocity_weight = 0.1;
};

bool read_settings(const Args& args, Settings* s) {
  for (auto [name, v] : {std::pair<const char*, double*>{"steps", &s->steps},
                         {"batch", &s->batch},
                         {"lr", &s->lr},
                         {"width", &s->width},
                         {"layers", &s->layers},
                         {"kernel", &s->kernel},
                         {"every", &s->every},
                         {"seed", &s->seed},
                         {"threads", &s->threads},
                         {"data-fraction", &s->fraction},
                         {"position-weight", &s->position_weight},
                         {"velocity-weight", &s->velocity_weight}}) {
    if (!number_option(args, name, v)) return false;
  }
  if (!(s->fraction > 0 && s->fraction <= 1) || s->steps < 1 || s->batch < 1 || s->every < 1 || s->width < 8 ||
      s->layers < 1 || s->kernel < 1 || static_cast<int>(s->kernel) % 2 == 0) {
    std::fprintf(stderr, "meo: --data-fraction must be in (0, 1], --kernel odd, the other sizes positive\n");
    return false;
  }
  return true;
}

// Windows in blocks of 32 (a block is a stretch of one or two files, as the dataset stores them in
// file order), every block kept whose share of `fraction` crosses a whole number: 1/4 of the files.
std::vector<int> chosen_windows(int windows, double fraction) {
  std::vector<int> out;
  for (int w = 0; w < windows; ++w) {
    const int b = w / 32;
    if (std::floor((b + 1) * fraction) > std::floor(b * fraction)) out.push_back(w);
  }
  return out;
}

// The rest offsets of the skeleton the positions are measured on: the canonical body of `bvh`.
Expected<std::vector<float>> skeleton_offsets(const std::string& bvh, Skeleton* skeleton) {
  auto src = read_bvh_file(bvh);
  if (!src.ok()) return src.status();
  auto canon = retarget_to_canonical(*src);
  if (!canon.ok()) return canon.status();
  *skeleton = canon->motion.skeleton();
  std::vector<float> out;
  for (int j = 0; j < skeleton->joint_count(); ++j) {
    for (int k = 0; k < 3; ++k) out.push_back(static_cast<float>(skeleton->joint(j).offset[k]));
  }
  return out;
}

// Fixed gaps of up to `count` windows of `data` (seeded), in batches of 64.
std::vector<GapBatch> fixed_batches(const diffusion::Dataset& data, const Skeleton& sk, int count, int seed) {
  std::mt19937 rng(static_cast<unsigned>(seed));
  std::vector<int> ids;
  for (int w = 0; w < data.windows && static_cast<int>(ids.size()) < count; ++w) ids.push_back(w);
  std::vector<GapBatch> out;
  for (size_t i = 0; i < ids.size(); i += 64) {
    std::vector<int> part(ids.begin() + static_cast<std::ptrdiff_t>(i),
                          ids.begin() + static_cast<std::ptrdiff_t>(std::min(ids.size(), i + 64)));
    out.push_back(diffusion::make_gap_batch(data, part, sk, {}, &rng));
  }
  return out;
}

diffusion::InbetweenerReport mean_report(const diffusion::ResidualInbetweener& model,
                                         const std::vector<GapBatch>& batches, const diffusion::InbetweenerLoss& l) {
  diffusion::InbetweenerReport sum;
  double n = 0;
  for (const GapBatch& b : batches) {
    const auto r = model.evaluate(b, l);
    const double w = b.batch;
    sum.loss += w * r.loss;
    sum.feature += w * r.feature;
    sum.position += w * r.position;
    sum.spline_position += w * r.spline_position;
    sum.velocity += w * r.velocity;
    n += w;
  }
  for (double* v : {&sum.loss, &sum.feature, &sum.position, &sum.spline_position, &sum.velocity})
    *v /= std::max(1.0, n);
  return sum;
}

nlohmann::json report_json(int step, const diffusion::InbetweenerReport& train, const diffusion::InbetweenerReport& h) {
  return {{"step", step},
          {"loss", train.loss},
          {"position", train.position},
          {"spline_position", train.spline_position},
          {"holdout_loss", h.loss},
          {"holdout_position", h.position},
          {"holdout_spline_position", h.spline_position},
          {"holdout_ratio", h.position / std::max(1e-12, h.spline_position)}};
}

}  // namespace

namespace {

// Everything a run holds.
struct Run {
  Settings s;
  diffusion::Dataset train;
  std::vector<GapBatch> holdout;
  std::vector<int> windows;  // the train windows used (--data-fraction)
  Skeleton skeleton;
  diffusion::InbetweenerLoss loss;
  fs::path out;
  nlohmann::json meta;
  int done = 0;
  double seconds_before = 0;
};

// The data, the skeleton, the sidecar of a run to resume (its config wins over the command line's).
bool prepare(const Args& args, Run* run) {
  if (!args.has("data") || !args.has("output") || !args.has("holdout")) {
    std::fprintf(stderr, "meo: --role inbetween needs --data, --holdout and -o\n");
    return false;
  }
  if (!read_settings(args, &run->s)) return false;
  if (run->s.threads > 0) diffusion::set_threads(static_cast<int>(run->s.threads));
  auto train = diffusion::load_dataset(args.get("data"));
  auto holdout = train.ok() ? diffusion::load_dataset(args.get("holdout")) : train;
  if (!train.ok() || !holdout.ok()) {
    std::fprintf(stderr, "meo: %s\n", (train.ok() ? holdout : train).status().message().c_str());
    return false;
  }
  run->train = std::move(train).value();
  const std::string mocap = args.get("mocap", MEO_MOCAP_DIR);
  const std::string bvh = args.get("skeleton", run->train.files.empty() ? "" : mocap + "/" + run->train.files[0]);
  auto offsets = skeleton_offsets(bvh, &run->skeleton);
  if (!offsets.ok()) {
    std::fprintf(stderr, "meo: --skeleton: %s\n", offsets.status().message().c_str());
    return false;
  }
  run->loss = {run->train.mean, run->train.std,         *offsets,
               run->train.fps,  run->s.position_weight, run->s.velocity_weight};
  run->holdout = fixed_batches(*holdout, run->skeleton, 512, 1234);
  run->windows = chosen_windows(run->train.windows, run->s.fraction);
  run->out = args.get("output");
  fs::create_directories(run->out);
  const fs::path sidecar = run->out / "inbetween.json";
  run->meta = {{"format", "meo-inbetweener"}, {"version", 1}};
  if (fs::exists(sidecar) && fs::exists(run->out / "inbetween.pt")) {
    try {
      std::ifstream in(sidecar);
      run->meta = nlohmann::json::parse(in);
      run->done = run->meta.at("steps").get<int>();
      run->seconds_before = run->meta.value("training_seconds", 0.0);
      const auto& c = run->meta.at("config");
      run->s.width = c.at("width").get<int>();
      run->s.layers = c.at("blocks").get<int>();
      run->s.kernel = c.at("kernel").get<int>();
    } catch (const std::exception& e) {
      std::fprintf(stderr, "meo: %s: %s\n", sidecar.c_str(), e.what());
      return false;
    }
  }
  return true;
}

bool save(const Run& run, diffusion::ResidualInbetweener& model, nlohmann::json meta, double seconds,
          nlohmann::json* out_meta) {
  const fs::path weights = run.out / "inbetween.pt";
  Status s = model.save(weights.string());
  const auto& last = meta["history"].back();
  const bool best =
      !meta.contains("best") || last["holdout_loss"].get<double>() < meta["best"]["holdout_loss"].get<double>();
  if (s.ok() && best) {
    std::error_code ec;
    fs::copy_file(weights, run.out / "inbetween.best.pt", fs::copy_options::overwrite_existing, ec);
    if (ec) s = IoError("inbetween.best.pt: " + ec.message());
    meta["best"] = last;
  }
  if (!s.ok()) {
    std::fprintf(stderr, "meo: %s\n", s.message().c_str());
    return false;
  }
  meta["steps"] = last["step"];
  meta["training_seconds"] = seconds;
  meta["config"] = {{"width", static_cast<int>(run.s.width)},
                    {"blocks", static_cast<int>(run.s.layers)},
                    {"kernel", static_cast<int>(run.s.kernel)},
                    {"seed", static_cast<int>(run.s.seed)}};
  meta["features"] = {
      {"fps", run.train.fps}, {"frames", run.train.frames}, {"mean", run.train.mean}, {"std", run.train.std}};
  meta["loss"] = {{"position_weight", run.s.position_weight}, {"velocity_weight", run.s.velocity_weight}};
  meta["data"] = {{"fraction", run.s.fraction},
                  {"windows", run.windows.size()},
                  {"of_windows", run.train.windows},
                  {"files", run.train.files}};
  meta["meo_version"] = MEO_VERSION_STRING;
  std::ofstream o(run.out / "inbetween.json");
  o << meta.dump(1) << "\n";
  *out_meta = std::move(meta);
  return static_cast<bool>(o);
}

}  // namespace

int train_inbetween(const Args& args) {
  Run run;
  if (!prepare(args, &run)) return 2;
  diffusion::InbetweenerConfig config;
  config.width = static_cast<int>(run.s.width);
  config.blocks = static_cast<int>(run.s.layers);
  config.kernel = static_cast<int>(run.s.kernel);
  config.seed = static_cast<int>(run.s.seed);
  diffusion::ResidualInbetweener model(config);
  if (run.done > 0) {
    if (Status st = model.load((run.out / "inbetween.pt").string()); !st.ok()) {
      std::fprintf(stderr, "meo: %s\n", st.message().c_str());
      return 1;
    }
    std::printf("resuming at step %d\n", run.done);
  }
  const int steps = static_cast<int>(run.s.steps), every = static_cast<int>(run.s.every);
  std::printf("training the in-betweener: %zu of %d windows of %d frames, %lld parameters, batch %d, %d steps\n",
              run.windows.size(), run.train.windows, run.train.frames, static_cast<long long>(model.parameter_count()),
              static_cast<int>(run.s.batch), steps);
  const auto start = Clock::now();
  diffusion::InbetweenerReport recent;
  int n = 0;
  for (int step = run.done + 1; step <= steps; ++step) {
    std::mt19937 rng(static_cast<unsigned>(run.s.seed) * 1000003u + static_cast<unsigned>(step));
    std::uniform_int_distribution<size_t> pick(0, run.windows.size() - 1);
    std::vector<int> ids;
    for (int i = 0; i < static_cast<int>(run.s.batch); ++i) ids.push_back(run.windows[pick(rng)]);
    const GapBatch b = diffusion::make_gap_batch(run.train, ids, run.skeleton, {}, &rng);
    const double lr = run.s.lr * (0.1 + 0.9 * 0.5 * (1 + std::cos(M_PI * (step - 1) / std::max(1, steps))));
    const auto r = model.train_step(b, run.loss, lr);
    recent.loss += r.loss;
    recent.position += r.position;
    recent.spline_position += r.spline_position;
    ++n;
    if (step % every != 0 && step != steps) continue;
    for (double* v : {&recent.loss, &recent.position, &recent.spline_position}) *v /= n;
    const auto h = mean_report(model, run.holdout, run.loss);
    const double seconds = run.seconds_before + std::chrono::duration<double>(Clock::now() - start).count();
    const double per_step = std::chrono::duration<double>(Clock::now() - start).count() / (step - run.done);
    std::printf(
        "step %6d/%d  loss %.4f (pos %.4f / spline %.4f)  holdout %.4f (pos %.4f / spline %.4f = %.3f)  "
        "%.2f s/step  ETA %.0f min\n",
        step, steps, recent.loss, recent.position, recent.spline_position, h.loss, h.position, h.spline_position,
        h.position / std::max(1e-12, h.spline_position), per_step, per_step * (steps - step) / 60);
    std::fflush(stdout);
    run.meta["history"].push_back(report_json(step, recent, h));
    if (!save(run, model, run.meta, seconds, &run.meta)) return 1;
    recent = {};
    n = 0;
  }
  return 0;
}

}  // namespace meo::cli
