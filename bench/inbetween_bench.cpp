// The in-betweening benchmark (issue 15; docs/BENCHMARKS.md, "In-betweening"): gaps of 0.5, 1, 2 and
// 3 s cut into clips of one split where the truth is known, with and without the real pose keyed at
// the gap's middle, filled through meo's in-betweening (meo/core/engine/inbetween.hpp: the frames
// strictly inside the gap unknown, the ends and keys kept) by: holding the last known frame
// (zero velocity), straight interpolation (linear root, slerp per joint, through the key), the
// spline infill, the learned infill at its default steps and its one-step estimate. Metrics over
// the frames inside the gap: joint position, rotation, velocity and acceleration error against the
// truth, foot skating and ground penetration, FID_g / FID_k of the gap excerpts against the truth's;
// a paired bootstrap over the gaps gives the 95% interval of the learned/spline joint-error ratio.
// Then the latency of inbetween_source on whole clips (the `meo inbetween` path without file I/O).
// The residual in-betweener (docs/DIFFUSION.md, "Residual in-betweener") is a row too, with its own
// ratio and interval, when its model (inbetween.json) is found; and the mean horizontal speed of the
// feet on the ground (m/s, the truth's beside it) for every row.
// Usage: inbetween_bench [--split holdout|train] [--every N] (every Nth file of the split)
//                        [--model-dir DIR] [--steps N] [--guide W] [--draws N] [--mocap DIR]
//                        [--residual-dir DIR]
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "meo/core/bvh/bvh_reader.hpp"
#include "meo/core/engine/inbetween.hpp"
#include "meo/core/engine/spline_infiller.hpp"
#include "meo/core/fk.hpp"
#include "meo/core/metrics/masked_gap.hpp"
#include "meo/core/metrics/motion_features.hpp"
#include "meo/core/resample.hpp"
#include "meo/core/rig/canonical_body.hpp"
#include "meo/core/rig/retarget.hpp"
#include "meo/diffusion/dataset.hpp"
#include "meo/diffusion/diffusion_infiller.hpp"
#include "meo/diffusion/residual_infiller.hpp"

