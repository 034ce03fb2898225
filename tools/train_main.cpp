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

using namespace meo;
using Clock = std::chrono::steady_clock;
namespace fs = std::filesystem;

int usage() {
  std::fputs(meo::cli::kTrainUsage, stderr);
  return 2;
}

// The valued options of meo-train (the in-betweener's too: --role inbetween hands them on).
std::vector<std::string> valued_options() {
  return {"data",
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
          "mocap"};
}

// The numeric options, with their defaults.
struct Numbers {
  double steps = 2000, batch = 64, lr = 2e-4, width = 256, layers = 4, every = 100, seed = 1, threads = 0, dropout = 0,
         limb_share = 0;
};

// The numeric options read, and the whole ones in range before any cast to int (a huge --steps
// must not wrap). False (a message printed) for a bad one.
bool read_numbers(const cli::Args& args, Numbers* n) {
  for (auto [name, v] : {std::pair<const char*, double*>{"steps", &n->steps},
                         {"batch", &n->batch},
                         {"lr", &n->lr},
                         {"width", &n->width},
                         {"layers", &n->layers},
                         {"every", &n->every},
                         {"seed", &n->seed},
                         {"threads", &n->threads},
                         {"dropout", &n->dropout},
                         {"limb-share", &n->limb_share}}) {
    if (!cli::number_option(args, name, v)) return false;
  }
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
      return false;
    }
  }
  return true;
}

// The training set and, with --holdout, the holdout set. False (a message printed) when one
// cannot be read.
bool load_data(const cli::Args& args, std::optional<diffusion::Dataset>* train,
               std::optional<diffusion::Dataset>* holdout) {
  auto t = diffusion::load_dataset(args.get("data"));
  if (!t.ok()) {
    std::fprintf(stderr, "meo: %s\n", t.status().message().c_str());
    return false;
  }
  *train = std::move(t).value();
  if (args.has("holdout")) {
    auto h = diffusion::load_dataset(args.get("holdout"));
    if (!h.ok()) {
      std::fprintf(stderr, "meo: %s\n", h.status().message().c_str());
      return false;
    }
    *holdout = std::move(h).value();
  }
  return true;
}

// A run's files and what its sidecar says: the steps done and the seconds trained before.
struct Run {
  fs::path out, weights, sidecar;
  std::string stem;
  nlohmann::json meta = diffusion::new_sidecar();
  int done = 0;
  double seconds_before = 0;
};

// OUT (created) and the role's files in it.
Run open_run(const fs::path& out, diffusion::Role role) {
  Run run;
  run.out = out;
  fs::create_directories(run.out);
  run.stem = diffusion::role_name(role);
  run.weights = run.out / (run.stem + ".pt");
  run.sidecar = run.out / (run.stem + ".json");
  return run;
}

// The command line's model config for the data's windows.
diffusion::DenoiserConfig initial_config(const Numbers& n, diffusion::Role role, const diffusion::Dataset& train) {
  diffusion::DenoiserConfig config;
  config.role = role;
  config.channels = train.channels;
  config.frames = train.frames;
  config.width = static_cast<int>(n.width);
  config.layers = static_cast<int>(n.layers);
  config.seed = static_cast<int>(n.seed);
  return config;
}

// With OUT/ROLE.json and OUT/ROLE.pt there, the run resumes: the run's own config wins over the
// command line's (the weights have its shapes).
Status resume(Run* run, diffusion::DenoiserConfig* config) {
  if (!(fs::exists(run->sidecar) && fs::exists(run->weights))) return Status::Ok();
  std::ifstream in(run->sidecar);
  Status s = Status::Ok();
  try {
    run->meta = nlohmann::json::parse(in);
    run->done = run->meta.at("steps").get<int>();
    run->seconds_before = run->meta.value("training_seconds", 0.0);
  } catch (const std::exception& e) {
    s = ParseError(run->sidecar.string() + ": " + e.what());
  }
  if (s.ok()) s = diffusion::config_from_sidecar(run->meta, run->sidecar.string(), config);
  return s;
}

