// The diffusion ablation (issue 4, the paper's Table 2 in kind): MEO edits on 3 s clips of the
// holdout split, 3 programs per clip drawn from every operator kind (1-3 MEOs each), run with the
// spline infill, the diffusion engine (root model, then body model) and a single-stage variant (the
// body model alone, on the spline's root). For each, and for the unedited sources: FID_g and FID_k
// against 3 s windows of the holdout set (taken between the edit clips' starts), foot skating,
// G-MPJPE to the source, Fidelity-Auto and latency per edit; a "keyframes only" row (the edited
// poses at the keyframes, the source everywhere else: no infill at all) shows what the edits alone do
// to FID_g. A paired bootstrap gives the spread of the FID_g comparisons at this sample size. Then
// the same infills on gaps cut into the holdout clips, where the truth is known (mask_gap): how far
// each is from the truth, and FID_g / FID_k / foot skating with no edit content in the way. Then the
// DDIM step sweep (1000 / 100 / 50 / 20 / 10 steps): FID_g and time per edit. Prints Markdown;
// scripts/diffusion_bench.sh puts it into docs/BENCHMARKS.md.
// Usage: diffusion_bench [--model-dir DIR] [--mocap DIR] [--steps N] [--guide W] [--sweep-edits N] [--no-sweep]
//                        [--draws N]        (bootstrap draws, default 1000)
//                        [--features DIR]   (DIR/ROW.tsv: each motion's 32 geometric features, for a closer look)
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <random>
#include <string>
#include <vector>

#include "fid_bootstrap.hpp"
#include "meo/core/bvh/bvh_reader.hpp"
#include "meo/core/engine/engine.hpp"
#include "meo/core/engine/spline_infiller.hpp"
#include "meo/core/fk.hpp"
#include "meo/core/metrics/masked_gap.hpp"
#include "meo/core/metrics/motion_features.hpp"
#include "meo/core/program/parser.hpp"
#include "meo/core/resample.hpp"
#include "meo/core/rig/retarget.hpp"
#include "meo/diffusion/dataset.hpp"
#include "meo/diffusion/diffusion_infiller.hpp"