namespace {

using Clock = std::chrono::steady_clock;

struct Metrics {
  double joint = 0, rotation = 0, velocity = 0, acceleration = 0, skating = 0, penetration = 0, foot_speed = 0;
};

// Mean horizontal speed (m/s) of the lower of ankle and toe on the frames a foot is on the ground
// (within 5 cm of the excerpt's lowest foot point), as foot_skating counts contacts.
double ground_foot_speed(const meo::Motion& m) {
  using namespace meo::canonical;
  const int n = m.frame_count();
  const auto pos = meo::compute_world_positions(m, 0, n);
  auto at = [&](int f, int j) { return pos[static_cast<size_t>(f) * kJointCount + static_cast<size_t>(j)]; };
  double floor = 1e9, sum = 0;
  int contacts = 0;
  for (int f = 0; f < n; ++f) {
    for (int j : {kLeftAnkle, kRightAnkle, kLeftFoot, kRightFoot}) floor = std::min(floor, at(f, j).y());
  }
  for (int f = 1; f < n; ++f) {
    for (auto [ankle, toe] : {std::pair<int, int>{kLeftAnkle, kLeftFoot}, {kRightAnkle, kRightFoot}}) {
      const int low = at(f, toe).y() < at(f, ankle).y() ? toe : ankle;
      if (at(f, low).y() - floor > 0.05) continue;
      meo::Vec3 d = at(f, low) - at(f - 1, low);
      d.y() = 0;
      sum += d.norm() * m.fps();
      ++contacts;
    }
  }
  return contacts ? sum / contacts : 0.0;
}

double median(std::vector<double> v) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

std::vector<std::vector<meo::Vec3>> positions(const meo::Motion& m, int first, int last) {
  std::vector<std::vector<meo::Vec3>> out;
  meo::WorldPose p;
  for (int f = first; f <= last; ++f) {
    meo::compute_world_pose(m, f, &p);
    out.push_back(p.positions);
  }
  return out;
}

// Over the gap: positions on frames from+1..to-1, velocities on from..to-1 (the step into each
// frame), accelerations on from..to; every joint.
Metrics measure(const meo::Motion& truth, const meo::Motion& m, const meo::GapFrames& g) {
  Metrics r;
  const meo::Window inside{g.from + 1, g.to - 1};
  r.joint = meo::gap_joint_error(truth, m, inside);
  r.rotation = meo::gap_rotation_error(truth, m, inside);
  const int a = std::max(0, g.from - 1), b = std::min(truth.frame_count() - 1, g.to + 1);
  const auto pt = positions(truth, a, b), pm = positions(m, a, b);
  const double fps = truth.fps();
  double sv = 0, sa = 0;
  int nv = 0, na = 0;
  for (int f = g.from; f <= g.to; ++f) {
    const size_t i = static_cast<size_t>(f - a);
    for (size_t j = 0; j < pt[i].size(); ++j) {
      if (f < g.to && i + 1 < pt.size()) {
        sv += ((pm[i + 1][j] - pm[i][j]) - (pt[i + 1][j] - pt[i][j])).norm() * fps;
        ++nv;
      }
      if (i >= 1 && i + 1 < pt.size()) {
        const meo::Vec3 am = pm[i + 1][j] - 2 * pm[i][j] + pm[i - 1][j];
        const meo::Vec3 at = pt[i + 1][j] - 2 * pt[i][j] + pt[i - 1][j];
        sa += (am - at).norm() * fps * fps;
        ++na;
      }
    }
  }
  r.velocity = sv / std::max(1, nv);
  r.acceleration = sa / std::max(1, na);
  // Ground penetration: the deepest joint below the floor (y = 0), averaged over the gap's frames.
  double pen = 0;
  for (int f = g.from + 1; f < g.to; ++f) {
    double low = 0;
    for (const meo::Vec3& p : pm[static_cast<size_t>(f - a)]) low = std::min(low, p.y());
    pen += -low;
  }
  r.penetration = pen / (g.to - g.from - 1);
  auto excerpt = meo::clip(m, g.from, g.to - g.from + 1);
  r.skating = excerpt.ok() ? meo::foot_skating(*excerpt) : 0;
  r.foot_speed = excerpt.ok() ? ground_foot_speed(*excerpt) : 0;
  return r;
}

struct Method {
  std::string name;
  meo::Infiller* infiller = nullptr;  // nullptr: a baseline computed directly
  int baseline = 0;                   // 1 hold, 2 straight
  std::vector<Metrics> per_gap;
  std::vector<meo::Motion> excerpts;  // the gap's frames, for FID
  std::vector<double> ms;
};

struct Gap {
  meo::Motion truth;  // an excerpt of the clip around the gap
  meo::GapFrames frames;
};

// Paired bootstrap over gaps of sum(a) / sum(b): the point and the 95% interval.
void ratio_interval(const std::vector<double>& a, const std::vector<double>& b, int draws, double* point, double* lo,
                    double* hi) {
  const size_t n = a.size();
  double sa = 0, sb = 0;
  for (size_t i = 0; i < n; ++i) {
    sa += a[i];
    sb += b[i];
  }
  *point = sa / std::max(1e-12, sb);
  std::mt19937 rng(1);
  std::uniform_int_distribution<size_t> pick(0, n - 1);
  std::vector<double> r;
  for (int d = 0; d < draws; ++d) {
    double x = 0, y = 0;
    for (size_t i = 0; i < n; ++i) {
      const size_t k = pick(rng);
      x += a[k];
      y += b[k];
    }
    r.push_back(x / std::max(1e-12, y));
  }
  std::sort(r.begin(), r.end());
  *lo = r[static_cast<size_t>(0.025 * (r.size() - 1))];
  *hi = r[static_cast<size_t>(0.975 * (r.size() - 1))];
}

}  // namespace

