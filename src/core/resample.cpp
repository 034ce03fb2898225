#include "meo/core/resample.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "meo/core/limits.hpp"

namespace meo {
namespace {

void copy_frame(const Motion& src, int src_frame, Motion* dst, int dst_frame) {
  for (int j = 0; j < src.joint_count(); ++j) dst->rotation(dst_frame, j) = src.rotation(src_frame, j);
  for (int j : src.skeleton().translating_joints()) {
    dst->set_translation(dst_frame, j, src.translation(src_frame, j));
  }
}

}  // namespace

void sample_at_time(const Motion& motion, double seconds, Motion* dst, int dst_frame) {
  const int n = motion.frame_count();
  double x = std::clamp(seconds * motion.fps(), 0.0, static_cast<double>(n - 1));
  // (f / fps) * fps is not always f in floating point: snap so whole frames are copied exactly.
  if (std::fabs(x - std::round(x)) < 1e-9) x = std::round(x);
  const int f0 = std::min(static_cast<int>(std::floor(x)), n - 1);
  const int f1 = std::min(f0 + 1, n - 1);
  const double t = x - f0;
  if (t < 1e-12 || f0 == f1) {
    copy_frame(motion, f0, dst, dst_frame);
    return;
  }
  for (int j = 0; j < motion.joint_count(); ++j) {
    dst->rotation(dst_frame, j) = slerp(motion.rotation(f0, j), motion.rotation(f1, j), t);
  }
  for (int j : motion.skeleton().translating_joints()) {
    dst->set_translation(dst_frame, j, (1 - t) * motion.translation(f0, j) + t * motion.translation(f1, j));
  }
}

Expected<Motion> resample(const Motion& motion, double fps) {
  if (!std::isfinite(fps) || fps <= 0) {
    return InvalidArgument("resample: frame rate must be a positive number, got " + std::to_string(fps));
  }
  if (Status s = check_fps(fps, "resample: frame rate"); !s.ok()) return s;
  if (motion.frame_count() == 0) return InvalidArgument("resample: the motion has no frames");
  const double frames_d = std::floor(motion.duration() * fps + 1e-9) + 1;
  if (Status s = check_motion_size(frames_d, motion.joint_count(), "resample: the resampled motion"); !s.ok()) {
    return s;
  }
  const int frames = static_cast<int>(frames_d);
  Motion out(motion.skeleton(), fps, frames);
  out.set_source_unit_scale(motion.source_unit_scale());
  out.set_source_name(motion.source_name());
  for (int f = 0; f < frames; ++f) sample_at_time(motion, f / fps, &out, f);
  return out;
}

Expected<Motion> clip(const Motion& motion, int first, int count) {
  if (count <= 0 || first < 0 || first + count > motion.frame_count()) {
    return OutOfRange("clip: frames [" + std::to_string(first) + ", " + std::to_string(first + count) +
                      ") are outside the motion's " + std::to_string(motion.frame_count()) + " frames");
  }
  Motion out(motion.skeleton(), motion.fps(), count);
  out.set_source_unit_scale(motion.source_unit_scale());
  out.set_source_name(motion.source_name());
  for (int f = 0; f < count; ++f) copy_frame(motion, first + f, &out, f);
  return out;
}

Expected<Motion> concatenate(const Motion& a, const Motion& b) {
  if (!a.skeleton().same_topology(b.skeleton())) {
    return InvalidArgument("concatenate: the two motions have different skeletons");
  }
  if (std::abs(a.fps() - b.fps()) > 1e-9) {
    return InvalidArgument("concatenate: frame rates differ (" + std::to_string(a.fps()) + " vs " +
                           std::to_string(b.fps()) + "); resample one first");
  }
  const double frames = static_cast<double>(a.frame_count()) + b.frame_count();
  if (Status s = check_motion_size(frames, a.joint_count(), "concatenate: the joined motion"); !s.ok()) return s;
  Motion out(a.skeleton(), a.fps(), a.frame_count() + b.frame_count());
  out.set_source_unit_scale(a.source_unit_scale());
  for (int f = 0; f < a.frame_count(); ++f) copy_frame(a, f, &out, f);
  for (int f = 0; f < b.frame_count(); ++f) copy_frame(b, f, &out, a.frame_count() + f);
  return out;
}

}  // namespace meo
