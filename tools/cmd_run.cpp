// meo run PROGRAM IN.bvh -o OUT.bvh [--report FILE] [--canonical] [--playhead F] [--start S] [--end S]
#include <cstdio>
#include <fstream>
#include <iostream>
#include <sstream>

#include "cli_common.hpp"
#include "meo/core/bvh/bvh_writer.hpp"
#include "meo/core/engine/edit_report.hpp"
#include "meo/core/resample.hpp"
#include "meo/core/session/session.hpp"

namespace meo::cli {

namespace {

bool read_text(const std::string& path, std::string* out) {
  if (path == "-") {
    std::stringstream ss;
    ss << std::cin.rdbuf();
    *out = ss.str();
    return true;
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    std::fprintf(stderr, "meo: cannot open program '%s'\n", path.c_str());
    return false;
  }
  std::stringstream ss;
  ss << in.rdbuf();
  *out = ss.str();
  return true;
}

void print_summary(const EditReport& r) {
  std::printf("%s -> %s: %d -> %d frames at %g fps, infill %s, G-MPJPE %.3f m, fidelity %d/%d\n", r.load.c_str(),
              r.save.c_str(), r.frames_in, r.frames_out, r.fps, r.infiller.c_str(), r.g_mpjpe, r.fidelity_passed,
              r.fidelity_total);
  for (const auto& o : r.ops) {
    std::printf("  %s %s\n    frames %d-%d (%.2f-%.2f s): %s\n", o.passed ? "ok  " : "FAIL", o.text.c_str(), o.first,
                o.last, o.first / r.fps, o.last / r.fps, o.check.c_str());
  }
}

}  // namespace

int cmd_run(int argc, char** argv) {
  Args args;
  if (!parse_args(argc, argv, {"canonical", "quiet"},
                  {"output", "report", "playhead", "start", "end", "input-fps", "units", "rig", "window"}, &args)) {
    return 2;
  }
  if (args.positional.size() != 2 || !args.has("output")) {
    std::fprintf(stderr,
                 "usage: meo run PROGRAM.py|PROGRAM.json|- IN.bvh -o OUT.bvh [--report REPORT.json] [--canonical]\n"
                 "               [--playhead FRAME] [--start S] [--end S] [--window SECONDS]\n");
    return 2;
  }
  std::string text;
  if (!read_text(args.positional[0], &text)) return 1;
  BvhReadOptions ro;
  if (!read_options(args, &ro)) return 2;
  Motion source;
  if (!load_motion(args.positional[1], ro, &source)) return 1;
  if (!trim_option(args, &source)) return 2;
  RetargetOptions opts;
  std::optional<RigMap> map;
  if (!rig_option(args, &map)) return 1;
  if (map) opts.rig_map = &*map;
  auto session = Session::from_source(source, opts);
  if (!session.ok()) {
    std::fprintf(stderr, "meo: %s\n", session.status().message().c_str());
    return 1;
  }
  double playhead = 0, window = 0.75;
  if (!number_option(args, "playhead", &playhead) || !number_option(args, "window", &window)) return 2;
  session->set_playhead(static_cast<int>(playhead));
  if (window <= 0 || window > 10) {
    std::fprintf(stderr, "meo: --window must be between 0 and 10 seconds\n");
    return 2;
  }
  session->engine_options().window_seconds = window;
  auto report = session->run(text);
  if (!report.ok()) {
    std::fprintf(stderr, "meo: %s\n", report.status().message().c_str());
    return 1;
  }
  const int last = session->motion_count() - 1;
  Expected<Motion> out =
      args.has("canonical") ? Expected<Motion>(session->motion(last)) : session->motion_on_source_rig(last);
  if (!out.ok()) {
    std::fprintf(stderr, "meo: %s\n", out.status().message().c_str());
    return 1;
  }
  Status s = write_bvh_file(*out, args.get("output"));
  if (!s.ok()) {
    std::fprintf(stderr, "meo: %s\n", s.message().c_str());
    return 1;
  }
  if (args.has("report")) {
    std::ofstream rep(args.get("report"));
    rep << report_to_json(*report) << "\n";
    if (!rep) {
      std::fprintf(stderr, "meo: cannot write report '%s'\n", args.get("report").c_str());
      return 1;
    }
  }
  if (!args.has("quiet")) print_summary(*report);
  std::printf("wrote %s (%d frames)\n", args.get("output").c_str(), out->frame_count());
  return 0;
}

}  // namespace meo::cli
