// meo dataset --split train -o DIR [--manifest M] [--fps 20] [--window 60] [--stride 20]
//             [--speeds 0.8,1,1.25] [--max-files N] [--no-mirror] [--normalisation-from DIR/dataset.json]
#include <algorithm>
#include <cstdio>
#include <cstdlib>

#include "cli_common.hpp"
#include "commands.hpp"
#include "meo/diffusion/dataset.hpp"

namespace meo::cli {

int cmd_dataset(int argc, char** argv) {
  Args args;
  if (!parse_args(
          argc, argv, {"no-mirror", "quiet"},
          {"split", "output", "manifest", "fps", "window", "stride", "speeds", "max-files", "normalisation-from"},
          &args)) {
    return 2;
  }
  if (!args.has("output") || !args.positional.empty()) {
    return usage_error("dataset");
  }
  diffusion::DatasetOptions o;
  o.split = args.get("split", "train");
  o.output_dir = args.get("output");
  o.manifest = args.get("manifest", "../shared/data/mocap/MANIFEST.tsv");
  o.mirror = !args.has("no-mirror");
  o.normalisation_from = args.get("normalisation-from");
  double fps = o.fps;
  if (!number_option(args, "fps", 1, 10000, &fps) || !int_option(args, "window", 1, 100000, &o.window) ||
      !int_option(args, "stride", 1, 100000, &o.stride) || !int_option(args, "max-files", 0, 1000000, &o.max_files)) {
    return 2;
  }
  o.fps = fps;
  if (args.has("speeds")) {
    o.speeds.clear();
    const std::string list = args.get("speeds");
    for (size_t at = 0; at <= list.size();) {
      const size_t comma = std::min(list.find(',', at), list.size());
      const std::string item = list.substr(at, comma - at);
      char* end = nullptr;
      const double v = std::strtod(item.c_str(), &end);
      if (item.empty() || end != item.c_str() + item.size() || !(v >= 0.1 && v <= 10)) {
        std::fprintf(stderr, "meo: --speeds takes numbers from 0.1 to 10 separated by commas, not \"%s\"\n",
                     list.c_str());
        return 2;
      }
      o.speeds.push_back(v);
      at = comma + 1;
    }
  }
  if (!args.has("quiet")) o.progress = [](const std::string& line) { std::printf("  %s\n", line.c_str()); };
  auto s = diffusion::build_dataset(o);
  if (!s.ok()) {
    std::fprintf(stderr, "meo: %s\n", s.status().message().c_str());
    return 1;
  }
  for (const auto& skipped : s->skipped) std::printf("  skipped %s\n", skipped.c_str());
  std::printf("wrote %s: %d files, %.0f s of motion, %d windows of %d frames at %g fps in %d shards\n",
              o.output_dir.c_str(), s->files, s->seconds_of_motion, s->windows, o.window, o.fps, s->shards);
  return 0;
}

}  // namespace meo::cli
