// Jumps from the ground (docs/ENGINE.md, "Jumps from the ground"): a waist lift the planted
// legs cannot reach takes off, flies and lands on the source's foot positions; a small one rises
// onto the toes. On a walk (cmu-cc/007_01) and a standing clip (the start of cmu-mb/131_01); a
// higher jump over the source's own jumps on two rigs (cc, cmu31).
#include "meo/core/engine/jump.hpp"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <utility>
#include <vector>

#include "clips.hpp"
#include "meo/core/engine/engine.hpp"
#include "meo/core/fk.hpp"
#include "meo/core/metrics/plausibility.hpp"
#include "meo/core/program/parser.hpp"
#include "meo/core/program/printer.hpp"
#include "meo/core/query/motion_query.hpp"
#include "meo/core/rig/canonical_body.hpp"

namespace meo {
namespace {
using namespace canonical;

EditResult run(const test::Clip& clip, const std::string& body) {
  auto p =
      program::parse_program("def edit():\n    load_motion(\"motion_0\")\n" + body + "    save_motion(\"motion_1\")\n");
  EXPECT_TRUE(p.ok()) << p.status().message();
  EditInput in;
  in.loaded = &clip.canonical;
  in.body_height = clip.body_height;
  auto r = run_program(*p, in);
  EXPECT_TRUE(r.ok()) << r.status().message();
  return std::move(r).value();
}

// Longest run of frames in which both feet (ankle and toe) are at least `clear` above their lowest in the source.
double air_seconds(const MotionAnalysis& src, const MotionAnalysis& out, double clear) {
  int best = 0, run = 0;
  for (int f = 0; f < out.frame_count(); ++f) {
    bool off = true;
    for (int j : {kLeftAnkle, kRightAnkle, kLeftFoot, kRightFoot})
      off = off && out.position(f, j).y() >= src.lowest(j) + clear;
    run = off ? run + 1 : 0;
    best = std::max(best, run);
  }
  return best > 0 ? (best - 1) / out.motion().fps() : 0.0;
}

// Horizontal travel of the feet while they are in contact (each motion's own contacts), frames [a, b].
double skating(const MotionAnalysis& m, int a, int b) {
  double sum = 0;
  for (int ankle : {kLeftAnkle, kRightAnkle}) {
    for (int f = a; f < b; ++f) {
      if (!m.in_contact(f, ankle) || !m.in_contact(f + 1, ankle)) continue;
      Vec3 d = m.position(f + 1, ankle) - m.position(f, ankle);
      d.y() = 0;
      sum += d.norm();
    }
  }
  return sum;
}

void expect_jump(const test::Clip& clip, const std::string& body, const char* what) {
  SCOPED_TRACE(std::string(what) + " on " + clip.name);
  const EditResult r = run(clip, body);
  const MotionAnalysis src(clip.canonical, clip.body_height);
  const MotionAnalysis out(r.motion, src.body().height, src.body().floor);
  const OpOutcome* jump = nullptr;
  for (const OpOutcome& o : r.report.ops) {
    if (o.takeoff >= 0) jump = &o;
  }
  ASSERT_NE(jump, nullptr) << "no op jumped: " << report_to_json(r.report);
  const double air = air_seconds(src, out, 0.10 * src.body().scale);
  const int n = clip.canonical.frame_count();
  const int b = std::min(n - 1, jump->landing + static_cast<int>(0.5 * clip.canonical.fps()));
  const double skate_out = skating(out, jump->landing, b), skate_src = skating(src, jump->landing, b);
  double apex = 0;
  for (int f = 0; f < n; ++f) apex = std::max(apex, out.position(f, kPelvis).y() - src.position(f, kPelvis).y());
  std::printf(
      "  %s: take-off %d, apex %d, landing %d; waist +%.3f m; both feet >= 10 cm up for %.3f s; "
      "skating after landing %.4f m (source %.4f m); fidelity %d/%d\n  %s\n",
      what, jump->takeoff, jump->first, jump->landing, apex, air, skate_out, skate_src, r.report.fidelity_passed,
      r.report.fidelity_total, jump->check.c_str());
  EXPECT_GE(air, 0.2);
  EXPECT_LE(skate_out, skate_src + 0.01);
  // The flight is ballistic: the pelvis falls with g between take-off and landing (a constant second
  // difference of -g / fps^2), and peaks g T^2 / 8 above the chord from take-off to landing.
  const double fps = clip.canonical.fps(), g = 9.81;
  double worst = 0, peak = 0;
  for (int f = jump->takeoff + 2; f <= jump->landing - 2; ++f) {
    const double d2 =
        out.position(f + 1, kPelvis).y() - 2 * out.position(f, kPelvis).y() + out.position(f - 1, kPelvis).y();
    worst = std::max(worst, std::fabs(d2 + g / (fps * fps)));
  }
  const double ya = out.position(jump->takeoff, kPelvis).y(), yb = out.position(jump->landing, kPelvis).y();
  for (int f = jump->takeoff; f <= jump->landing; ++f) {
    const double chord = ya + (yb - ya) * (f - jump->takeoff) / std::max(1, jump->landing - jump->takeoff);
    peak = std::max(peak, out.position(f, kPelvis).y() - chord);
  }
  const double flight = (jump->landing - jump->takeoff) / fps;
  std::printf(
      "  ballistic: second difference off g/fps^2 by at most %.2e m; peak %.3f m over the chord, "
      "g T^2 / 8 = %.3f m for the %.3f s between the take-off and landing frames\n",
      worst, peak, g * flight * flight / 8, flight);
  EXPECT_LT(worst, 1e-6);
  // The same plausibility report as every edit: no foot through the floor, and (the feet being the
  // jump's own in its windows) no planted foot lost outside them.
  const Plausibility& pl = r.report.plausibility;
  std::printf("  plausibility: %s; worst penetration %.3f m; planted %d, lost %d\n",
              pl.plausible() ? "plausible" : pl.problem.c_str(), pl.worst_penetration, pl.planted_frames,
              pl.planted_lost);
  EXPECT_LE(pl.worst_penetration, kPenetrationTolerance);
  EXPECT_EQ(pl.planted_lost, 0) << pl.problem;
  EXPECT_NEAR(peak, g * flight * flight / 8, 0.15 * g * flight * flight / 8 + 0.005);
  EXPECT_EQ(r.report.fidelity_passed, r.report.fidelity_total);
  // Before the crouch and after the recovery the feet are where the source had them.
  for (int f : {std::max(0, jump->takeoff - 30), b}) {
    for (int ankle : {kLeftAnkle, kRightAnkle}) {
      if (src.in_contact(f, ankle)) {
        EXPECT_LT((out.position(f, ankle) - src.position(f, ankle)).norm(), 0.01) << f;
      }
    }
  }
}

std::string read_example(const std::string& name) {
  std::ifstream in(std::string(MEO_SOURCE_DIR) + "/examples/programs/" + name);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

TEST(Jump, WaistUpAtTheStartOfAWalkJumps) {
  const test::Clip walk = test::load_clip("walk cmu-cc/007_01", "cmu-cc/007_01.bvh", 0, 0);
  expect_jump(walk, "    do_translate(\"waist\", \"up\", at_global_moment(\"start_of_motion\", is_verb=True))\n",
              "waist up at the start");
}

TEST(Jump, WaistUpOnAStandingClipJumps) {
  const test::Clip stand = test::load_clip("standing cmu-mb/131_01 0-2 s", "cmu-mb/131_01.bvh", 0, 2);
  expect_jump(stand, "    do_translate(\"waist\", \"up\", at_frame(120))\n", "waist up");
  expect_jump(stand, "    do_translate(\"waist\", \"up\", at_frame(120), amount=\"a_lot\")\n", "waist up a lot");
}

TEST(Jump, JumpAtStartProgramPassesOnAWalk) {
  const test::Clip walk = test::load_clip("walk cmu-cc/007_01", "cmu-cc/007_01.bvh", 0, 0);
  auto p = program::parse_program(read_example("jump_at_start.py"));
  ASSERT_TRUE(p.ok()) << p.status().message();
  std::string body;
  for (const auto& op : p->ops) body += "    " + program::print_op(op) + "\n";
  expect_jump(walk, body, "jump_at_start.py");
}

// The source's own flights: runs of 0.15-1 s with neither foot in contact, inside the clip.
std::vector<std::pair<int, int>> source_flights(const MotionAnalysis& src) {
  std::vector<std::pair<int, int>> out;
  const double fps = src.motion().fps();
  for (int f = 0, run = 0; f <= src.frame_count(); ++f) {
    if (f < src.frame_count() && !src.in_contact(f, kLeftAnkle) && !src.in_contact(f, kRightAnkle)) {
      ++run;
      continue;
    }
    if (run >= 0.15 * fps && run <= fps && f - run > 0 && f < src.frame_count()) out.emplace_back(f - run, f - 1);
    run = 0;
  }
  return out;
}

// Least-squares parabola through (t, y): the largest residual, and the fitted t^2 coefficient.
void fit_parabola(const std::vector<double>& t, const std::vector<double>& y, double* worst, double* curvature) {
  Eigen::MatrixXd A(static_cast<Eigen::Index>(t.size()), 3);
  Eigen::VectorXd b(static_cast<Eigen::Index>(t.size()));
  for (size_t i = 0; i < t.size(); ++i) {
    A.row(static_cast<Eigen::Index>(i)) << t[i] * t[i], t[i], 1.0;
    b(static_cast<Eigen::Index>(i)) = y[i];
  }
  const Eigen::Vector3d c = A.colPivHouseholderQr().solve(b);
  *worst = (A * c - b).cwiseAbs().maxCoeff();
  *curvature = c(0);
}

// "Jump higher" on the source's own jumps: the flight is fitted around the source's, the apex rises
// the asked lift (2.5 x the waist's 8 cm x s) over the source's apex within 5 mm, the pelvis in the
// air fits a parabola with curvature -g/2 (largest residual under 1 mm), and the feet stay on the
// source's footfalls (within 2 cm) from the crouch to take-off and from landing to the recovery:
// the plausibility report, which leaves out only the flight, loses no planted frame.
TEST(Jump, HigherOverTheSourcesOwnJumpsOnTwoRigs) {
  const std::vector<test::Clip> clips = {
      test::jump_clip(), test::load_clip("jumps (cmu-cc/001_01, 9.5-14.5 s)", "cmu-cc/001_01.bvh", 9.5, 14.5),
      test::load_clip("jumps (cmu-mb/01_01, cmu31, 2-6 s)", "cmu-mb/01_01.bvh", 2.0, 6.0)};
  int jumps = 0;
  for (const test::Clip& clip : clips) {
    const MotionAnalysis src(clip.canonical, clip.body_height);
    const double fps = clip.canonical.fps(), g = 9.81;
    for (const auto& [s0, s1] : source_flights(src)) {
      SCOPED_TRACE(clip.name + ", source flight frames " + std::to_string(s0) + "-" + std::to_string(s1));
      int top = s0;
      for (int f = s0; f <= s1; ++f)
        if (src.position(f, kPelvis).y() > src.position(top, kPelvis).y()) top = f;
      const EditResult r = run(clip, "    do_translate(\"waist\", \"up\", at_frame(" + std::to_string(top) + "))\n");
      ASSERT_EQ(r.report.ops.size(), 1u);
      const OpOutcome& o = r.report.ops[0];
      ASSERT_GE(o.takeoff, 0) << o.check;
      ++jumps;
      // The check text names the frames of the whole clip (the engine edits only the stretch around).
      EXPECT_EQ(o.check.rfind("jump: take-off frame " + std::to_string(o.takeoff) + ", apex frame " +
                                  std::to_string(o.first) + ", landing frame " + std::to_string(o.landing) + ",",
                              0),
                0u)
          << o.check;
      const MotionAnalysis out(r.motion, src.body().height, src.body().floor);
      // Take-off no later, landing no earlier than the source's (one frame either side of its flight):
      // o.takeoff and o.landing are the last and first frames on the ground.
      EXPECT_LE(o.takeoff, s0 - 1);
      EXPECT_GE(o.landing, s1 + 1);
      const double asked = kJumpHeightFactor * 0.08 * src.body().scale;
      double apex = -1e9;
      std::vector<double> t, y;
      for (int f = o.takeoff + 1; f < o.landing; ++f) {
        apex = std::max(apex, out.position(f, kPelvis).y());
        t.push_back(f / fps);
        y.push_back(out.position(f, kPelvis).y());
      }
      const double lift = apex - src.position(top, kPelvis).y();
      double worst = 0, curvature = 0;
      fit_parabola(t, y, &worst, &curvature);
      int footfalls = 0;
      double off = 0;
      for (int f = std::max(0, o.takeoff - static_cast<int>(0.25 * fps)); f <= o.takeoff; ++f) {
        for (int ankle : {kLeftAnkle, kRightAnkle}) {
          if (!src.in_contact(f, ankle)) continue;
          ++footfalls;
          off = std::max(off, (out.position(f, ankle) - src.position(f, ankle)).norm());
        }
      }
      const int after = std::min(out.frame_count() - 1, o.landing + static_cast<int>(0.25 * fps));
      for (int f = o.landing; f <= after; ++f) {
        for (int ankle : {kLeftAnkle, kRightAnkle}) {
          if (!src.in_contact(f, ankle)) continue;
          ++footfalls;
          off = std::max(off, (out.position(f, ankle) - src.position(f, ankle)).norm());
        }
      }
      const Plausibility& pl = r.report.plausibility;
      std::printf(
          "  %s: source flight %d-%d, jump %d-%d (%.3f s, source %.3f s); apex +%.3f m over the source's (asked "
          "%.3f m); parabola residual %.2e m, curvature %.3f (-g/2 = %.3f); feet on %d source footfall frames, "
          "at most %.4f m off; plausibility planted %d, lost %d\n",
          clip.name.c_str(), s0, s1, o.takeoff, o.landing, o.air_seconds, (s1 - s0 + 2) / fps, lift, asked, worst,
          curvature, -0.5 * g, footfalls, off, pl.planted_frames, pl.planted_lost);
      EXPECT_NEAR(lift, asked, 0.005);
      EXPECT_LT(worst, 1e-3);
      EXPECT_NEAR(curvature, -0.5 * g, 0.01 * 0.5 * g);
      EXPECT_GT(footfalls, 0);
      EXPECT_LT(off, 0.02);
      EXPECT_GT(pl.planted_frames, 0);
      EXPECT_EQ(pl.planted_lost, 0) << pl.problem;
      EXPECT_LE(pl.worst_penetration, kPenetrationTolerance);
      EXPECT_TRUE(o.passed) << o.check;
    }
  }
  EXPECT_GE(jumps, 4);  // two on each rig
}

TEST(Jump, ASmallLiftRisesOntoTheToes) {
  const test::Clip stand = test::load_clip("standing cmu-mb/131_01 0-2 s", "cmu-mb/131_01.bvh", 0, 2);
  const EditResult r = run(stand, "    do_translate(\"waist\", \"up\", at_frame(120), amount=\"slightly\")\n");
  const MotionAnalysis src(stand.canonical, stand.body_height);
  const MotionAnalysis out(r.motion, src.body().height, src.body().floor);
  ASSERT_EQ(r.report.ops.size(), 1u);
  const OpOutcome& o = r.report.ops[0];
  EXPECT_TRUE(o.on_toes) << o.check;
  EXPECT_LT(o.takeoff, 0);
  const double rise = out.position(120, kPelvis).y() - src.position(120, kPelvis).y();
  double toe_moved = 0;
  for (int toe : {kLeftFoot, kRightFoot})
    toe_moved = std::max(toe_moved, (out.position(120, toe) - src.position(120, toe)).norm());
  std::printf("  slightly: waist +%.3f m on the toes, toes moved %.4f m; %s\n", rise, toe_moved, o.check.c_str());
  EXPECT_GE(rise, 0.5 * 0.04 * src.body().scale);
  EXPECT_LT(toe_moved, 0.02);
  EXPECT_TRUE(o.passed) << o.check;
}

TEST(Jump, AClipTooShortForTheJumpIsAClearError) {
  const test::Clip walk = test::load_clip("walk cmu-cc/007_01 0-0.6 s", "cmu-cc/007_01.bvh", 0, 0.6);
  auto p = program::parse_program(
      "def edit():\n    load_motion(\"motion_0\")\n    do_translate(\"waist\", \"up\", at_frame(18), "
      "amount=\"a_lot\")\n    save_motion(\"motion_1\")\n");
  ASSERT_TRUE(p.ok());
  EditInput in;
  in.loaded = &walk.canonical;
  in.body_height = walk.body_height;
  auto r = run_program(*p, in);
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.status().message().find("the clip lasts 0.6"), std::string::npos) << r.status().message();
  EXPECT_NE(r.status().message().find("line 3"), std::string::npos) << r.status().message();
}

// Over the whole walk the waist rises only as far as the planted legs reach: no jump, no toe rise,
// the feet stay planted, and the check says the legs were at their limit (docs/ENGINE.md,
// "Jumps from the ground").
TEST(Jump, WaistUpOverAWholeWalkStopsAtStraightLegs) {
  const test::Clip walk = test::load_clip("walk cmu-cc/007_01", "cmu-cc/007_01.bvh", 0, 0);
  const EditResult r = run(walk, "    do_translate(\"waist\", \"up\", at_global_moment(\"entire_motion\"))\n");
  const MotionAnalysis src(walk.canonical, walk.body_height);
  const MotionAnalysis out(r.motion, src.body().height, src.body().floor);
  ASSERT_EQ(r.report.ops.size(), 1u);
  const OpOutcome& o = r.report.ops[0];
  std::printf("  %s\n", o.check.c_str());
  EXPECT_LT(o.takeoff, 0);
  EXPECT_FALSE(o.on_toes);
  EXPECT_TRUE(o.passed) << o.check;
  EXPECT_TRUE(o.at_limit) << o.check;
  EXPECT_NE(o.check.find("at its limit"), std::string::npos);
  double rise = 0;
  for (int f = 0; f < out.frame_count(); ++f) rise += out.position(f, kPelvis).y() - src.position(f, kPelvis).y();
  EXPECT_GT(rise / out.frame_count(), 0.005);  // it did rise where the legs were bent
  EXPECT_LE(skating(out, 0, out.frame_count() - 1), skating(src, 0, src.frame_count() - 1) + 0.01);
}

}  // namespace
}  // namespace meo