// The loss and the limb masks of the training steps; a resumed run keeps its own unless told, and
// a change restarts the best holdout loss (the losses are then incomparable; the sidecar records
// where). 0, or the exit code (a message printed).
int loss_and_masks(const cli::Args& args, const Numbers& n, const diffusion::DenoiserConfig& config,
                   const diffusion::Dataset& train, Run* run, diffusion::TrainOptions* t) {
  nlohmann::json& meta = run->meta;
  // l2: squared error of the normalised channels; l1: absolute error in the motion's units (each
  // channel weighted by its standard deviation).
  const std::string loss_kind = args.get("loss", meta.value("loss", "l2"));
  if (loss_kind == "l1") {
    t->channel_weight = train.std;
  } else if (loss_kind != "l2") {
    std::fprintf(stderr, "meo: --loss must be l2 or l1, not \"%s\"\n", loss_kind.c_str());
    return 2;
  }
  auto restart_best = [&](const char* at_step_key) {
    meta.erase("best");
    meta[at_step_key] = run->done;
  };
  if (run->done > 0 && meta.value("loss", "l2") != loss_kind) restart_best("loss_change_at_step");
  meta["loss"] = loss_kind;
  t->limb_share = args.has("limb-share") ? n.limb_share : meta.value("limb_share", 0.0);
  if (!(t->limb_share >= 0 && t->limb_share <= 1)) {
    std::fprintf(stderr, "meo: --limb-share must be in [0, 1], not %g\n", t->limb_share);
    return 2;
  }
  if (t->limb_share > 0 && config.role != diffusion::Role::kBody) {
    std::fprintf(stderr, "meo: --limb-share is for the body model (--role body); this run is --role %s\n",
                 diffusion::role_name(config.role));
    return 2;
  }
  if (run->done > 0 && meta.value("limb_share", 0.0) != t->limb_share) restart_best("limb_share_from_step");
  meta["limb_share"] = t->limb_share;
  return 0;
}

// The weights, then (for the lowest holdout loss so far) a copy as ROLE.best.pt, then the sidecar
// once. False (a message printed) when one cannot be written.
bool save(const cli::Args& args, const diffusion::Dataset& train, const diffusion::DenoiserConfig& config,
          diffusion::Denoiser& model, Clock::time_point start, int step, double loss, double holdout_loss, Run* run) {
  nlohmann::json& meta = run->meta;
  Status s = model.save(run->weights.string());
  const bool best =
      holdout_loss >= 0 && (!meta.contains("best") || holdout_loss < meta["best"]["holdout_loss"].get<double>());
  if (s.ok() && best) {
    std::error_code ec;
    const fs::path copy = run->out / (run->stem + ".best.pt");
    fs::copy_file(run->weights, copy, fs::copy_options::overwrite_existing, ec);
    if (ec) s = IoError(copy.string() + ": " + ec.message());
  }
  if (!s.ok()) {
    std::fprintf(stderr, "meo: %s\n", s.message().c_str());
    return false;
  }
  if (best) meta["best"] = {{"step", step}, {"holdout_loss", holdout_loss}};
  meta["steps"] = step;
  meta["training_seconds"] = run->seconds_before + std::chrono::duration<double>(Clock::now() - start).count();
  meta["config"] = diffusion::config_to_json(config);
  meta["features"] = {{"fps", train.fps}, {"mean", train.mean}, {"std", train.std}};
  meta["data"] = {{"train", args.get("data")}, {"holdout", args.get("holdout")}, {"files", train.files}};
  meta["meo_version"] = MEO_VERSION_STRING;
  meta["history"].push_back({{"step", step}, {"loss", loss}, {"holdout_loss", holdout_loss}});
  std::ofstream o(run->sidecar);
  o << meta.dump(2) << "\n";
  return static_cast<bool>(o);
}

