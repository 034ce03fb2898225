#include "meo/core/engine/time_resolver.hpp"

#include "meo/core/program/printer.hpp"
#include "meo/core/program/vocabulary.hpp"
#include "meo/core/rig/canonical_body.hpp"

namespace meo {
using namespace canonical;
using program::TimeExpr;
using program::TimeFn;

int moving_joint(const std::string& j) {
  if (j == "left_shoulder" || j == "left_elbow" || j == "left_hand") return kLeftWrist;
  if (j == "right_shoulder" || j == "right_elbow" || j == "right_hand") return kRightWrist;
  if (j == "left_hip" || j == "left_knee" || j == "left_foot") return kLeftAnkle;
  if (j == "right_hip" || j == "right_knee" || j == "right_foot") return kRightAnkle;
  if (j == "head") return kHead;
  if (j == "chest") return kNeck;
  return kPelvis;
}

Expected<int> resolve_time(const TimeExpr& t, const TimeContext& ctx, int verb_joint) {
  const MotionAnalysis& a = *ctx.analysis;
  const int n = a.frame_count();
  const std::string where = (t.line > 0 ? "line " + std::to_string(t.line) + ": " : "") + program::print_time(t) + ": ";
  int frame = 0;
  switch (t.fn) {
    case TimeFn::kAtFrame:
      if (t.frame >= n) {
        return OutOfRange(where + ctx.motion_name + " has " + std::to_string(n) + " frames (0 to " +
                          std::to_string(n - 1) + ")");
      }
      frame = static_cast<int>(t.frame);
      break;
    case TimeFn::kGlobalMoment:
      if (t.moment == "entire_motion") return kEntireMotion;
      if (t.moment == "start_of_motion") frame = 0;
      if (t.moment == "middle_of_motion") frame = (n - 1) / 2;
      if (t.moment == "end_of_motion") frame = n - 1;
      break;
    case TimeFn::kCurrentFrame:
      frame = a.clamp_frame(ctx.playhead);
      break;
    default: {
      const int joint = program::canonical_joint(t.joint);
      if (joint < 0) return InvalidArgument(where + "unknown joint \"" + t.joint + "\"");
      auto m = a.moment_frame(joint, t.moment);
      if (!m.ok()) return Status(m.status().code(), where + m.status().message());
      frame = *m;
      if (t.fn == TimeFn::kBeforeJoint) frame = a.clamp_frame(frame - a.seconds_to_frames(0.4));
      if (t.fn == TimeFn::kAfterJoint) frame = a.clamp_frame(frame + a.seconds_to_frames(0.4));
      break;
    }
  }
  if (t.is_verb && verb_joint >= 0) frame = a.next_significant_extremum(verb_joint, frame);
  return frame;
}

}  // namespace meo