namespace {

using Clock = std::chrono::steady_clock;
namespace fs = std::filesystem;

struct Clip {
  std::string name;
  meo::Motion motion;
  double height = 0;
};

// Each program is a list of MEO lines; clips take them in turn, so every kind appears.
const std::vector<std::vector<std::string>> kPrograms = {
    {R"(do_rotate("left_hip", "flex", when_joint("left_foot", "highest"), amount="a_lot"))"},
    {R"(do_translate("right_hand", "up", at_global_moment("middle_of_motion")))"},
    {R"(do_relative_translate("left_hand", "head", "above", at_frame(30), at_frame(60)))",
     R"(do_rotate("head", "flex", at_global_moment("middle_of_motion")))"},
    {R"(do_fix_joint("right_foot", "in_place", at_frame(20), at_frame(50)))",
     R"(do_translate("left_hand", "forward", at_global_moment("middle_of_motion"), amount="a_lot"))"},
    {R"(do_change_speed("slow", before_joint("right_hand", "highest"), after_joint("right_hand", "highest")))",
     R"(do_rotate("right_shoulder", "abduct", when_joint("right_hand", "highest")))"},
    {R"(do_translate("waist", "down", at_global_moment("middle_of_motion")))",
     R"(do_rotate("left_elbow", "flex", at_global_moment("middle_of_motion")))",
     R"(do_translate("right_foot", "forward", when_joint("right_foot", "highest")))"},
    {R"(do_rotate("right_knee", "flex", when_joint("right_foot", "highest"), amount="a_lot"))"},
    {R"(do_relative_translate("right_hand", "left_hand", "contact", at_global_moment("middle_of_motion")))",
     R"(do_change_speed("fast", at_frame(10), at_frame(40)))"},
    {R"(do_translate("left_foot", "up", when_joint("left_foot", "highest"), amount="a_lot"))",
     R"(do_rotate("waist", "extend", at_global_moment("middle_of_motion")))"},
};

meo::program::Program parse(const std::vector<std::string>& lines) {
  std::string text = "def edit():\n    load_motion(\"motion_0\")\n";
  for (const auto& l : lines) text += "    " + l + "\n";
  text += "    save_motion(\"motion_1\")\n";
  auto p = meo::program::parse_program(text);
  if (!p.ok()) {
    std::fprintf(stderr, "bench program does not parse: %s\n%s", p.status().message().c_str(), text.c_str());
    std::exit(1);
  }
  return *p;
}

struct Edit {
  const Clip* clip;
  meo::program::Program program;
};

struct Row {
  std::string name;
  std::vector<meo::Motion> motions;
  double g_mpjpe = 0, latency_median = 0, latency_mean = 0, infill_median = 0;
  int passed = 0, checked = 0, failed_edits = 0;
};

double median(std::vector<double> v) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

Row run(const std::string& name, const std::vector<Edit>& edits, meo::Infiller* infiller,
        double window_seconds = meo::EngineOptions{}.window_seconds) {
  Row row;
  row.name = name;
  std::vector<double> times, infill;
  for (const Edit& e : edits) {
    meo::EditInput in;
    in.loaded = &e.clip->motion;
    in.body_height = e.clip->height;
    meo::EngineOptions o;
    o.infiller = infiller;
    o.window_seconds = window_seconds;
    const auto t0 = Clock::now();
    auto r = meo::run_program(e.program, in, o);
    times.push_back(std::chrono::duration<double, std::milli>(Clock::now() - t0).count());
    if (!r.ok()) {
      ++row.failed_edits;
      row.motions.push_back(e.clip->motion);
      continue;
    }
    row.g_mpjpe += r->report.g_mpjpe;
    infill.push_back(r->report.times.infill);
    row.checked += r->report.fidelity_total;
    row.passed += r->report.fidelity_passed;
    row.motions.push_back(std::move(r->motion));
  }
  row.g_mpjpe /= std::max<size_t>(1, edits.size());
  row.latency_median = median(times);
  row.infill_median = median(infill);
  for (double t : times) row.latency_mean += t / static_cast<double>(times.size());
  return row;
}

std::vector<const meo::Motion*> pointers(const std::vector<meo::Motion>& v) {
  std::vector<const meo::Motion*> out;
  for (const auto& m : v) out.push_back(&m);
  return out;
}

// The fastest any joint moves between two frames (m/s): a glitch shows as tens of m/s.
double peak_joint_speed(const meo::Motion& m) {
  double peak = 0;
  meo::WorldPose p, q;
  meo::compute_world_pose(m, 0, &p);
  for (int f = 1; f < m.frame_count(); ++f) {
    meo::compute_world_pose(m, f, &q);
    for (size_t j = 0; j < p.positions.size(); ++j) {
      peak = std::max(peak, (q.positions[j] - p.positions[j]).norm() * m.fps());
    }
    std::swap(p, q);
  }
  return peak;
}

int count_glitches(const std::vector<meo::Motion>& v) {
  int n = 0;
  for (const auto& m : v) n += peak_joint_speed(m) > 15.0 ? 1 : 0;
  return n;
}

double mean_skating(const std::vector<meo::Motion>& v) {
  double s = 0;
  for (const auto& m : v) s += meo::foot_skating(m);
  return s / std::max<size_t>(1, v.size());
}

// Each motion's 32 geometric features, a row each.
Eigen::MatrixXd geometric_matrix(const std::vector<meo::Motion>& set) {
  Eigen::MatrixXd m(static_cast<Eigen::Index>(set.size()), meo::kGeometricFeatures);
  for (size_t i = 0; i < set.size(); ++i) m.row(static_cast<Eigen::Index>(i)) = meo::geometric_features(set[i]);
  return m;
}

// The part of FID_g that the feature means make, |mean_a - mean_b|^2 (the rest is the covariances'):
// what an edit changes in the body relations it holds, whatever the infill.
double mean_term(const std::vector<meo::Motion>& a, const std::vector<meo::Motion>& b) {
  return (geometric_matrix(a).colwise().mean() - geometric_matrix(b).colwise().mean()).squaredNorm();
}

// A control for the gap table: the spline infill plus a random change of the size the diffusion's
// is (a fixed random rotation per joint, faded in and out by sin^2(2 pi t) over each window, so zero
// at its ends and at the gap's middle keyframe). If FID_g fell for any change of that size, it
// would say nothing about the diffusion's.
class RandomOffsets : public meo::Infiller {
 public:
  RandomOffsets(double sigma, unsigned seed) : sigma_(sigma), rng_(seed) {}
  const char* name() const override { return "spline + random offsets"; }
  meo::Expected<meo::Motion> infill(const meo::ConstraintSet& c) override {
    auto m = spline_.infill(c);
    if (!m.ok()) return m;
    std::normal_distribution<double> normal(0, sigma_);
    for (const auto& w : c.windows) {
      for (int j = 1; j < m->joint_count(); ++j) {
        const meo::Vec3 v(normal(rng_), normal(rng_), normal(rng_));
        for (int f = w.first; f <= w.last; ++f) {
          const double t = static_cast<double>(f - w.first + 1) / (w.last - w.first + 2);
          const double e = std::pow(std::sin(2 * M_PI * t), 2);
          if (v.norm() * e > 1e-12)
            m->rotation(f, j) = meo::Quat(Eigen::AngleAxisd(e * v.norm(), v.normalized())) * m->rotation(f, j);
        }
      }
    }
    return m;
  }

