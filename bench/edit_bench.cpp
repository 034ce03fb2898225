// Spline edit latency: the same MEO program on a 3 s kick and on a 10 min clip that starts with that
// kick, with the median time of each stage and the ratio of the two totals (local windows: the cost
// follows the edit, not the clip). Also a program whose time function searches the whole clip, and
// a session edit (which stores the new motion). Usage: edit_bench [MOCAP_DIR]
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <string>
#include <vector>

#include "meo/core/bvh/bvh_reader.hpp"
#include "meo/core/engine/engine.hpp"
#include "meo/core/program/parser.hpp"
#include "meo/core/query/motion_query.hpp"
#include "meo/core/resample.hpp"
#include "meo/core/rig/retarget.hpp"
#include "meo/core/session/session.hpp"

namespace {

using Clock = std::chrono::steady_clock;

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

struct Timing {
  double total = 0;
  meo::StageTimes stages;
};

Timing time_program(const meo::Motion& motion, double height, double floor, const meo::program::Program& p, int reps) {
  std::vector<double> total, edit, infill, feet, retime, metrics;
  for (int i = 0; i < reps; ++i) {
    meo::EditInput in;
    in.loaded = &motion;
    in.body_height = height;
    in.floor = floor;
    const auto t0 = Clock::now();
    auto r = meo::run_program(p, in);
    total.push_back(std::chrono::duration<double, std::milli>(Clock::now() - t0).count());
    if (!r.ok()) {
      std::fprintf(stderr, "edit failed: %s\n", r.status().message().c_str());
      std::exit(1);
    }
    edit.push_back(r->report.times.resolve_and_edit);
    infill.push_back(r->report.times.infill);
    feet.push_back(r->report.times.foot_cleanup);
    retime.push_back(r->report.times.retime);
    metrics.push_back(r->report.times.metrics);
  }
  Timing t;
  t.total = median(total);
  t.stages.resolve_and_edit = median(edit);
  t.stages.infill = median(infill);
  t.stages.foot_cleanup = median(feet);
  t.stages.retime = median(retime);
  t.stages.metrics = median(metrics);
  return t;
}

void print_row(const char* name, const meo::Motion& m, const Timing& t) {
  const double staged =
      t.stages.resolve_and_edit + t.stages.infill + t.stages.foot_cleanup + t.stages.retime + t.stages.metrics;
  const double other = std::max(0.0, t.total - staged);
  auto pct = [&](double v) { return 100.0 * v / t.total; };
  std::printf("%-34s %8d %8.1f | %8.3f | %5.1f%% %5.1f%% %5.1f%% %5.1f%% %5.1f%% %5.1f%%\n", name, m.frame_count(),
              m.duration(), t.total, pct(t.stages.resolve_and_edit), pct(t.stages.infill), pct(t.stages.foot_cleanup),
              pct(t.stages.retime), pct(t.stages.metrics), pct(other));
}

}  // namespace

int main(int argc, char** argv) {
  const std::string dir = argc > 1 ? argv[1] : MEO_MOCAP_DIR;
  auto src = meo::read_bvh_file(dir + "/cmu-daz/martial/03.bvh");
  if (!src) {
    std::fprintf(stderr, "%s\n", src.status().message().c_str());
    return 1;
  }
  auto canon = meo::retarget_to_canonical(*src);
  if (!canon) {
    std::fprintf(stderr, "%s\n", canon.status().message().c_str());
    return 1;
  }
  const double fps = canon->motion.fps();
  const double height = canon->binding.body_height;
  auto kick = meo::clip(canon->motion, static_cast<int>(13.5 * fps), static_cast<int>(3.0 * fps) + 1);
  // 10 minutes: the kick, then the whole 22.9 s take repeated.
  meo::Motion long_clip = *kick;
  while (long_clip.duration() < 600.0) long_clip = *meo::concatenate(long_clip, canon->motion);
  const double floor = meo::MotionAnalysis(*kick, height).body().floor;

  auto local = meo::program::parse_program(
      "def edit():\n    load_motion(\"motion_0\")\n"
      "    do_translate(\"left_foot\", \"up\", at_frame(166), amount=\"a_lot\")\n"
      "    do_rotate(\"right_shoulder\", \"abduct\", at_frame(166))\n"
      "    save_motion(\"motion_1\")\n");
  auto search = meo::program::parse_program(
      "def edit():\n    load_motion(\"motion_0\")\n"
      "    do_translate(\"left_foot\", \"up\", when_joint(\"left_foot\", \"highest\"), amount=\"a_lot\")\n"
      "    save_motion(\"motion_1\")\n");
  if (!local || !search) return 1;

  std::printf("spline edit latency, median of repeated runs (2-MEO program at frame 166 = 1.38 s)\n");
  std::printf("%-34s %8s %8s | %8s | %6s %6s %6s %6s %6s %6s\n", "clip", "frames", "seconds", "total ms", "edit",
              "infill", "feet", "retime", "checks", "other");
  const Timing short_t = time_program(*kick, height, floor, *local, 200);
  print_row("3 s kick (120 fps)", *kick, short_t);
  const Timing long_t = time_program(long_clip, height, floor, *local, 20);
  print_row("10 min clip (120 fps)", long_clip, long_t);
  const Timing search_t = time_program(long_clip, height, floor, *search, 5);
  print_row("10 min clip, when_joint search", long_clip, search_t);
  std::printf("ratio 10 min / 3 s, same edit: %.2f (clip is %.0fx longer)\n", long_t.total / short_t.total,
              long_clip.duration() / kick->duration());

  // A session edit also keeps the result on its stack.
  auto session = meo::Session::from_canonical(long_clip, height);
  if (!session) return 1;
  std::vector<double> st;
  for (int i = 0; i < 5; ++i) {
    const auto t0 = Clock::now();
    auto r = session->run(*local);
    st.push_back(std::chrono::duration<double, std::milli>(Clock::now() - t0).count());
    if (!r.ok()) return 1;
    // reuse motion_0 each time: build the next program's names
    local->save = session->next_name();
  }
  std::printf("session edit on the 10 min clip (stores a new 10 min motion): %.3f ms median\n", median(st));
  std::printf("target: under 5 ms per program on a 3 s clip: %s\n", short_t.total < 5.0 ? "met" : "NOT met");
  return 0;
}
