// What the body does when a hand or foot is asked to go further than the limb reaches
// (docs/ENGINE.md, "Reaching past the limb"): the collar bone lifts the shoulder toward the
// target, the trunk bends toward it, a hand reaching up rises onto the toes, a foot reaching out
// carries the hips after it. Each helper moves the pose only while the target is still out of reach,
// and each has a fixed anatomical cap, so a target within reach leaves the pose exactly as it was.
#pragma once

#include "meo/core/engine/pose_editor.hpp"
#include "meo/core/query/motion_query.hpp"

namespace meo {

// A limb as the two-bone chain the IK solves: hip-knee-ankle or shoulder-elbow-wrist.
struct LimbChain {
  int upper, mid, end;
};

// The chain ending at a wrist or an ankle (canonical ids).
LimbChain limb_chain(int end);

// Length of the chain in the current pose (upper to mid plus mid to end).
double limb_length(const PoseEditor& pose, const LimbChain& c);

// Moves the body so `target` comes within reach of the chain's end, as far as the caps allow:
// - hands: collar elevation (at most kCollarLimitDeg toward a target above the shoulder,
//   kCollarOtherDeg otherwise), then the trunk bends at the lower back (at most 70 degrees forward,
//   25 backward, 35 sideways, 35 twisting; trunk_limit_deg), then, with `body_follows`, a hand
//   reaching up rises onto the toes of the planted feet (at most kToeRiseLimit x scale);
// - feet, with `body_follows`: the hips follow a foot asked to go mostly horizontally (at most
//   kHipFollow x scale, with the other, planted foot kept in place).
// A pin or contact that drags the body passes body_follows = false (it moves the body itself).
struct ReachOutcome {
  double shortfall = 0;  // how far the target is still beyond the reach (metres, 0 when reachable)
  bool toes = false;     // the body rose (onto the toes of the planted feet): the feet are placed here
  bool hips = false;     // the hips followed a foot: the other foot is placed here
};
ReachOutcome reach_toward(PoseEditor* pose, const LimbChain& c, const Vec3& target, const MotionAnalysis& a, int frame,
                          bool body_follows);

// The trunk's bend limit (degrees) for a positive rotation about `axis` (world) at `frame`, in the
// character's facing frame: 70 forward, 25 backward, 35 sideways, 35 twisting, blended
// elliptically for axes in between.
double trunk_limit_deg(const Vec3& axis, const MotionAnalysis& a, int frame);

constexpr double kCollarLimitDeg = 25.0;  // toward a target above the shoulder
constexpr double kCollarOtherDeg = 10.0;  // toward any other target
constexpr double kHipFollow = 0.12;

// True when the chain is straight (within 2% of its length) and points within `max_deg` of `dir`
// from its upper joint: the end cannot go further along `dir` without moving the upper joint.
// The cone Fidelity-Auto accepts as "already as far as the limb goes" (the most an arm at this angle
// could still gain by swinging onto the asked direction is 1 - cos 30 = 13% of its length).
constexpr double kFullReachDeg = 30.0;
bool at_full_reach(const PoseEditor& pose, const LimbChain& c, const Vec3& dir, double max_deg);

}  // namespace meo

namespace meo {

// Moves the root by `delta`, re-solving each planted foot (but `skip`) back onto its place. With
// `shorten`, the move is cut (after lowering the hips up to 15 cm for a weight shift) so that planted
// legs still reach; otherwise a planted foot that cannot reach comes along with the body. Returns
// the move made.
Vec3 move_body(PoseEditor* pose, Vec3 delta, int frame, const MotionAnalysis& a, bool shorten = true, int skip = -1);

}  // namespace meo
