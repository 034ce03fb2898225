// meo info FILE: what a user wants to know about a clip before editing it.
#include <cstdio>

#include "cli_common.hpp"
#include "commands.hpp"

namespace meo::cli {

int cmd_info(int argc, char** argv) {
  Args args;
  if (!parse_args(argc, argv, {}, with_read_options({"rig"}), &args)) return 2;
  if (args.positional.size() != 1) {
    return usage_error("info");
  }
  MotionReadOptions ro;
  if (!read_options(args, &ro)) return 2;
  Motion m;
  if (!load_motion(args.positional[0], ro, &m)) return 1;
  int end_sites = 0;
  for (const Joint& j : m.skeleton().joints()) end_sites += j.end_site ? 1 : 0;
  std::printf("file         %s\n", args.positional[0].c_str());
  auto contents = list_motion_file_contents(args.positional[0]);
  if (contents.ok() &&
      (contents->animations.size() != 1 || !contents->animations[0].empty() || !contents->skins.empty())) {
    for (size_t i = 0; i < contents->animations.size(); ++i)
      std::printf(
          "animation    %zu '%s'%s\n", i, contents->animations[i].c_str(),
          (ro.animation.empty() ? i == 0
                                : (ro.animation == contents->animations[i] || ro.animation == std::to_string(i)))
              ? " (read)"
              : "");
    for (size_t i = 0; i < contents->skins.size(); ++i)
      std::printf("skin         %zu '%s'%s\n", i, contents->skins[i].c_str(),
                  (ro.skin.empty() ? i == 0 : (ro.skin == contents->skins[i] || ro.skin == std::to_string(i)))
                      ? " (read)"
                      : "");
    if (contents->skins.empty()) std::printf("skin         none (the node hierarchy is the skeleton)\n");
  }
  std::printf("joints       %d (%d with channels, %d end sites)\n", m.joint_count(), m.joint_count() - end_sites,
              end_sites);
  std::printf("frames       %d at %g fps%s (%.2f s)\n", m.frame_count(), m.fps(),
              args.has("input-fps") ? " (--input-fps)" : "", m.duration());
  std::printf("units        %g m per file unit%s\n", m.source_unit_scale(), args.has("units") ? "" : " (detected)");
  Retargeted r;
  if (!retarget(m, args, &r)) return 1;
  const RigBinding& b = r.binding;
  std::printf("rig          %s (%d of %d canonical joints mapped)\n", b.map.name.c_str(), b.map.mapped_count(),
              canonical::kJointCount);
  std::printf("body height  %.2f m (leg %.2f m)\n", b.body_height, b.leg_length);
  std::printf("floor        y = %.3f m in the file; the canonical motion is grounded at 0\n", b.floor_height);
  std::printf("reference    %s\n",
              b.reference_is_rest ? "the rest pose (a T-pose)" : "frame 0 (the rest pose is not a T-pose)");
  if (b.lead_in_frames > 0) {
    std::printf("lead-in      frames 0-%d blend from the rest pose into the capture\n", b.lead_in_frames - 1);
  }
  std::printf("canonical    joint <- source joint\n");
  for (int j = 0; j < canonical::kJointCount; ++j) {
    const int s = b.map.source_joint[static_cast<size_t>(j)];
    std::printf("  %-15s %s\n", canonical::kNames[static_cast<size_t>(j)],
                s >= 0 ? m.skeleton().joint(s).name.c_str() : "(not in this rig: placed between its neighbours)");
  }
  return 0;
}

}  // namespace meo::cli
