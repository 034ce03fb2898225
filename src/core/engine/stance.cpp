#include "meo/core/engine/stance.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "meo/core/engine/anatomy.hpp"
#include "meo/core/engine/pose_editor.hpp"
#include "meo/core/engine/reach.hpp"
#include "meo/core/rig/canonical_body.hpp"

namespace meo {
using namespace canonical;

namespace {

constexpr std::array<int, 2> kAnkles = {kLeftAnkle, kRightAnkle};

int ankle_of(int joint) {
  if (joint == kLeftHip || joint == kLeftKnee || joint == kLeftAnkle) return kLeftAnkle;
  if (joint == kRightHip || joint == kRightKnee || joint == kRightAnkle) return kRightAnkle;
  return -1;
}

// One frame's joint rotations and root, to try pelvis heights from the same start.
struct FrameState {
  std::vector<Quat> rotations;
  Vec3 root = Vec3::Zero();
  void save(const Motion& m, int f) {
    rotations.resize(static_cast<size_t>(m.joint_count()));
    for (int j = 0; j < m.joint_count(); ++j) rotations[static_cast<size_t>(j)] = m.rotation(f, j);
    root = m.root_translation(f);
  }
  void restore(Motion* m, int f) const {
    for (int j = 0; j < m->joint_count(); ++j) m->rotation(f, j) = rotations[static_cast<size_t>(j)];
    m->set_root_translation(f, root);
  }
};

// What a pelvis height leaves undone: the largest distance between a planted ankle and its pin, and
// the deepest a foot in the air stays below its lowest point in the source (ankle or toe) after its
// leg has been bent to lift it.
struct Placed {
  double miss = 0;
  double below = 0;
};

// How far the ankle or toe of `ankle`'s foot is below its lowest point in `a` (<= 0: on or above).
double below_floor(const PoseEditor& pose, int ankle, const MotionAnalysis& a) {
  const int toe = ankle == kLeftAnkle ? kLeftFoot : kRightFoot;
  return std::max(a.lowest(ankle) - pose.position(ankle).y(), a.lowest(toe) - pose.position(toe).y());
}

// The body moved by `drop` as `mv` says (the pelvis down by it, or tilted about a hip by it) and every
// planted foot solved back onto its pin; a foot in the air that would go below its lowest point in
// `a` (ankle or toe) is lifted onto it, as far as its leg can fold (a pelvis sunk almost to the floor
// leaves it no room).
Placed place(PoseEditor* pose, double drop, const std::array<FootPin, 2>& pins, const MotionAnalysis& a,
             const StanceMove& mv) {
  if (drop != 0 && mv.tilt) {
    const Vec3 pivot = pose->position(mv.hip);
    pose->rotate_world(kPelvis, Quat(Eigen::AngleAxisd(drop, pose->world_rotation(kPelvis) * Vec3::UnitX())));
    pose->translate_root(pivot - pose->position(mv.hip));
  } else if (drop != 0) {
    pose->translate_root(Vec3(0, -drop, 0));
  }
  Placed out;
  for (size_t s = 0; s < 2; ++s) {
    const LimbChain c = limb_chain(kAnkles[s]);
    if (!pins[s].planted) {
      const double below = below_floor(*pose, c.end, a);
      if (below > 0) {
        const Quat foot = pose->world_rotation(c.end);
        pose->solve_two_bone(c.upper, c.mid, c.end, pose->position(c.end) + Vec3(0, below, 0),
                             default_hinge_axis(*pose, c.mid));
        pose->set_world_rotation(c.end, foot);
        out.below = std::max(out.below, below_floor(*pose, c.end, a));
      }
      continue;
    }
    out.miss = std::max(
        out.miss, pose->solve_two_bone(c.upper, c.mid, c.end, pins[s].position, default_hinge_axis(*pose, c.mid)));
    pose->set_world_rotation(c.end, pins[s].rotation);
  }
  return out;
}

}  // namespace

std::array<FootPin, 2> pin_feet(const Motion& work, int frame, const MotionAnalysis& a) {
  std::array<FootPin, 2> pins;
  const PoseEditor pose(work, frame);
  for (size_t s = 0; s < 2; ++s) {
    // In contact, or within 3 cm of the floor (a contact's first or last frame by another measure).
    pins[s].planted = a.in_contact(frame, kAnkles[s]) ||
                      pose.position(kAnkles[s]).y() - a.lowest(kAnkles[s]) <= 0.03 * a.body().scale;
    pins[s].position = pose.position(kAnkles[s]);
    pins[s].rotation = pose.world_rotation(kAnkles[s]);
  }
  return pins;
}

namespace {

// The pelvis drop in [from, to] whose measure(drop) is closest to `wanted`: a coarse scan by `step`,
// then bisection in the first bracket that crosses `wanted`. NaN measures (a foot out of reach) are
// skipped. False when no drop in the range has a measure.
template <typename Measure>
bool find_drop(const Measure& measure, double wanted, double from, double to, double step, double* drop) {
  double best_gap = std::numeric_limits<double>::infinity();
  double prev_drop = 0, prev_gap = std::numeric_limits<double>::quiet_NaN();
  double lo = 0, hi = 0;
  bool bracketed = false;
  for (double d = from; d <= to + 1e-9; d += step) {
    const double gap = measure(d) - wanted;
    if (!std::isnan(gap) && std::fabs(gap) < best_gap) {
      best_gap = std::fabs(gap);
      *drop = d;
    }
    if (!bracketed && !std::isnan(gap) && !std::isnan(prev_gap) && (prev_gap <= 0) != (gap <= 0)) {
      bracketed = true;
      lo = prev_drop;
      hi = d;
    }
    prev_drop = d;
    prev_gap = gap;
  }
  if (!std::isfinite(best_gap)) return false;
  if (!bracketed) return true;
  const bool lo_below = measure(lo) - wanted <= 0;
  for (int i = 0; i < 14; ++i) {
    const double mid = 0.5 * (lo + hi);
    const double g = measure(mid) - wanted;
    if (std::isnan(g)) break;
    ((g <= 0) == lo_below ? lo : hi) = mid;
  }
  // The bracket's middle, unless it fell just outside reach: then the scan's best stays.
  if (!std::isnan(measure(0.5 * (lo + hi)))) *drop = 0.5 * (lo + hi);
  return true;
}

}  // namespace

StanceMove stance_move(int joint) {
  StanceMove mv;
  if (joint == kLeftHip || joint == kRightHip) {
    mv.tilt = true;
    mv.hip = joint;
  }
  return mv;
}

std::vector<bool> hip_keeps_foot(int side, const std::vector<std::array<FootPin, 2>>& pins,
                                 const std::vector<bool>& partner, bool stretch) {
  const size_t own = static_cast<size_t>(side), other = 1 - own;
  bool turns = false;  // over a stretch: the other foot is up on one of this foot's planted frames
  for (const auto& p : pins) turns = turns || (p[own].planted && !p[other].planted);
  std::vector<bool> keeps(pins.size(), false);
  for (size_t k = 0; k < pins.size(); ++k) {
    const bool carries = stretch ? turns : !pins[k][other].planted;
    keeps[k] = pins[k][own].planted && (carries || (k < partner.size() && partner[k]));
  }
  return keeps;
}

StanceOutcome keep_stance(Motion* work, int frame, int joint, program::Direction direction, double wanted,
                          const std::array<FootPin, 2>& pins, const MotionAnalysis& a, const MeasureReference& ref) {
  const double scale = a.body().scale;
  StanceOutcome out;
  const int ankle = ankle_of(joint);
  if (ankle < 0 || !pins[ankle == kLeftAnkle ? 0 : 1].planted) return out;
  const StanceMove mv = stance_move(joint);
  FrameState start;
  start.save(*work, frame);
  const double reach_tol = 0.002 * scale;
  // measure(drop), or NaN when a planted foot cannot reach its pin from there, or (`clear`) a foot in
  // the air cannot be kept above the floor (the pelvis sunk below what the swinging leg can fold to).
  // A foot in the air already below the floor at the frame's own height (an earlier op sank the
  // body) may stay as deep, no deeper.
  double allowed_below = reach_tol;
  {
    PoseEditor pose(work, frame);
    allowed_below = std::max(reach_tol, place(&pose, 0, pins, a, mv).below + reach_tol);
    start.restore(work, frame);
  }
  bool clear = true;
  auto measure = [&](double drop) {
    start.restore(work, frame);
    PoseEditor pose(work, frame);
    const Placed placed = place(&pose, drop, pins, a, mv);
    if (placed.miss > reach_tol || (clear && placed.below > allowed_below))
      return std::numeric_limits<double>::quiet_NaN();
    return measure_rotation(pose, joint, direction, ref).value;
  };
  // From 30 cm up to 60 cm down, scaled to the body; tilted (a hip), 40 degrees either way by 3. Where
  // no move keeps the feet in the air that clear of the floor, the planted feet alone decide.
  const double from = mv.tilt ? -0.7 : -0.3 * scale, to = mv.tilt ? 0.7 : 0.6 * scale;
  const double step = mv.tilt ? 0.05 : 0.04 * scale;
  double drop = 0;
  bool found = find_drop(measure, wanted, from, to, step, &drop);
  if (!found) {
    clear = false;
    found = find_drop(measure, wanted, from, to, step, &drop);
  }
  if (!found) {
    // No height keeps the feet planted (they were out of reach before): the rotation stays as asked.
    start.restore(work, frame);
    out.limited = true;
    return out;
  }
  out.kept = true;
  out.reached = measure(drop);
  out.drop = drop;
  out.vertical = mv.tilt ? 0.0 : drop;
  out.limited = std::fabs(out.reached - wanted) > 2.0;
  return out;
}

void raise_heel(PoseEditor* pose, int ankle, double degrees) {
  const LimbChain c = limb_chain(ankle);
  const int toe = ankle == kLeftAnkle ? kLeftFoot : kRightFoot;
  const Vec3 t = pose->position(toe), heel = pose->position(ankle) - t;
  Vec3 across = Vec3(-heel.x(), 0, -heel.z()).cross(Vec3::UnitY());
  if (across.norm() < 1e-6) return;
  across.normalize();
  // The sign that lifts the ankle about the toe.
  const auto turned = [&](double angle) { return Quat(Eigen::AngleAxisd(angle, across)); };
  const double sign = (turned(0.1) * heel).y() > (turned(-0.1) * heel).y() ? 1.0 : -1.0;
  const Quat turn = turned(sign * deg_to_rad(degrees));
  const Quat foot = turn * pose->world_rotation(ankle);
  pose->solve_two_bone(c.upper, c.mid, c.end, t + turn * heel, default_hinge_axis(*pose, c.mid));
  pose->set_world_rotation(ankle, foot);
}

namespace {

// place() with the body moved `delta` further (as `mv` moves it) than the frame's own solution, but
// no lower than keeps every foot in the air above the floor: where the smoothed height would sink the pelvis
// past what the swinging leg can fold to, the pelvis stays as low as it may (bisected between
// `delta` and the frame's own height). A foot already below at the frame's own height goes no deeper.
void place_clear(Motion* work, int f, double delta, const std::array<FootPin, 2>& pins, const MotionAnalysis& a,
                 const StanceMove& mv) {
  FrameState start;
  start.save(*work, f);
  const double tol = 0.002 * a.body().scale;
  const auto below_at = [&](double d) {
    start.restore(work, f);
    PoseEditor pose(work, f);
    return place(&pose, d, pins, a, mv).below;
  };
  if (delta <= 0 && !mv.tilt) {  // a higher pelvis only lifts the feet in the air
    below_at(delta);
    return;
  }
  const double allowed = std::max(tol, below_at(0) + tol);  // no deeper than the frame's own height
  if (below_at(delta) <= allowed) return;
  double lo = 0, hi = delta;  // allowed at lo, too deep at hi
  for (int i = 0; i < 12; ++i) {
    const double mid = 0.5 * (lo + hi);
    (below_at(mid) <= allowed ? lo : hi) = mid;
  }
  below_at(lo);
}

}  // namespace

void smooth_stance(Motion* work, const std::vector<double>& drops, const std::vector<std::array<FootPin, 2>>& pins,
                   const MotionAnalysis& a, int joint) {
  const double fps = a.fps();
  const int n = static_cast<int>(drops.size());
  std::vector<double> filled(drops);
  // Frames with no kept stance take the drop of their kept neighbours (linearly between two).
  int prev = -1;
  for (int f = 0; f <= n; ++f) {
    if (f < n && std::isnan(filled[static_cast<size_t>(f)])) continue;
    const double a = prev >= 0 ? filled[static_cast<size_t>(prev)] : (f < n ? filled[static_cast<size_t>(f)] : 0.0);
    const double b = f < n ? filled[static_cast<size_t>(f)] : a;
    for (int g = prev + 1; g < f; ++g) {
      const double t = (g - prev) / static_cast<double>(f - prev);
      filled[static_cast<size_t>(g)] = prev >= 0 && f < n ? a + t * (b - a) : (prev >= 0 ? a : b);
    }
    prev = f;
  }
  if (prev < 0) return;  // no frame kept a stance
  const int half = std::max(1, static_cast<int>(std::lround(0.075 * fps)));
  for (int f = 0; f < n; ++f) {
    double sum = 0;
    int count = 0;
    for (int g = std::max(0, f - half); g <= std::min(n - 1, f + half); ++g, ++count)
      sum += filled[static_cast<size_t>(g)];
    const double smooth = sum / count;
    const double made = std::isnan(drops[static_cast<size_t>(f)]) ? 0.0 : drops[static_cast<size_t>(f)];
    place_clear(work, f, smooth - made, pins[static_cast<size_t>(f)], a, stance_move(joint));
  }
}

}  // namespace meo
