// meo convert IN OUT [--fps N] [--canonical] [--start S] [--end S] [--template T.glb]: any format meo
// reads into any it writes (include/meo/core/io/motion_file.hpp)
#include <cstdio>

#include "cli_common.hpp"
#include "commands.hpp"
#include "meo/core/resample.hpp"

namespace meo::cli {

int cmd_convert(int argc, char** argv) {
  Args args;
  if (!parse_args(argc, argv, {"canonical"}, with_read_options({"fps", "rig", "output", "start", "end", "template"}),
                  &args))
    return 2;
  if (args.has("output")) args.positional.push_back(args.get("output"));
  if (args.positional.size() != 2) {
    return usage_error("convert");
  }
  MotionReadOptions ro;
  if (!read_options(args, &ro)) return 2;
  double fps = 0;
  if (!number_option(args, "fps", 1, 10000, &fps)) return 2;  // as a BVH's own rate (docs/LIMITS.md)
  Motion m;
  if (!load_motion(args.positional[0], ro, &m)) return 1;
  if (!trim_option(args, &m)) return 2;
  if (args.has("canonical")) {
    Retargeted r;
    if (!retarget(m, args, &r)) return 1;
    m = std::move(r.motion);
  }
  if (fps > 0) {
    auto re = resample(m, fps);
    if (!re) {
      std::fprintf(stderr, "meo: %s\n", re.status().message().c_str());
      return 1;
    }
    m = std::move(re).value();
  }
  if (!save_motion(m, args.positional[1], args)) return 1;
  std::printf("wrote %s: %d joints, %d frames at %g fps\n", args.positional[1].c_str(), m.joint_count(),
              m.frame_count(), m.fps());
  return 0;
}

}  // namespace meo::cli