// The steps after those done, the learning rate on a cosine from lr to a tenth of it; every
// --every steps (and at the last) the losses printed and a checkpoint saved. The exit code.
int train_steps(const cli::Args& args, const Numbers& n, const diffusion::Dataset& train,
                const std::optional<diffusion::Dataset>& holdout, const diffusion::DenoiserConfig& config,
                diffusion::Denoiser& model, diffusion::TrainOptions& t, Run* run) {
  const double steps = n.steps;
  const auto start = Clock::now();
  double recent = 0;
  int recent_n = 0;
  for (int step = run->done + 1; step <= static_cast<int>(steps); ++step) {
    t.learning_rate = n.lr * (0.1 + 0.9 * 0.5 * (1 + std::cos(M_PI * (step - 1) / std::max(1.0, steps))));
    recent += model.train_step(train.data, train.windows, t).loss;
    ++recent_n;
    if (step % static_cast<int>(n.every) == 0 || step == static_cast<int>(steps)) {
      const double loss = recent / recent_n;
      const double h = holdout ? model.evaluate(holdout->data, holdout->windows, t, 1234) : -1.0;
      const double per_step = std::chrono::duration<double>(Clock::now() - start).count() / (step - run->done);
      const double eta = per_step * (steps - step);
      std::printf("step %6d/%d  loss %.4f  holdout %s  %.2f s/step  ETA %dm%02ds\n", step, static_cast<int>(steps),
                  loss, h >= 0 ? std::to_string(h).substr(0, 6).c_str() : "-", per_step, static_cast<int>(eta) / 60,
                  static_cast<int>(eta) % 60);
      std::fflush(stdout);
      if (!save(args, train, config, model, start, step, loss, h, run)) return 1;
      recent = 0;
      recent_n = 0;
    }
  }
  std::printf("saved %s and %s\n", run->weights.c_str(), run->sidecar.c_str());
  return 0;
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
  if (!cli::parse_args(argc - 1, argv + 1, {}, valued_options(), &args)) return 2;
  if (!args.has("data") || !args.has("output")) return usage();
  // The residual in-betweener has its own trainer (tools/train_inbetween.cpp).
  if (args.get("role") == "inbetween") return cli::train_inbetween(args);
  Numbers n;
  if (!read_numbers(args, &n)) return 2;
  diffusion::Role role = diffusion::Role::kAll;
  if (args.has("role") && !diffusion::parse_role(args.get("role"), &role)) {
    std::fprintf(stderr, "meo: --role must be root, body, all or inbetween, not \"%s\"\n", args.get("role").c_str());
    return 2;
  }
  if (n.threads > 0) diffusion::set_threads(static_cast<int>(n.threads));
  std::optional<diffusion::Dataset> train, holdout;
  if (!load_data(args, &train, &holdout)) return 1;
  Run run = open_run(args.get("output"), role);
  diffusion::DenoiserConfig config = initial_config(n, role, *train);
  if (const Status s = resume(&run, &config); !s.ok()) {
    std::fprintf(stderr, "meo: %s\n", s.message().c_str());
    return 1;
  }
  // Dropout changes no shape, so --dropout applies to a resumed run too.
  if (args.has("dropout")) config.dropout = n.dropout;
  if (!(config.dropout >= 0 && config.dropout < 1)) {
    std::fprintf(stderr, "meo: --dropout must be in [0, 1)\n");
    return 2;
  }
  if (config.channels != train->channels || config.frames != train->frames) {
    std::fprintf(stderr, "meo: %s was trained on windows of %d frames x %d channels; %s has %d x %d\n",
                 run.sidecar.c_str(), config.frames, config.channels, args.get("data").c_str(), train->frames,
                 train->channels);
    return 1;
  }
  diffusion::Denoiser model(config);
  if (run.done > 0) {
    const Status s = model.load(run.weights.string());
    if (!s.ok()) {
      std::fprintf(stderr, "meo: %s\n", s.message().c_str());
      return 1;
    }
    std::printf("resuming at step %d from %s\n", run.done, run.weights.c_str());
  }
  diffusion::TrainOptions t;
  t.batch = static_cast<int>(n.batch);
  t.learning_rate = n.lr;
  t.fps = train->fps;
  if (const int rc = loss_and_masks(args, n, config, *train, &run, &t); rc != 0) return rc;
  std::printf("training: %d windows of %d frames x %d channels, %lld parameters, batch %d, %d steps\n", train->windows,
              train->frames, train->channels, static_cast<long long>(model.parameter_count()), t.batch,
              static_cast<int>(n.steps));
  return train_steps(args, n, *train, holdout, config, model, t, &run);
}