int main(int argc, char** argv) {
  std::string mocap = MEO_MOCAP_DIR, model_dir, split = "holdout", residual_dir;
  int steps = 0, draws = 1000, every = 1;
  double guide = -1;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--model-dir" && i + 1 < argc) {
      model_dir = argv[++i];
    } else if (a == "--residual-dir" && i + 1 < argc) {
      residual_dir = argv[++i];
    } else if (a == "--mocap" && i + 1 < argc) {
      mocap = argv[++i];
    } else if (a == "--split" && i + 1 < argc) {
      split = argv[++i];
    } else if (a == "--every" && i + 1 < argc) {
      every = std::max(1, std::atoi(argv[++i]));
    } else if (a == "--steps" && i + 1 < argc) {
      steps = std::atoi(argv[++i]);
    } else if (a == "--guide" && i + 1 < argc) {
      guide = std::atof(argv[++i]);
    } else if (a == "--draws" && i + 1 < argc) {
      draws = std::max(1, std::atoi(argv[++i]));
    } else {
      std::fprintf(stderr,
                   "usage: inbetween_bench [--split holdout|train] [--every N] [--model-dir DIR] [--steps N] "
                   "[--guide W] [--draws N] [--mocap DIR] [--residual-dir DIR]\n");
      return 2;
    }
  }
  if (split != "holdout" && split != "train") {
    std::fprintf(stderr, "inbetween_bench: --split must be holdout or train (eval-only files are never used)\n");
    return 2;
  }
  auto model = meo::diffusion::shared_model(model_dir);
  if (!model.ok()) {
    std::fprintf(stderr, "inbetween_bench: %s\n", model.status().message().c_str());
    return 1;
  }
  auto manifest = meo::diffusion::read_manifest(mocap + "/MANIFEST.tsv");
  if (!manifest.ok()) {
    std::fprintf(stderr, "inbetween_bench: %s\n", manifest.status().message().c_str());
    return 1;
  }
  const std::vector<double> lengths = {0.5, 1.0, 2.0, 3.0};
  const double context = 1.0, spacing = 2.0;  // known motion each side of a gap; gaps start every 2 s
  // [length][key]
  std::vector<std::vector<std::vector<Gap>>> gaps(lengths.size(), std::vector<std::vector<Gap>>(2));
  struct Whole {
    std::string name;
    meo::Motion source;
    meo::Retargeted canon;
  };
  std::vector<Whole> whole;  // for the latency measurement
  int files = 0, seen = 0;
  double seconds = 0;
  for (const auto& e : *manifest) {
    if (e.split != split) continue;
    if (seen++ % every != 0) continue;
    meo::BvhReadOptions ro;
    ro.fps_override = e.true_fps;
    auto src = meo::read_bvh_file(mocap + "/" + e.path, ro);
    if (!src.ok()) continue;
    auto canon = meo::retarget_to_canonical(*src);
    if (!canon.ok()) continue;
    const meo::Motion& m = canon->motion;
    const double fps = m.fps();
    const int lead = canon->binding.lead_in_frames;
    ++files;
    seconds += (m.frame_count() - lead) / fps;
    if (whole.size() < 4 && m.duration() > 5) whole.push_back({e.path, *src, *canon});
    for (size_t li = 0; li < lengths.size(); ++li) {
      const int ctx = static_cast<int>(std::lround(context * fps)),
                len = static_cast<int>(std::lround(lengths[li] * fps));
      for (int from = lead + ctx; from + len + ctx < m.frame_count();
           from += static_cast<int>(std::lround(spacing * fps))) {
        auto ex = meo::clip(m, from - ctx, len + 2 * ctx + 1);
        if (!ex.ok()) continue;
        for (int key = 0; key < 2; ++key) {
          meo::GapFrames g;
          g.from = ctx;
          g.to = ctx + len;
          if (key) g.keys = {ctx + len / 2};
          gaps[li][static_cast<size_t>(key)].push_back({*ex, g});
        }
      }
    }
  }
  meo::SplineInfiller spline;
  meo::diffusion::DiffusionOptions def, one;
  if (steps > 0) def.steps = steps;
  if (guide >= 0) def.guide_weight = guide;
  one.steps = 1;
  one.guide_weight = 0;  // with the full guide weight a single step returns the guide (the spline) itself
  meo::diffusion::DiffusionInfiller learned(*model, def), learned1(*model, one);
  auto residual_model = meo::diffusion::shared_residual_model(residual_dir);
  if (!residual_model.ok())
    std::printf("(no residual in-betweener: %s)\n\n", residual_model.status().message().c_str());
  std::unique_ptr<meo::diffusion::ResidualInfiller> residual;
  if (residual_model.ok()) residual = std::make_unique<meo::diffusion::ResidualInfiller>(*residual_model);
  char learned_name[96];
  std::snprintf(learned_name, sizeof learned_name, "learned, %d steps%s", def.steps,
                def.guide_weight == 1.0 ? "" : (", guide " + std::to_string(def.guide_weight).substr(0, 4)).c_str());
  std::printf(
      "%s split: %d files, %.0f s of motion (after lead-ins); gaps start every %.0f s with %.0f s of known "
      "motion on each side; model: %d root + %d body training steps.\n\n",
      split.c_str(), files, seconds, spacing, context, (*model)->root_steps, (*model)->body_steps);
  std::printf(
      "| gap | key | method | joint error (m) | rotation error (rad) | velocity error (m/s) | acceleration error "
      "(m/s^2) "
      "| foot skating (truth) | foot speed on the ground, m/s (truth) | ground penetration (mm) | FID_g | FID_k "
      "| infill median ms |\n"
      "|---|---|---|---|---|---|---|---|---|---|---|---|---|\n");
  struct Summary {
    double length;
    int key;
    size_t n;
    double ratio, low, high, ratio1, low1, high1, ratio_r = -1, low_r = -1, high_r = -1;
  };
  std::vector<Summary> summary;
  // Per gap length, both key settings pooled: the residual's and the spline's joint errors.
  std::vector<std::vector<double>> pooled_residual(lengths.size()), pooled_spline(lengths.size());
  for (size_t li = 0; li < lengths.size(); ++li) {
    for (int key = 0; key < 2; ++key) {
      const auto& set = gaps[li][static_cast<size_t>(key)];
      std::vector<Method> methods = {{"zero velocity (hold)", nullptr, 1},
                                     {"straight interpolation", nullptr, 2},
                                     {"spline", &spline, 0},
                                     {learned_name, &learned, 0},
                                     {"learned, 1 step (guide 0)", &learned1, 0}};
      if (residual) methods.push_back({"residual in-betweener", residual.get(), 0});
      std::vector<meo::Motion> truth_excerpts;
      Metrics truth_metrics;
      for (const Gap& g : set) {
        truth_excerpts.push_back(*meo::clip(g.truth, g.frames.from, g.frames.to - g.frames.from + 1));
        const Metrics t = measure(g.truth, g.truth, g.frames);
        truth_metrics.skating += t.skating / static_cast<double>(set.size());
        truth_metrics.penetration += t.penetration / static_cast<double>(set.size());
        truth_metrics.foot_speed += t.foot_speed / static_cast<double>(set.size());
        for (Method& mth : methods) {
          meo::Motion out;
          if (mth.infiller) {
            const auto t0 = Clock::now();
            auto r = meo::inbetween_canonical(g.truth, g.frames, *mth.infiller);
            mth.ms.push_back(std::chrono::duration<double, std::milli>(Clock::now() - t0).count());
            if (!r.ok()) {
              std::fprintf(stderr, "inbetween_bench: %s\n", r.status().message().c_str());
              return 1;
            }
            out = std::move(r).value();
          } else {
            out = mth.baseline == 1 ? meo::hold_last_frame(g.truth, g.frames)
                                    : meo::straight_interpolation(g.truth, g.frames);
          }
          mth.per_gap.push_back(measure(g.truth, out, g.frames));
          mth.excerpts.push_back(*meo::clip(out, g.frames.from, g.frames.to - g.frames.from + 1));
        }
      }
      std::vector<const meo::Motion*> ref;
      for (const auto& m : truth_excerpts) ref.push_back(&m);
      char gap_name[16];
      std::snprintf(gap_name, sizeof gap_name, "%.1f s", lengths[li]);
      for (Method& mth : methods) {
        Metrics mean;
        for (const Metrics& x : mth.per_gap) {
          const double w = 1.0 / static_cast<double>(mth.per_gap.size());
          mean.joint += w * x.joint;
          mean.rotation += w * x.rotation;
          mean.velocity += w * x.velocity;
          mean.acceleration += w * x.acceleration;
          mean.skating += w * x.skating;
          mean.penetration += w * x.penetration;
          mean.foot_speed += w * x.foot_speed;
        }
        std::vector<const meo::Motion*> set_ptr;
        for (const auto& m : mth.excerpts) set_ptr.push_back(&m);
        const auto fg = meo::fid_geometric(set_ptr, ref), fk = meo::fid_kinetic(set_ptr, ref);
        char ms[32] = "-";
        if (!mth.ms.empty()) std::snprintf(ms, sizeof ms, "%.1f", median(mth.ms));
        std::printf(
            "| %s | %s | %s | %.4f | %.4f | %.3f | %.2f | %.3f (%.3f) | %.3f (%.3f) | %.1f (%.1f) | %.3f | %.1f | %s "
            "|\n",
            gap_name, key ? "middle" : "none", mth.name.c_str(), mean.joint, mean.rotation, mean.velocity,
            mean.acceleration, mean.skating, truth_metrics.skating, mean.foot_speed, truth_metrics.foot_speed,
            1000 * mean.penetration, 1000 * truth_metrics.penetration, fg.ok() ? *fg : -1, fk.ok() ? *fk : -1, ms);
      }
      // Paired bootstrap over the gaps: mean learned joint error / mean spline joint error.
      auto boot = [&](const Method& a, const Method& b, double* point, double* lo, double* hi) {
        const size_t n = a.per_gap.size();
        double sa = 0, sb = 0;
        for (size_t i = 0; i < n; ++i) {
          sa += a.per_gap[i].joint;
          sb += b.per_gap[i].joint;
        }
        *point = sa / std::max(1e-12, sb);
        std::mt19937 rng(1);
        std::uniform_int_distribution<size_t> pick(0, n - 1);
        std::vector<double> r;
        for (int d = 0; d < draws; ++d) {
          double x = 0, y = 0;
          for (size_t i = 0; i < n; ++i) {
            const size_t k = pick(rng);
            x += a.per_gap[k].joint;
            y += b.per_gap[k].joint;
          }
          r.push_back(x / std::max(1e-12, y));
        }
        std::sort(r.begin(), r.end());
        *lo = r[static_cast<size_t>(0.025 * (r.size() - 1))];
        *hi = r[static_cast<size_t>(0.975 * (r.size() - 1))];
      };
      Summary s{lengths[li], key, set.size(), 0, 0, 0, 0, 0, 0};
      if (!set.empty()) {
        boot(methods[3], methods[2], &s.ratio, &s.low, &s.high);
        boot(methods[4], methods[2], &s.ratio1, &s.low1, &s.high1);
        if (residual) boot(methods[5], methods[2], &s.ratio_r, &s.low_r, &s.high_r);
        for (size_t i = 0; residual && i < set.size(); ++i) {
          pooled_residual[li].push_back(methods[5].per_gap[i].joint);
          pooled_spline[li].push_back(methods[2].per_gap[i].joint);
        }
      }
      summary.push_back(s);
    }
  }
  std::printf(
      "\nLearned / spline mean joint error in the gap, paired bootstrap over the gaps (%d draws), 95%% interval:\n\n"
      "| gap | key | gaps | %s | 95%% interval | learned, 1 step (guide 0) | 95%% interval "
      "| residual in-betweener | 95%% interval |\n|---|---|---|---|---|---|---|---|---|\n",
      draws, learned_name);
  for (const Summary& s : summary) {
    std::printf("| %.1f s | %s | %zu | %.3f | [%.3f, %.3f] | %.3f | [%.3f, %.3f] | %.3f | [%.3f, %.3f] |\n", s.length,
                s.key ? "middle" : "none", s.n, s.ratio, s.low, s.high, s.ratio1, s.low1, s.high1, s.ratio_r, s.low_r,
                s.high_r);
  }
  if (residual) {
    std::printf(
        "\nResidual in-betweener / spline per gap length, with and without the key pooled (%d draws):\n\n"
        "| gap | gaps | ratio | 95%% interval |\n|---|---|---|---|\n",
        draws);
    for (size_t li = 0; li < lengths.size(); ++li) {
      double p = 0, lo = 0, hi = 0;
      if (!pooled_spline[li].empty()) ratio_interval(pooled_residual[li], pooled_spline[li], draws, &p, &lo, &hi);
      std::printf("| %.1f s | %zu | %.3f | [%.3f, %.3f] |\n", lengths[li], pooled_spline[li].size(), p, lo, hi);
    }
  }
  // Latency: inbetween_source (infill on the canonical body and back onto the clip's own rig) for
  // a 2 s gap at the middle of whole clips.
  std::printf(
      "\nLatency of a 2 s gap through inbetween_source on whole clips (the `meo inbetween` path without "
      "reading and writing files), median of 5 runs per clip:\n\n| clip | frames | spline ms | %s ms "
      "| residual ms |\n|---|---|---|---|---|\n",
      learned_name);
  std::vector<double> all_s, all_l, all_r;
  for (const Whole& w : whole) {
    const double fps = w.source.fps(), mid = w.source.duration() / 2;
    auto g = meo::resolve_gap(fps, w.source.frame_count(), mid - 1, mid + 1, {});
    if (!g.ok()) continue;
    std::vector<double> ts, tl, tr;
    for (int rep = 0; rep < 5; ++rep) {
      for (int which = 0; which < (residual ? 3 : 2); ++which) {
        meo::Infiller& inf = which == 2   ? static_cast<meo::Infiller&>(*residual)
                             : which == 1 ? static_cast<meo::Infiller&>(learned)
                                          : spline;
        const auto t0 = Clock::now();
        auto r = meo::inbetween_source(w.source, w.canon.motion, w.canon.binding, *g, inf);
        const double ms = std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
        if (!r.ok()) return 1;
        (which == 2 ? tr : which == 1 ? tl : ts).push_back(ms);
      }
    }
    all_s.insert(all_s.end(), ts.begin(), ts.end());
    all_l.insert(all_l.end(), tl.begin(), tl.end());
    all_r.insert(all_r.end(), tr.begin(), tr.end());
    std::printf("| %s | %d | %.1f | %.1f | %.1f |\n", w.name.c_str(), w.source.frame_count(), median(ts), median(tl),
                median(tr));
  }
  std::printf("| all | | %.1f | %.1f | %.1f |\n", median(all_s), median(all_l), median(all_r));
  return 0;
}