 private:
  double sigma_;
  std::mt19937 rng_;
  meo::SplineInfiller spline_;
};

// No infill: the edited poses at the keyframes and the source everywhere else (a motion that jumps).
// What the edits alone do to the features, whatever fills the windows.
class KeyframesOnly : public meo::Infiller {
 public:
  const char* name() const override { return "keyframes only"; }
  meo::Expected<meo::Motion> infill(const meo::ConstraintSet& c) override { return *c.keyed; }
};

// The bootstrap's spread for each row: its FID_g minus the `base` row's, and its ratio to the
// `source` row's (the 1.3 the issue asks for).
template <typename Rows>  // a vector of rows with .name and .motions
void print_spread(const Rows& rows, const std::vector<meo::Motion>& reference, size_t base, size_t source, int draws) {
  std::vector<Eigen::MatrixXd> features;
  for (const auto& r : rows) features.push_back(geometric_matrix(r.motions));
  const Eigen::MatrixXd ref = geometric_matrix(reference);
  const auto boot = bench::bootstrap_fid(features, ref, draws, 1);
  std::vector<double> point;
  for (const auto& f : features) {
    const auto d = meo::frechet_distance(f, ref);
    point.push_back(d.ok() ? *d : 0.0);
  }
  std::printf(
      "| FID_g of | minus %s: measured | bootstrap 5%% / median / 95%% | draws below | ratio to %s: measured "
      "| bootstrap 5%% / median / 95%% | draws at most 1.3 |\n|---|---|---|---|---|---|---|\n",
      rows[base].name.c_str(), rows[source].name.c_str());
  for (size_t r = 0; r < rows.size(); ++r) {
    if (r == base || r == source) continue;
    const auto d = bench::interval(bench::differences(boot[r], boot[base]), 0.0);
    const auto q = bench::interval(bench::ratios(boot[r], boot[source]), 1.3 + 1e-12);
    std::printf("| %s | %+.4f | %+.4f / %+.4f / %+.4f | %.0f%% | %.2f | %.2f / %.2f / %.2f | %.0f%% |\n",
                rows[r].name.c_str(), point[r] - point[base], d.low, d.median, d.high, 100 * d.share_below,
                point[r] / std::max(1e-12, point[source]), q.low, q.median, q.high, 100 * q.share_below);
  }
}

// Gaps of 1.5 s cut into each clip (mask_gap), centred at 1, 1.5 and 2 s, the real pose keyed in the
// middle: the infills against the truth they should bring back. Rows: the truth, the straight
// interpolation, then `infillers`; the first of those (the spline) is the one the others are
// compared with.
void gap_table(const std::vector<Clip>& clips, const std::vector<meo::Motion>& reference,
               const std::vector<std::pair<std::string, meo::Infiller*>>& infillers, int draws) {
  struct GapRow {
    std::string name;
    meo::Infiller* infiller = nullptr;
    std::vector<meo::Motion> motions;
    std::vector<double> ms;
    double joint = 0, rotation = 0, apart = 0;  // apart: mean joint distance from the spline infill
  };
  std::vector<GapRow> rows = {{"truth (the holdout clips)", nullptr, {}, {}, 0, 0},
                              {"straight interpolation (no keyframe)", nullptr, {}, {}, 0, 0}};
  for (const auto& [name, infiller] : infillers) rows.push_back({name, infiller, {}, {}, 0, 0});
  int gaps = 0;
  for (const Clip& c : clips) {
    const double fps = c.motion.fps();
    for (double centre : {1.0, 1.5, 2.0}) {
      const auto gap = meo::mask_gap(c.motion, static_cast<int>(std::lround(centre * fps)),
                                     static_cast<int>(std::lround(0.75 * fps)));
      if (!gap.ok()) continue;
      const meo::ConstraintSet constraints = gap->constraints();
      const meo::Window w = constraints.windows[0];
      ++gaps;
      rows[0].motions.push_back(c.motion);
      rows[1].motions.push_back(gap->source);
      for (GapRow& r : rows) {
        if (r.infiller) {
          const auto t0 = Clock::now();
          auto filled = r.infiller->infill(constraints);
          r.ms.push_back(std::chrono::duration<double, std::milli>(Clock::now() - t0).count());
          r.motions.push_back(filled.ok() ? std::move(*filled) : gap->source);
        }
        r.joint += meo::gap_joint_error(c.motion, r.motions.back(), w);
        r.rotation += meo::gap_rotation_error(c.motion, r.motions.back(), w);
      }
      for (size_t k = 3; k < rows.size(); ++k)
        rows[k].apart += meo::gap_joint_error(rows[2].motions.back(), rows[k].motions.back(), w);
    }
  }
  std::printf(
      "\nGaps with the truth known: %d gaps of 1.5 s (mask_gap) in the same clips, centred at 1, 1.5 and 2 s, the "
      "real pose keyed in the middle; no edit, so FID_g here measures only the infill.\n\n"
      "| motions | joint error in the gap (m) | rotation error (rad) | from the spline infill (m) "
      "| FID_g (of it, means) | FID_k | foot skating | infill median ms |\n|---|---|---|---|---|---|---|---|\n",
      gaps);
  const double truth_skating = mean_skating(rows[0].motions);
  const auto ref = pointers(reference);
  for (const GapRow& r : rows) {
    const auto set = pointers(r.motions);
    const auto g = meo::fid_geometric(set, ref), k = meo::fid_kinetic(set, ref);
    const double sk = mean_skating(r.motions);
    if (&r == &rows[0]) {
      std::printf("| %s | - | - | - | %.4f (%.4f) | %.1f | %.4f (1.00x) | - |\n", r.name.c_str(), g.ok() ? *g : -1,
                  mean_term(r.motions, reference), k.ok() ? *k : -1, sk);
      continue;
    }
    char ms[32] = "-", apart[32] = "-";
    if (!r.ms.empty()) std::snprintf(ms, sizeof ms, "%.1f", median(r.ms));
    if (&r - rows.data() >= 3) std::snprintf(apart, sizeof apart, "%.4f", r.apart / gaps);
    std::printf("| %s | %.4f | %.4f | %s | %.4f (%.4f) | %.1f | %.4f (%.2fx) | %s |\n", r.name.c_str(), r.joint / gaps,
                r.rotation / gaps, apart, g.ok() ? *g : -1, mean_term(r.motions, reference), k.ok() ? *k : -1, sk,
                sk / std::max(1e-9, truth_skating), ms);
  }
  std::printf("\nThe gap table's FID_g comparisons over %d bootstrap draws:\n\n", draws);
  print_spread(rows, reference, 2, 0, draws);
}

}  // namespace

