// Lifts of the waist the planted legs cannot reach (docs/ENGINE.md, "Jumps from the ground"):
// a small lift rises onto the toes; a larger one releases the foot contacts for a ballistic jump:
// a crouch, take-off, a parabolic flight (apex height h, air time 2 sqrt(2h/g)) with the knees
// tucked, landing on the source's own foot positions and a crouch to absorb it. Every frame of the
// jump is written (they become keyframes), so the feet are planted exactly where the source had
// them until take-off and again from landing on: no skating.
#pragma once

#include "meo/core/engine/pose_editor.hpp"
#include "meo/core/motion.hpp"
#include "meo/core/query/motion_query.hpp"
#include "meo/core/status.hpp"

namespace meo {

struct JumpPlan {
  int crouch_start = 0, takeoff = 0, apex = 0, landing = 0, recover_end = 0;  // frames of the loaded motion
  double apex_lift = 0;     // metres the waist rises above its source path at the apex
  double air_seconds = 0;   // take-off to landing
  double crouch = 0;        // metres the waist dips before take-off and after landing
  bool moved_apex = false;  // the apex was moved off the asked frame to fit the jump into the clip
};

// Lifts up to this (x body scale) rise onto the toes; larger ones jump.
constexpr double kToeRiseLimit = 0.05;
// The jump's apex lift for an asked waist lift (a standing rise): 2.5 times it (0.2 m x scale for "normal").
constexpr double kJumpHeightFactor = 2.5;

// A jump with its apex at `frame` (moved later / earlier when the crouch or the landing would leave
// the clip). An error names the clip length when the clip is too short for it.
Expected<JumpPlan> plan_jump(const MotionAnalysis& a, int frame, double apex_lift);

// Writes the jump into frames plan.crouch_start..plan.recover_end of `work` (a copy of the loaded
// motion, possibly edited by earlier MEOs): the root follows the jump's height profile on top of
// its own path, the legs are re-solved so the feet stay where they are on the ground and rise with
// the body (plus the tuck) in the air.
void apply_jump(const JumpPlan& plan, const MotionAnalysis& a, Motion* work);

// Raises the heels about the toes of the planted feet so the waist can rise by `lift` at `frame`;
// returns the lift reached (at most `lift`).
double rise_onto_toes(PoseEditor* pose, const MotionAnalysis& a, int frame, double lift);

}  // namespace meo
