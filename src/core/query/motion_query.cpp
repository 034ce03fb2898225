#include "meo/core/query/motion_query.hpp"

#include <algorithm>
#include <cmath>

#include "meo/core/fk.hpp"
#include "meo/core/rig/canonical_body.hpp"

namespace meo {
using namespace canonical;
using program::Moment;

namespace {

Vec3 horizontal(const Vec3& v) { return Vec3(v.x(), 0.0, v.z()); }

}  // namespace

double estimate_body_height(const Skeleton& sk) {
  const WorldPose rest = rest_pose(sk);
  double lowest = 1e9;
  for (int j : {kLeftAnkle, kRightAnkle, kLeftFoot, kRightFoot})
    lowest = std::min(lowest, rest.positions[static_cast<size_t>(j)].y());
  const double h = rest.positions[kHead].y() - lowest + 0.12;
  return h > 0.5 ? h : 1.75;
}

Expected<int> scan_moment(const Motion& m, int joint, Moment moment) {
  const int n = m.frame_count();
  if (n <= 0) return InvalidArgument("the motion has no frames");
  WorldPose pose;
  auto height = [&](int f) {
    compute_world_pose(m, f, &pose);
    return pose.positions[static_cast<size_t>(joint)].y();
  };
  auto distance = [&](int f) {
    compute_world_pose(m, f, &pose);
    return horizontal(pose.positions[static_cast<size_t>(joint)] - pose.positions[kPelvis]).norm();
  };
  auto arg_best = [&](auto score) {
    int best = 0;
    double best_v = score(0);
    for (int f = 1; f < n; ++f) {
      const double v = score(f);
      if (v > best_v + 1e-12) {
        best_v = v;
        best = f;
      }
    }
    return best;
  };
  if (moment == Moment::kHighest) return arg_best(height);
  if (moment == Moment::kLowest) return arg_best([&](int f) { return -height(f); });
  if (moment == Moment::kFurthestFromBody) return arg_best(distance);
  if (moment == Moment::kClosestToBody) return arg_best([&](int f) { return -distance(f); });
  if (moment == Moment::kMidrangeHeight) {
    const int lo = arg_best([&](int f) { return -height(f); });
    const int hi = arg_best(height);
    const double mid = 0.5 * (height(lo) + height(hi));
    const int a = std::min(lo, hi), b = std::max(lo, hi);
    int best = a;
    double best_d = std::fabs(height(a) - mid);
    for (int f = a + 1; f <= b; ++f) {
      const double d = std::fabs(height(f) - mid);
      if (d < best_d) {
        best_d = d;
        best = f;
      }
    }
    return best;
  }
  return InvalidArgument(std::string("scan_moment: \"") + program::word(moment) +
                         "\" needs MotionAnalysis (foot contacts)");
}

Expected<int> scan_moment(const Motion& m, int joint, const std::string& moment) {
  if (m.frame_count() <= 0) return InvalidArgument("the motion has no frames");
  const auto typed = program::moment_of(moment);
  if (!typed) return InvalidArgument("scan_moment: \"" + moment + "\" needs MotionAnalysis (foot contacts)");
  return scan_moment(m, joint, *typed);
}

MotionAnalysis::MotionAnalysis(const Motion& motion, double height, double floor)
    : motion_(&motion), frames_(motion.frame_count()) {
  positions_ = compute_world_positions(motion, 0, frames_);
  body_.height = height > 0 ? height : estimate_body_height(motion.skeleton());
  body_.scale = body_.height / 1.75;
  lowest_.fill(frames_ > 0 ? 1e9 : 0.0);
  for (int f = 0; f < frames_; ++f) {
    for (int j = 0; j < kJointCount; ++j)
      lowest_[static_cast<size_t>(j)] = std::min(lowest_[static_cast<size_t>(j)], position(f, j).y());
  }
  double own_floor = 1e9;
  for (int j : {kLeftAnkle, kRightAnkle, kLeftFoot, kRightFoot})
    own_floor = std::min(own_floor, lowest_[static_cast<size_t>(j)]);
  body_.floor = std::isfinite(floor) ? floor : (frames_ > 0 ? own_floor : 0.0);
  // A foot that never comes down in this stretch still has the floor below it.
  for (int j : {kLeftAnkle, kRightAnkle}) {
    double& low = lowest_[static_cast<size_t>(j)];
    if (low > body_.floor + 0.15 * body_.scale) low = body_.floor + 0.08 * body_.scale;
  }
  compute_contacts();
}

Vec3 MotionAnalysis::left(int frame) const {
  Vec3 l = horizontal(position(frame, kLeftHip) - position(frame, kRightHip));
  if (l.norm() < 1e-6) l = horizontal(position(frame, kLeftShoulder) - position(frame, kRightShoulder));
  if (l.norm() < 1e-6) return Vec3::UnitX();
  return l.normalized();
}

Vec3 MotionAnalysis::forward(int frame) const { return left(frame).cross(Vec3::UnitY()).normalized(); }

double MotionAnalysis::distance_from_body(int frame, int joint) const {
  return horizontal(position(frame, joint) - position(frame, kPelvis)).norm();
}

int MotionAnalysis::seconds_to_frames(double s) const { return static_cast<int>(std::lround(s * fps())); }

int MotionAnalysis::clamp_frame(long long f) const {
  if (frames_ <= 0) return 0;
  return static_cast<int>(std::clamp<long long>(f, 0, frames_ - 1));
}

void MotionAnalysis::compute_contacts() {
  for (int side = 0; side < 2; ++side) {
    const int ankle = side == 0 ? kLeftAnkle : kRightAnkle;
    const int toe = side == 0 ? kLeftFoot : kRightFoot;
    double ankle_floor = 1e9, toe_floor = 1e9;
    for (int f = 0; f < frames_; ++f) {
      ankle_floor = std::min(ankle_floor, position(f, ankle).y());
      toe_floor = std::min(toe_floor, position(f, toe).y());
    }
    // A foot may never be planted in a clip (a held leg): its lowest point is then far above the floor.
    const double s = body_.scale;
    const double limit_floor = body_.floor + 0.25 * s;
    std::vector<bool>& c = side == 0 ? contacts_left_ : contacts_right_;
    c.assign(static_cast<size_t>(frames_), false);
    const double dt = 1.0 / fps();
    for (int f = 0; f < frames_; ++f) {
      const int a = std::max(0, f - 1), b = std::min(frames_ - 1, f + 1);
      const double span = (b - a) * dt;
      auto speed = [&](int j) { return span > 0 ? horizontal(position(b, j) - position(a, j)).norm() / span : 0.0; };
      const bool ankle_low =
          position(f, ankle).y() < std::min(ankle_floor, limit_floor) + 0.05 * s && speed(ankle) < 0.6 * s;
      const bool toe_low = position(f, toe).y() < std::min(toe_floor, limit_floor) + 0.04 * s && speed(toe) < 0.6 * s;
      c[static_cast<size_t>(f)] = ankle_low || toe_low;
    }
    // Drop flickers: contact or air runs shorter than 0.05 s are merged into their neighbours.
    const int min_run = std::max(1, seconds_to_frames(0.05));
    for (int pass = 0; pass < 2; ++pass) {
      const bool value = pass == 1;  // first fill short gaps, then remove short contacts
      int f = 0;
      while (f < frames_) {
        if (c[static_cast<size_t>(f)] != value) {
          ++f;
          continue;
        }
        int e = f;
        while (e + 1 < frames_ && c[static_cast<size_t>(e + 1)] == value) ++e;
        if (e - f + 1 < min_run && f > 0 && e < frames_ - 1) {
          for (int k = f; k <= e; ++k) c[static_cast<size_t>(k)] = !value;
        }
        f = e + 1;
      }
    }
  }
}

const std::vector<bool>& MotionAnalysis::contacts(int ankle) const {
  return ankle == kLeftAnkle || ankle == kLeftFoot ? contacts_left_ : contacts_right_;
}

std::vector<ContactRun> MotionAnalysis::contact_runs(int ankle) const {
  std::vector<ContactRun> runs;
  const auto& c = contacts(ankle);
  for (int f = 0; f < frames_; ++f) {
    if (!c[static_cast<size_t>(f)]) continue;
    int e = f;
    while (e + 1 < frames_ && c[static_cast<size_t>(e + 1)]) ++e;
    runs.push_back({f, e});
    f = e;
  }
  return runs;
}

Expected<int> MotionAnalysis::moment_frame(int joint, const std::string& moment) const {
  if (frames_ <= 0) return InvalidArgument("the motion has no frames");
  const auto typed = program::moment_of(moment);
  if (!typed) return InvalidArgument("unknown moment \"" + moment + "\"");
  return moment_frame(joint, *typed);
}

Expected<int> MotionAnalysis::moment_frame(int joint, Moment moment) const {
  if (frames_ <= 0) return InvalidArgument("the motion has no frames");
  auto arg_best = [&](auto score) {
    int best = 0;
    double best_v = score(0);
    for (int f = 1; f < frames_; ++f) {
      const double v = score(f);
      if (v > best_v + 1e-12) {
        best_v = v;
        best = f;
      }
    }
    return best;
  };
  if (moment == Moment::kHighest) return arg_best([&](int f) { return height_of(f, joint); });
  if (moment == Moment::kLowest) return arg_best([&](int f) { return -height_of(f, joint); });
  if (moment == Moment::kFurthestFromBody) return arg_best([&](int f) { return distance_from_body(f, joint); });
  if (moment == Moment::kClosestToBody) return arg_best([&](int f) { return -distance_from_body(f, joint); });
  if (moment == Moment::kMidrangeHeight) {
    // The first frame, on the way from the lowest to the highest point, at mid height.
    const int lo = arg_best([&](int f) { return -height_of(f, joint); });
    const int hi = arg_best([&](int f) { return height_of(f, joint); });
    const double mid = 0.5 * (height_of(lo, joint) + height_of(hi, joint));
    const int a = std::min(lo, hi), b = std::max(lo, hi);
    int best = a;
    for (int f = a; f <= b; ++f) {
      if (std::fabs(height_of(f, joint) - mid) < std::fabs(height_of(best, joint) - mid)) best = f;
    }
    return best;
  }
  if (moment == Moment::kTouchesGround || moment == Moment::kLeavesGround) {
    if (joint != kLeftAnkle && joint != kRightAnkle)
      return InvalidArgument(std::string(program::word(moment)) + " is defined for the feet only");
    const auto runs = contact_runs(joint);
    const std::string foot = joint == kLeftAnkle ? "left_foot" : "right_foot";
    for (const auto& r : runs) {
      if (moment == Moment::kTouchesGround && r.first > 0) return r.first;
      if (moment == Moment::kLeavesGround && r.last < frames_ - 1) return r.last;
    }
    return OutOfRange(foot +
                      (moment == Moment::kTouchesGround ? " never touches the ground after the first frame"
                                                        : " never leaves the ground") +
                      " in this motion");
  }
  return InvalidArgument(std::string("unknown moment \"") + program::word(moment) + "\"");
}

int MotionAnalysis::next_significant_extremum(int joint, int frame) const {
  frame = clamp_frame(frame);
  const int a = clamp_frame(frame + seconds_to_frames(0.25));
  const int b = clamp_frame(frame + seconds_to_frames(1.5));
  if (a <= frame) return frame;
  // Limbs move relative to the pelvis; the pelvis itself moves up and down (a jump, a squat), so
  // its walking travel does not count.
  auto rel = [&](int f) {
    return joint == kPelvis ? Vec3(0, position(f, joint).y(), 0) : Vec3(position(f, joint) - position(f, kPelvis));
  };
  const Vec3 p0 = rel(frame);
  auto disp = [&](int f) { return (rel(f) - p0).norm(); };
  const double significant = 0.12 * body_.scale;
  int best = a;
  for (int f = a; f <= b; ++f) {
    const double d = disp(f);
    const bool peak = (f == b || d >= disp(std::min(b, f + 1))) && (f == a || d >= disp(f - 1));
    if (peak && d >= significant && f < b) return f;
    if (d > disp(best)) best = f;
  }
  if (disp(best) >= 0.05 * body_.scale) return best;
  return clamp_frame(frame + seconds_to_frames(0.5));
}

std::vector<int> MotionAnalysis::important_frames() const {
  std::vector<int> out;
  if (frames_ <= 0) return out;
  for (int j : {kLeftWrist, kRightWrist, kLeftAnkle, kRightAnkle}) {
    double lo_y = 1e9, hi_y = -1e9, lo_d = 1e9, hi_d = -1e9;
    int f_lo_y = 0, f_hi_y = 0, f_lo_d = 0, f_hi_d = 0;
    for (int f = 0; f < frames_; ++f) {
      const double y = position(f, j).y() - position(f, kPelvis).y();
      const double d = distance_from_body(f, j);
      if (y < lo_y) lo_y = y, f_lo_y = f;
      if (y > hi_y) hi_y = y, f_hi_y = f;
      if (d < lo_d) lo_d = d, f_lo_d = f;
      if (d > hi_d) hi_d = d, f_hi_d = f;
    }
    const double significant = 0.3 * body_.scale;
    if (hi_y - lo_y >= significant) {
      out.push_back(f_lo_y);
      out.push_back(f_hi_y);
    }
    if (hi_d - lo_d >= significant) {
      out.push_back(f_lo_d);
      out.push_back(f_hi_d);
    }
  }
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

}  // namespace meo