int main(int argc, char** argv) {
  std::string mocap = MEO_MOCAP_DIR, model_dir, features_dir;
  int sweep_edits = -1, steps = 0, draws = 1000;
  double guide = -1;
  bool sweep = true;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--model-dir" && i + 1 < argc) {
      model_dir = argv[++i];
    } else if (a == "--mocap" && i + 1 < argc) {
      mocap = argv[++i];
    } else if (a == "--sweep-edits" && i + 1 < argc) {
      sweep_edits = std::atoi(argv[++i]);
    } else if (a == "--steps" && i + 1 < argc) {
      steps = std::atoi(argv[++i]);
    } else if (a == "--guide" && i + 1 < argc) {
      guide = std::atof(argv[++i]);
    } else if (a == "--draws" && i + 1 < argc) {
      draws = std::max(1, std::atoi(argv[++i]));
    } else if (a == "--features" && i + 1 < argc) {
      features_dir = argv[++i];
    } else if (a == "--no-sweep") {
      sweep = false;
    } else {
      std::fprintf(stderr,
                   "usage: diffusion_bench [--model-dir DIR] [--mocap DIR] [--steps N] [--guide W] [--sweep-edits N]"
                   " [--no-sweep] [--draws N] [--features DIR]\n");
      return 2;
    }
  }
  auto model = meo::diffusion::shared_model(model_dir);
  if (!model.ok()) {
    std::fprintf(stderr, "diffusion_bench: %s\n", model.status().message().c_str());
    return 1;
  }
  auto manifest = meo::diffusion::read_manifest(mocap + "/MANIFEST.tsv");
  if (!manifest.ok()) {
    std::fprintf(stderr, "diffusion_bench: %s\n", manifest.status().message().c_str());
    return 1;
  }
  // 3 s edit clips every 3 s of each holdout file; reference windows of 3 s every 1 s from 0.5 s.
  std::vector<Clip> clips;
  std::vector<meo::Motion> reference;
  for (const auto& e : *manifest) {
    if (e.split != "holdout") continue;
    meo::BvhReadOptions ro;
    ro.fps_override = e.true_fps;
    auto src = meo::read_bvh_file(mocap + "/" + e.path, ro);
    if (!src.ok()) continue;
    auto canon = meo::retarget_to_canonical(*src);
    if (!canon.ok()) continue;
    const meo::Motion& m = canon->motion;
    const int lead = canon->binding.lead_in_frames;
    const int len = static_cast<int>(std::lround(3.0 * m.fps()));
    for (int first = lead; first + len <= m.frame_count(); first += len) {
      auto c = meo::clip(m, first, len);
      if (c.ok()) clips.push_back({e.path + "@" + std::to_string(first), *c, canon->binding.body_height});
    }
    const int step = static_cast<int>(std::lround(m.fps()));
    for (int first = lead + step / 2; first + len <= m.frame_count(); first += step) {
      auto c = meo::clip(m, first, len);
      if (c.ok()) reference.push_back(*c);
    }
  }
  std::vector<Edit> edits;
  for (size_t i = 0; i < clips.size(); ++i) {
    for (size_t k = 0; k < 3; ++k) edits.push_back({&clips[i], parse(kPrograms[(3 * i + k) % kPrograms.size()])});
  }
  std::fprintf(stderr, "%zu clips, %zu edits, %zu reference windows\n", clips.size(), edits.size(), reference.size());

  meo::SplineInfiller spline;
  meo::diffusion::DiffusionOptions two, one;
  for (auto* o : {&two, &one}) {
    if (steps > 0) o->steps = steps;
    if (guide >= 0) o->guide_weight = guide;
  }
  one.two_stage = false;
  meo::diffusion::DiffusionInfiller diffusion(*model, two), single(*model, one);
  std::vector<Row> rows;
  {
    Row source;
    source.name = "source motions";
    for (const Edit& e : edits) source.motions.push_back(e.clip->motion);
    rows.push_back(std::move(source));
  }
  rows.push_back(run("diffusion (root + body)", edits, &diffusion));
  std::fprintf(stderr, "diffusion done\n");
  rows.push_back(run("single-stage (body only)", edits, &single));
  std::fprintf(stderr, "single-stage done\n");
  rows.push_back(run("spline only", edits, &spline));
  KeyframesOnly keyframes;
  rows.push_back(run("keyframes only (no infill)", edits, &keyframes));
  // How FID_g follows the edits' footprint: the spline with shorter and longer transitions.
  rows.push_back(run("spline, 0.4 s transitions", edits, &spline, 0.4));
  rows.push_back(run("spline, 1.2 s transitions", edits, &spline, 1.2));

  const auto ref = pointers(reference);
  if (!features_dir.empty()) {
    fs::create_directories(features_dir);
    auto dump = [&](const std::string& name, const std::vector<meo::Motion>& set) {
      FILE* f = std::fopen((fs::path(features_dir) / (name + ".tsv")).c_str(), "w");
      if (!f) return;
      for (const auto& m : set) {
        const Eigen::VectorXd v = meo::geometric_features(m);
        for (int k = 0; k < v.size(); ++k) std::fprintf(f, k ? "\t%.5f" : "%.5f", v[k]);
        std::fprintf(f, "\n");
      }
      std::fclose(f);
    };
    dump("reference", reference);
    const char* names[] = {"source", "diffusion", "single", "spline", "keyframes"};
    for (size_t r = 0; r < rows.size() && r < 5; ++r) dump(names[r], rows[r].motions);
  }
  const double source_skating = mean_skating(rows[0].motions);
  std::printf(
      "%zu edits (%zu holdout clips of 3 s x 3 programs of 1-3 MEOs, every operator kind); FID against %zu\n"
      "holdout windows of 3 s; model: %d root + %d body training steps, %d DDIM steps.\n\n",
      edits.size(), clips.size(), reference.size(), (*model)->root_steps, (*model)->body_steps, two.steps);
  std::printf(
      "| motions | FID_g (of it, means) | FID_k | foot skating | G-MPJPE (m) | Fidelity-Auto | latency median / mean "
      "(ms) | joint > "
      "15 m/s |\n");
  std::printf("|---|---|---|---|---|---|---|---|\n");
  for (const Row& r : rows) {
    const auto set = pointers(r.motions);
    const auto g = meo::fid_geometric(set, ref), k = meo::fid_kinetic(set, ref);
    const double fg = g.ok() ? *g : -1, fk = k.ok() ? *k : -1;
    const double means = mean_term(r.motions, reference);
    const double sk = mean_skating(r.motions);
    if (r.checked == 0) {
      std::printf("| %s | %.4f (%.4f) | %.1f | %.4f (1.00x) | - | - | - | %d |\n", r.name.c_str(), fg, means, fk, sk,
                  count_glitches(r.motions));
    } else {
      std::printf("| %s | %.4f (%.4f) | %.1f | %.4f (%.2fx) | %.4f | %.1f%% (%d/%d) | %.1f / %.1f | %d |\n",
                  r.name.c_str(), fg, means, fk, sk, sk / std::max(1e-9, source_skating), r.g_mpjpe,
                  100.0 * r.passed / r.checked, r.passed, r.checked, r.latency_median, r.latency_mean,
                  count_glitches(r.motions));
    }
    if (r.failed_edits) std::printf("\n(%s: %d edits failed and count as unedited)\n", r.name.c_str(), r.failed_edits);
  }
  std::printf("\nThe FID_g comparisons over %d bootstrap draws of the edits and the reference windows:\n\n", draws);
  print_spread(rows, reference, 3, 0, draws);
  std::fflush(stdout);
  RandomOffsets control(0.02, 1);  // about as far from the spline as the diffusion (the table says)
  gap_table(clips, reference,
            {{"spline only", &spline},
             {"diffusion (root + body)", &diffusion},
             {"single-stage (body only)", &single},
             {"spline + random offsets (control)", &control}},
            draws);
  std::fflush(stdout);
  if (!sweep) return 0;

  std::vector<Edit> subset = edits;
  if (sweep_edits > 0 && sweep_edits < static_cast<int>(subset.size())) subset.resize(static_cast<size_t>(sweep_edits));
  std::printf("\nDDIM step sweep on %zu of the edits (diffusion, root + body):\n\n", subset.size());
  std::printf(
      "| steps | FID_g | FID_g vs 1000 steps | sampler (infill stage) median ms | speed-up vs 1000 | whole edit median "
      "ms |\n"
      "|---|---|---|---|---|---|\n");
  double base = 0, base_fid = 0;
  for (int sweep_steps : {1000, 100, 50, 20, 10}) {
    meo::diffusion::DiffusionOptions o = two;
    o.steps = sweep_steps;
    meo::diffusion::DiffusionInfiller d(*model, o);
    const Row r = run(std::to_string(sweep_steps), subset, &d);
    const auto g = meo::fid_geometric(pointers(r.motions), ref);
    const double fid = g.ok() ? *g : -1.0;
    if (sweep_steps == 1000) {
      base = r.infill_median;
      base_fid = fid;
    }
    std::printf("| %d | %.4f | %+.1f%% | %.1f | %.1fx | %.1f |\n", sweep_steps, fid,
                100.0 * (fid - base_fid) / std::max(1e-12, base_fid), r.infill_median,
                base / std::max(1e-9, r.infill_median), r.latency_median);
    std::fflush(stdout);
    std::fprintf(stderr, "sweep %d done\n", sweep_steps);
  }
  return 0;
}
