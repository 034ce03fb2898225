#include "meo/core/engine/time_resolver.hpp"

#include <algorithm>
#include <cmath>

#include "meo/core/program/printer.hpp"
#include "meo/core/resample.hpp"
#include "meo/core/rig/canonical_body.hpp"

namespace meo {
using namespace canonical;
using program::Moment;
using program::OccurrenceKind;
using program::TimeFn;
using program::TypedTime;

int moving_joint(int j) {
  switch (j) {
    case kLeftShoulder:
    case kLeftElbow:
    case kLeftWrist:
      return kLeftWrist;
    case kRightShoulder:
    case kRightElbow:
    case kRightWrist:
      return kRightWrist;
    case kLeftHip:
    case kLeftKnee:
    case kLeftAnkle:
      return kLeftAnkle;
    case kRightHip:
    case kRightKnee:
    case kRightAnkle:
      return kRightAnkle;
    case kHead:
      return kHead;
    case kSpine3:  // chest
      return kNeck;
    default:
      return kPelvis;
  }
}

namespace {

// The frames where `joint` reaches `moment` again and again (docs/MEO_LANGUAGE.md, "Repeated
// moments"), in time order: for heights and distances the peaks of the signal that stand at least
// 0.12 m x s above the lowest point between them and any higher peak (within 2 s) and are 0.25 s
// apart (the most extreme frame when none stands out); for foot events every contact start / end
// inside the clip.
std::vector<int> moment_occurrences(const MotionAnalysis& a, int joint, Moment moment) {
  const int n = a.frame_count();
  std::vector<int> out;
  if (moment == Moment::kTouchesGround || moment == Moment::kLeavesGround) {
    for (const ContactRun& r : a.contact_runs(joint)) {
      if (moment == Moment::kTouchesGround && r.first > 0) out.push_back(r.first);
      if (moment == Moment::kLeavesGround && r.last < n - 1) out.push_back(r.last);
    }
    return out;
  }
  if (moment == Moment::kMidrangeHeight) {
    auto f = a.moment_frame(joint, moment);
    if (f.ok()) out.push_back(*f);
    return out;
  }
  std::vector<double> v(static_cast<size_t>(n));
  for (int f = 0; f < n; ++f) {
    const Vec3 p = a.position(f, joint);
    Vec3 d = p - a.position(f, kPelvis);
    d.y() = 0;
    double x = p.y();
    if (moment == Moment::kFurthestFromBody || moment == Moment::kClosestToBody) x = d.norm();
    v[static_cast<size_t>(f)] = moment == Moment::kLowest || moment == Moment::kClosestToBody ? -x : x;
  }
  const int sep = std::max(1, static_cast<int>(std::lround(0.25 * a.motion().fps())));
  const int span = static_cast<int>(std::lround(2.0 * a.motion().fps()));
  const double prominence = 0.12 * a.body().scale;
  auto at = [&](int f) { return v[static_cast<size_t>(f)]; };
  for (int f = 0; f < n; ++f) {
    bool peak = true;
    for (int g = std::max(0, f - sep); peak && g <= std::min(n - 1, f + sep); ++g) {
      peak = at(g) < at(f) || (at(g) == at(f) && g >= f);
    }
    if (!peak) continue;
    // The lowest point on each side before the signal climbs above this peak.
    double left = at(f), right = at(f);
    bool left_seen = false, right_seen = false;
    for (int g = f - 1; g >= std::max(0, f - span) && at(g) <= at(f); --g, left_seen = true)
      left = std::min(left, at(g));
    for (int g = f + 1; g <= std::min(n - 1, f + span) && at(g) <= at(f); ++g, right_seen = true)
      right = std::min(right, at(g));
    const double base = left_seen && right_seen ? std::max(left, right) : (left_seen ? left : right);
    if (at(f) - base >= prominence) out.push_back(f);
  }
  if (out.empty()) {
    // No peak stands out (a foot that never kicks): the one most extreme frame.
    auto f = a.moment_frame(joint, moment);
    if (f.ok()) out.push_back(*f);
  }
  return out;
}

std::string frame_list(const std::vector<int>& frames) {
  std::string s;
  for (size_t i = 0; i < frames.size() && i < 12; ++i) s += (i ? ", " : "") + std::to_string(frames[i]);
  return frames.size() > 12 ? s + ", ..." : s;
}

}  // namespace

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

Expected<int> TimeResolver::resolve(const TypedTime& t, int verb_joint) {
  const Motion& m = *ctx_.motion;
  const int n = m.frame_count();
  auto clamp = [n](long long f) { return static_cast<int>(std::clamp<long long>(f, 0, n - 1)); };
  const std::string where =
      (t.line > 0 ? "line " + std::to_string(t.line) + ": " : "") + program::print_time(t.source) + ": ";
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
      if (t.moment == Moment::kEntireMotion) return kEntireMotion;
      if (t.moment == Moment::kStartOfMotion) frame = 0;
      if (t.moment == Moment::kMiddleOfMotion) frame = (n - 1) / 2;
      if (t.moment == Moment::kEndOfMotion) frame = n - 1;
      break;
    case TimeFn::kCurrentFrame:
      frame = clamp(ctx_.playhead);
      break;
    default: {
      const int joint = t.joint;
      if (joint < 0) return InvalidArgument(where + "unknown joint \"" + t.source.joint + "\"");
      if (t.occurrence.kind != OccurrenceKind::kMostExtreme) {
        auto occ = occurrence_frames(t, where);
        if (!occ.ok()) return occ.status();
        if (occ->size() != 1) {
          return InvalidArgument(where + "occurrence=\"all\" names " + std::to_string(occ->size()) +
                                 " frames; it is for the time of do_rotate / do_translate");
        }
        frame = occ->front();
      } else {
        const bool foot_event = t.moment == Moment::kTouchesGround || t.moment == Moment::kLeavesGround;
        // Heights and distances stream FK over the clip; foot events need the contacts of an analysis.
        auto found =
            ctx_.analysis || foot_event ? full().moment_frame(joint, t.moment) : scan_moment(m, joint, t.moment);
        if (!found.ok()) return Status(found.status().code(), where + found.status().message());
        frame = *found;
      }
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

Expected<std::vector<int>> TimeResolver::occurrence_frames(const TypedTime& t, const std::string& where) {
  const std::vector<int> occ = moment_occurrences(full(), t.joint, t.moment);
  const std::string count = std::string(program::joint_word(t.joint)) + " reaches \"" + program::word(t.moment) +
                            "\" " + std::to_string(occ.size()) + (occ.size() == 1 ? " time" : " times") + " in " +
                            ctx_.motion_name;
  if (occ.empty()) return OutOfRange(where + "the " + count);
  if (t.occurrence.kind == OccurrenceKind::kAll) return occ;
  if (t.occurrence.kind == OccurrenceKind::kPlayhead) {
    const int p = std::clamp(ctx_.playhead, 0, ctx_.motion->frame_count() - 1);
    int best = occ.front();
    for (int f : occ) {
      if (std::abs(f - p) < std::abs(best - p)) best = f;
    }
    return std::vector<int>{best};
  }
  const size_t k = static_cast<size_t>(t.occurrence.nth);
  if (k < 1 || k > occ.size()) return OutOfRange(where + "the " + count + " (frames " + frame_list(occ) + ")");
  return std::vector<int>{occ[k - 1]};
}

Expected<std::vector<int>> TimeResolver::resolve_all(const TypedTime& t, int verb_joint) {
  if (t.occurrence.kind != OccurrenceKind::kAll) {
    auto f = resolve(t, verb_joint);
    if (!f.ok()) return f.status();
    return std::vector<int>{*f};
  }
  TypedTime one = t;
  one.occurrence = program::Occurrence();
  one.fn = TimeFn::kAtFrame;
  one.source.occurrence.clear();
  one.source.fn = TimeFn::kAtFrame;
  const std::string where =
      (t.line > 0 ? "line " + std::to_string(t.line) + ": " : "") + program::print_time(t.source) + ": ";
  if (t.joint < 0) return InvalidArgument(where + "unknown joint \"" + t.source.joint + "\"");
  auto occ = occurrence_frames(t, where);
  if (!occ.ok()) return occ.status();
  const int n = ctx_.motion->frame_count();
  const int beat = static_cast<int>(std::lround(0.4 * ctx_.motion->fps()));
  std::vector<int> out;
  for (int f : *occ) {
    if (t.fn == TimeFn::kBeforeJoint) f = std::max(0, f - beat);
    if (t.fn == TimeFn::kAfterJoint) f = std::min(n - 1, f + beat);
    one.frame = one.source.frame = f;
    auto r = resolve(one, verb_joint);  // is_verb, as for one occurrence
    if (!r.ok()) return r.status();
    out.push_back(*r);
  }
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

Status TimeResolver::resolve_interval(const TypedTime& start, const std::optional<TypedTime>& end, int* first,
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
