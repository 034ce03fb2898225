// meo-train (run as `meo train`): trains the diffusion denoiser on a dataset from `meo dataset`.
// Writes OUT/ROLE.pt and OUT/ROLE.json (ROLE: root, body or all) and resumes from them when they
// exist; checkpoints every --every steps;
// prints the loss, the holdout loss and the time left; deterministic for a --seed.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <tuple>

#include "cli_common.hpp"
#include "meo/diffusion/dataset.hpp"
#include "meo/diffusion/denoiser.hpp"
#include "meo/diffusion/model_file.hpp"
#include "meo/meo_common.h"
#include "train_inbetween.hpp"
#include "train_usage.hpp"

namespace {

using Clock = std::chrono::steady_clock;
namespace fs = std::filesystem;

int usage() {
  std::fputs(meo::cli::kTrainUsage, stderr);
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  using namespace meo;
  cli::Args args;
  for (int i = 1; i < argc; ++i) {
    if (std::strcmp(argv[i], "--help") == 0 || std::strcmp(argv[i], "-h") == 0) {
      std::fputs(cli::kTrainUsage, stdout);
      return 0;
    }
  }
  cli::set_option_error_hook([](FILE* out) { std::fprintf(out, "\n%s", cli::kTrainUsage); });
  if (!cli::parse_args(argc - 1, argv + 1, {},
                       {"data",
                        "holdout",
                        "output",
                        "role",
                        "steps",
                        "batch",
                        "lr",
                        "width",
                        "layers",
                        "every",
                        "seed",
                        "threads",
                        "dropout",
                        "loss",
                        "limb-share",
                        "kernel",
                        "data-fraction",
                        "position-weight",
                        "velocity-weight",
                        "skeleton",
                        "mocap"},
                       &args)) {
    return 2;
  }
  if (!args.has("data") || !args.has("output")) return usage();
  // The residual in-betweener has its own trainer (tools/train_inbetween.cpp).
  if (args.get("role") == "inbetween") return cli::train_inbetween(args);
  double steps = 2000, batch = 64, lr = 2e-4, width = 256, layers = 4, every = 100, seed = 1, threads = 0, dropout = 0,
         limb_share = 0;
  for (auto [name, v] : {std::pair<const char*, double*>{"steps", &steps},
                         {"batch", &batch},
                         {"lr", &lr},
                         {"width", &width},
                         {"layers", &layers},
                         {"every", &every},
                         {"seed", &seed},
                         {"threads", &threads},
                         {"dropout", &dropout},
                         {"limb-share", &limb_share}}) {
    if (!cli::number_option(args, name, v)) return 2;
  }
  // Whole numbers in range before any cast to int (a huge --steps must not wrap).
  for (auto [name, lo, hi] : {std::tuple<const char*, long long, long long>{"steps", 1, 100000000},
                              {"batch", 1, 65536},
                              {"width", 8, 65536},
                              {"layers", 1, 1024},
                              {"every", 1, 100000000},
                              {"seed", 0, 2147483647},
                              {"threads", 0, 4096}}) {
    long long v = 0;
    if (args.has(name) && !cli::parse_int(args.get(name), lo, hi, &v)) {
      std::fprintf(stderr, "meo: --%s must be a whole number from %lld to %lld, got '%s'\n", name, lo, hi,
                   args.get(name).c_str());
      return 2;
    }
  }
  diffusion::Role role = diffusion::Role::kAll;
  if (args.has("role") && !diffusion::parse_role(args.get("role"), &role)) {
    std::fprintf(stderr, "meo: --role must be root, body, all or inbetween, not \"%s\"\n", args.get("role").c_str());
    return 2;
  }
  if (threads > 0) diffusion::set_threads(static_cast<int>(threads));
  auto train = diffusion::load_dataset(args.get("data"));
  if (!train.ok()) {
    std::fprintf(stderr, "meo: %s\n", train.status().message().c_str());
    return 1;
  }
  std::optional<diffusion::Dataset> holdout;
  if (args.has("holdout")) {
    auto h = diffusion::load_dataset(args.get("holdout"));
    if (!h.ok()) {
      std::fprintf(stderr, "meo: %s\n", h.status().message().c_str());
      return 1;
    }
    holdout = std::move(h).value();
  }
  const fs::path out = args.get("output");
  fs::create_directories(out);
  const std::string stem = diffusion::role_name(role);
  const fs::path weights = out / (stem + ".pt"), sidecar = out / (stem + ".json");
  diffusion::DenoiserConfig config;
  config.role = role;
  config.channels = train->channels;
  config.frames = train->frames;
  config.width = static_cast<int>(width);
  config.layers = static_cast<int>(layers);
  config.seed = static_cast<int>(seed);
  nlohmann::json meta = diffusion::new_sidecar();
  int done = 0;
  double seconds_before = 0;
  if (fs::exists(sidecar) && fs::exists(weights)) {
    std::ifstream in(sidecar);
    Status s = Status::Ok();
    try {
      meta = nlohmann::json::parse(in);
      done = meta.at("steps").get<int>();
      seconds_before = meta.value("training_seconds", 0.0);
    } catch (const std::exception& e) {
      s = ParseError(sidecar.string() + ": " + e.what());
    }
    // The run's own config wins over the command line's (the weights have its shapes).
    if (s.ok()) s = diffusion::config_from_sidecar(meta, sidecar.string(), &config);
    if (!s.ok()) {
      std::fprintf(stderr, "meo: %s\n", s.message().c_str());
      return 1;
    }
  }
  // Dropout changes no shape, so --dropout applies to a resumed run too.
  if (args.has("dropout")) config.dropout = dropout;
  if (!(config.dropout >= 0 && config.dropout < 1)) {
    std::fprintf(stderr, "meo: --dropout must be in [0, 1)\n");
    return 2;
  }
  if (config.channels != train->channels || config.frames != train->frames) {
    std::fprintf(stderr, "meo: %s was trained on windows of %d frames x %d channels; %s has %d x %d\n", sidecar.c_str(),
                 config.frames, config.channels, args.get("data").c_str(), train->frames, train->channels);
    return 1;
  }
  diffusion::Denoiser model(config);
  if (done > 0) {
    const Status s = model.load(weights.string());
    if (!s.ok()) {
      std::fprintf(stderr, "meo: %s\n", s.message().c_str());
      return 1;
    }
    std::printf("resuming at step %d from %s\n", done, weights.c_str());
  }
  diffusion::TrainOptions t;
  t.batch = static_cast<int>(batch);
  t.learning_rate = lr;
  t.fps = train->fps;
  // l2: squared error of the normalised channels; l1: absolute error in the motion's units (each
  // channel weighted by its standard deviation). A resumed run keeps its loss unless told.
  const std::string loss_kind = args.get("loss", meta.value("loss", "l2"));
  if (loss_kind == "l1") {
    t.channel_weight = train->std;
  } else if (loss_kind != "l2") {
    std::fprintf(stderr, "meo: --loss must be l2 or l1, not \"%s\"\n", loss_kind.c_str());
    return 2;
  }
  // A change of loss or masks makes holdout losses incomparable: the best so far starts again, and
  // the sidecar records where.
  auto restart_best = [&](const char* at_step_key) {
    meta.erase("best");
    meta[at_step_key] = done;
  };
  if (done > 0 && meta.value("loss", "l2") != loss_kind) restart_best("loss_change_at_step");
  meta["loss"] = loss_kind;
  // Limb masks: a resumed run keeps its share unless told.
  t.limb_share = args.has("limb-share") ? limb_share : meta.value("limb_share", 0.0);
  if (!(t.limb_share >= 0 && t.limb_share <= 1)) {
    std::fprintf(stderr, "meo: --limb-share must be in [0, 1], not %g\n", t.limb_share);
    return 2;
  }
  if (t.limb_share > 0 && config.role != diffusion::Role::kBody) {
    std::fprintf(stderr, "meo: --limb-share is for the body model (--role body); this run is --role %s\n",
                 diffusion::role_name(config.role));
    return 2;
  }
  if (done > 0 && meta.value("limb_share", 0.0) != t.limb_share) restart_best("limb_share_from_step");
  meta["limb_share"] = t.limb_share;
  std::printf("training: %d windows of %d frames x %d channels, %lld parameters, batch %d, %d steps\n", train->windows,
              train->frames, train->channels, static_cast<long long>(model.parameter_count()), t.batch,
              static_cast<int>(steps));
  const auto start = Clock::now();
  double recent = 0;
  int recent_n = 0;
  // Weights, then (for the lowest holdout loss so far) a copy as ROLE.best.pt, then the sidecar once.
  auto save = [&](int step, double loss, double holdout_loss) {
    Status s = model.save(weights.string());
    const bool best =
        holdout_loss >= 0 && (!meta.contains("best") || holdout_loss < meta["best"]["holdout_loss"].get<double>());
    if (s.ok() && best) {
      std::error_code ec;
      const fs::path copy = out / (stem + ".best.pt");
      fs::copy_file(weights, copy, fs::copy_options::overwrite_existing, ec);
      if (ec) s = IoError(copy.string() + ": " + ec.message());
    }
    if (!s.ok()) {
      std::fprintf(stderr, "meo: %s\n", s.message().c_str());
      return false;
    }
    if (best) meta["best"] = {{"step", step}, {"holdout_loss", holdout_loss}};
    meta["steps"] = step;
    meta["training_seconds"] = seconds_before + std::chrono::duration<double>(Clock::now() - start).count();
    meta["config"] = diffusion::config_to_json(config);
    meta["features"] = {{"fps", train->fps}, {"mean", train->mean}, {"std", train->std}};
    meta["data"] = {{"train", args.get("data")}, {"holdout", args.get("holdout")}, {"files", train->files}};
    meta["meo_version"] = MEO_VERSION_STRING;
    meta["history"].push_back({{"step", step}, {"loss", loss}, {"holdout_loss", holdout_loss}});
    std::ofstream o(sidecar);
    o << meta.dump(2) << "\n";
    return static_cast<bool>(o);
  };
  for (int step = done + 1; step <= static_cast<int>(steps); ++step) {
    t.learning_rate = lr * (0.1 + 0.9 * 0.5 * (1 + std::cos(M_PI * (step - 1) / std::max(1.0, steps))));
    recent += model.train_step(train->data, train->windows, t).loss;
    ++recent_n;
    if (step % static_cast<int>(every) == 0 || step == static_cast<int>(steps)) {
      const double loss = recent / recent_n;
      const double h = holdout ? model.evaluate(holdout->data, holdout->windows, t, 1234) : -1.0;
      const double per_step = std::chrono::duration<double>(Clock::now() - start).count() / (step - done);
      const double eta = per_step * (steps - step);
      std::printf("step %6d/%d  loss %.4f  holdout %s  %.2f s/step  ETA %dm%02ds\n", step, static_cast<int>(steps),
                  loss, h >= 0 ? std::to_string(h).substr(0, 6).c_str() : "-", per_step, static_cast<int>(eta) / 60,
                  static_cast<int>(eta) % 60);
      std::fflush(stdout);
      if (!save(step, loss, h)) return 1;
      recent = 0;
      recent_n = 0;
    }
  }
  std::printf("saved %s and %s\n", weights.c_str(), sidecar.c_str());
  return 0;
}
