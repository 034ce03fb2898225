// The plausibility report's cost (docs/ENGINE.md, "Plausibility"): knee, hip, hand and waist
// edits at a moment and over the whole clip, on a walk and a jump; per edit the median time of the
// report and of the whole edit, and their ratio measured in this run. Usage: plausibility_bench [MOCAP_DIR]
#include <algorithm>
#include <cstdio>
#include <string>
#include <vector>

#include "meo/core/bvh/bvh_reader.hpp"
#include "meo/core/engine/engine.hpp"
#include "meo/core/program/parser.hpp"
#include "meo/core/resample.hpp"
#include "meo/core/rig/retarget.hpp"

namespace {

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

}  // namespace

int main(int argc, char** argv) {
  const std::string dir = argc > 1 ? argv[1] : "../shared/data/mocap";
  struct ClipSpec {
    const char* name;
    const char* file;
    double start, end;
  };
  const ClipSpec clips[] = {{"walk cmu-cc/002_01", "cmu-cc/002_01.bvh", 0, 0},
                            {"jump cmu-cc/001_01 2.4-5.0 s", "cmu-cc/001_01.bvh", 2.4, 5.0}};
  const char* calls[] = {
      "do_rotate(\"left_knee\", \"flex\", when_joint(\"left_foot\", \"touches_ground\"))",
      "do_rotate(\"right_knee\", \"flex\", at_global_moment(\"entire_motion\"))",
      "do_rotate(\"left_hip\", \"flex\", at_global_moment(\"middle_of_motion\"))",
      "do_rotate(\"left_foot\", \"flex\", when_joint(\"left_foot\", \"touches_ground\"))",
      "do_rotate(\"right_foot\", \"extend\", at_global_moment(\"entire_motion\"))",
      "do_translate(\"right_hand\", \"up\", at_global_moment(\"middle_of_motion\"))",
      "do_translate(\"waist\", \"down\", at_global_moment(\"entire_motion\"))",
  };
  const int reps = 9;
  std::vector<double> ratios;
  std::printf("%-30s %-72s %10s %10s %7s\n", "clip", "edit", "report ms", "edit ms", "ratio");
  for (const ClipSpec& c : clips) {
    auto m = meo::read_bvh_file(dir + "/" + c.file);
    if (!m.ok()) {
      std::fprintf(stderr, "plausibility_bench: %s\n", m.status().message().c_str());
      return 1;
    }
    meo::Motion motion = std::move(m).value();
    if (c.end > 0) {
      auto part = meo::clip(motion, static_cast<int>(c.start * motion.fps()),
                            static_cast<int>((c.end - c.start) * motion.fps()));
      if (!part.ok()) return 1;
      motion = std::move(part).value();
    }
    auto r = meo::retarget_to_canonical(motion);
    if (!r.ok()) return 1;
    for (const char* call : calls) {
      auto p = meo::program::parse_program(std::string("def edit():\n    load_motion(\"motion_0\")\n    ") + call +
                                           "\n    save_motion(\"motion_1\")\n");
      if (!p.ok()) return 1;
      std::vector<double> report, total;
      for (int i = 0; i < reps; ++i) {
        meo::EditInput in;
        in.loaded = &r->motion;
        in.body_height = r->binding.body_height;
        auto e = meo::run_program(*p, in);
        if (!e.ok()) {
          std::fprintf(stderr, "plausibility_bench: %s\n", e.status().message().c_str());
          return 1;
        }
        report.push_back(e->report.times.plausibility);
        total.push_back(e->report.times.total);
      }
      const double ratio = median(report) / median(total);
      ratios.push_back(ratio);
      std::printf("%-30s %-72s %10.3f %10.3f %6.1f%%\n", c.name, call, median(report), median(total), 100 * ratio);
    }
  }
  std::printf("the plausibility report costs at most %.1f%% of an edit (median %.1f%%)\n",
              100 * *std::max_element(ratios.begin(), ratios.end()), 100 * median(ratios));
  return 0;
}
