// meo query IN.bvh --joint J --moment M [--verb] | --contacts | --important
#include <cstdio>

#include "cli_common.hpp"
#include "commands.hpp"
#include "meo/core/program/vocabulary.hpp"
#include "meo/core/query/motion_query.hpp"
#include "meo/core/rig/canonical_body.hpp"

namespace meo::cli {

int cmd_query(int argc, char** argv) {
  Args args;
  if (!parse_args(argc, argv, {"verb", "contacts", "important"},
                  with_read_options({"joint", "moment", "start", "end", "rig"}), &args)) {
    return 2;
  }
  const bool moment_query = args.has("joint") || args.has("moment");
  if (args.positional.size() != 1 || (!moment_query && !args.has("contacts") && !args.has("important"))) {
    return usage_error("query");
  }
  MotionReadOptions ro;
  if (!read_options(args, &ro)) return 2;
  Motion source;
  if (!load_motion(args.positional[0], ro, &source)) return 1;
  if (!trim_option(args, &source)) return 2;
  Retargeted r;
  if (!retarget(source, args, &r)) return 1;
  const MotionAnalysis a(r.motion, r.binding.body_height);
  const double fps = a.fps();
  if (moment_query) {
    const std::string joint_name = args.get("joint");
    const int joint = program::canonical_joint(joint_name);
    if (joint < 0) {
      std::fprintf(stderr, "meo: '%s' is not a joint; joints are %s\n", joint_name.c_str(),
                   program::join_words(program::joint_names()).c_str());
      return 2;
    }
    const std::string moment = args.get("moment");
    if (!program::contains(program::joint_moments(), moment)) {
      std::fprintf(stderr, "meo: '%s' is not a moment; moments are %s\n", moment.c_str(),
                   program::join_words(program::joint_moments()).c_str());
      return 2;
    }
    auto f = a.moment_frame(joint, moment);
    if (!f.ok()) {
      std::fprintf(stderr, "meo: %s\n", f.status().message().c_str());
      return 1;
    }
    int frame = *f;
    std::printf("%s %s: frame %d (%.3f s), height %.3f m, %.3f m from the body\n", joint_name.c_str(), moment.c_str(),
                frame, frame / fps, a.height_of(frame, joint), a.distance_from_body(frame, joint));
    if (args.has("verb")) {
      frame = a.next_significant_extremum(joint, frame);
      std::printf("next significant extremum: frame %d (%.3f s)\n", frame, frame / fps);
    }
  }
  if (args.has("contacts")) {
    for (int ankle : {canonical::kLeftAnkle, canonical::kRightAnkle}) {
      std::printf("%s on the ground:", ankle == canonical::kLeftAnkle ? "left_foot" : "right_foot");
      const auto runs = a.contact_runs(ankle);
      if (runs.empty()) std::printf(" never");
      for (const auto& run : runs) std::printf(" %.2f-%.2f s", run.first / fps, run.last / fps);
      std::printf("\n");
    }
  }
  if (args.has("important")) {
    std::printf("important frames:");
    for (int f : a.important_frames()) std::printf(" %d (%.2f s)", f, f / fps);
    std::printf("\n");
  }
  return 0;
}

}  // namespace meo::cli
