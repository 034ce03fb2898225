#include "meo/core/engine/time_resolver.hpp"

#include <algorithm>
#include <cmath>

#include "meo/core/program/printer.hpp"
#include "meo/core/program/vocabulary.hpp"
#include "meo/core/resample.hpp"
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

TimeResolver::TimeResolver(TimeContext ctx) : ctx_(std::move(ctx)) {}
TimeResolver::~TimeResolver() = default;

const MotionAnalysis& TimeResolver::full() {
  if (ctx_.analysis) return *ctx_.analysis;
  if (!own_) own_ = std::make_unique<MotionAnalysis>(*ctx_.motion, ctx_.body_height, ctx_.floor);
  return *own_;
}

double TimeResolver::floor() {
  if (std::isfinite(ctx_.floor)) return ctx_.floor;
  return full().body().floor;
}

Expected<int> TimeResolver::resolve(const TimeExpr& t, int verb_joint) {
  const Motion& m = *ctx_.motion;
  const int n = m.frame_count();
  auto clamp = [n](long long f) { return static_cast<int>(std::clamp<long long>(f, 0, n - 1)); };
  const std::string where = (t.line > 0 ? "line " + std::to_string(t.line) + ": " : "") + program::print_time(t) + ": ";
  int frame = 0;
  switch (t.fn) {
    case TimeFn::kAtFrame:
      if (t.frame >= n) {
        return OutOfRange(where + ctx_.motion_name + " has " + std::to_string(n) + " frames (0 to " +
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
      frame = clamp(ctx_.playhead);
      break;
    default: {
      const int joint = program::canonical_joint(t.joint);
      if (joint < 0) return InvalidArgument(where + "unknown joint \"" + t.joint + "\"");
      const bool foot_event = t.moment == "touches_ground" || t.moment == "leaves_ground";
      // Heights and distances stream FK over the clip; foot events need the contacts of an analysis.
      auto found = ctx_.analysis || foot_event ? full().moment_frame(joint, t.moment) : scan_moment(m, joint, t.moment);
      if (!found.ok()) return Status(found.status().code(), where + found.status().message());
      frame = *found;
      const int beat = static_cast<int>(std::lround(0.4 * m.fps()));
      if (t.fn == TimeFn::kBeforeJoint) frame = clamp(frame - beat);
      if (t.fn == TimeFn::kAfterJoint) frame = clamp(frame + beat);
      break;
    }
  }
  if (!t.is_verb || verb_joint < 0) return frame;
  if (ctx_.analysis) return ctx_.analysis->next_significant_extremum(verb_joint, frame);
  // Only the 1.5 s after the frame matter.
  const int last = std::min(n - 1, frame + static_cast<int>(std::ceil(1.5 * m.fps())) + 1);
  auto part = clip(m, frame, last - frame + 1);
  if (!part.ok()) return part.status();
  const MotionAnalysis local(*part, ctx_.body_height, floor());
  return frame + local.next_significant_extremum(verb_joint, 0);
}

Status TimeResolver::resolve_interval(const TimeExpr& start, const std::optional<TimeExpr>& end, int* first,
                                      int* last) {
  const int n = ctx_.motion->frame_count();
  auto s = resolve(start, -1);
  if (!s.ok()) return s.status();
  if (*s == kEntireMotion) {
    *first = 0;
    *last = n - 1;
    return Status::Ok();
  }
  int e = *s;
  if (end) {
    auto r = resolve(*end, -1);
    if (!r.ok()) return r.status();
    e = *r == kEntireMotion ? n - 1 : *r;
  }
  *first = std::min(*s, e);
  *last = std::max(*s, e);
  return Status::Ok();
}

}  // namespace meo
