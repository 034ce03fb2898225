// Lifts of the waist the planted legs cannot reach (docs/ENGINE.md, "Jumps from the ground"):
// a small lift rises onto the toes; a larger one releases the foot contacts for a ballistic jump:
// a crouch, take-off, a parabolic flight under g alone with the knees tucked, landing on the
// source's own foot positions and a crouch to absorb it. The apex is the asked height over the
// source's (over its own jump's apex where the source jumps there); the flight time follows from g
// and that height, centred on the source's own flight when it has one, so take-off and landing fall
// on its footfalls. Every frame of the jump is written (they become keyframes), so the feet are
// planted exactly where the source had them until take-off and again from landing on: no skating.
#pragma once

#include "meo/core/engine/pose_editor.hpp"
#include "meo/core/motion.hpp"
#include "meo/core/query/motion_query.hpp"
#include "meo/core/status.hpp"

namespace meo {

struct JumpPlan {
  int crouch_start = 0, takeoff = 0, apex = 0, landing = 0, recover_end = 0;  // frames of the loaded motion
  double apex_lift = 0;    // metres the waist's apex rises above the source's (its path, or its own jump's apex)
  double air_seconds = 0;  // take-off to landing
  double takeoff_s = 0, landing_s = 0;  // the flight's ends in seconds (between frames)
  double peak = 0;                      // the waist's height at the apex (m): the source's plus apex_lift
  bool source_flight = false;           // fitted around the source's own flight (both feet off the ground)
  double crouch = 0;                    // metres the waist dips before take-off and after landing
  bool moved_apex = false;              // the apex was moved off the asked frame to fit the jump into the clip
};

// Lifts up to this (x body scale) rise onto the toes; larger ones jump.
constexpr double kToeRiseLimit = 0.05;
// The jump's apex lift for an asked waist lift (a standing rise): 2.5 times it (0.2 m x scale for "normal").
constexpr double kJumpHeightFactor = 2.5;

// A jump whose apex is at `frame`, or centred on the source's own flight when one (0.15 to 1 s with
// neither foot in contact) lies within 0.5 s of it; moved later / earlier when the crouch or the
// landing would leave the clip. The flight time is solved so the ballistic root from its take-off
// height to its landing height (the source root's there) peaks `apex_lift` over the source's apex.
// An error names the clip length when the clip is too short for it.
Expected<JumpPlan> plan_jump(const MotionAnalysis& a, int frame, double apex_lift);

// Whether `frame` lies in the source's own flight (the run plan_jump centres on): a waist lift there
// is a higher jump, not a lift of one airborne frame.
bool in_source_flight(const MotionAnalysis& a, int frame);

// Writes the jump into frames plan.crouch_start..plan.recover_end of `work` (a copy of the loaded
// motion, possibly edited by earlier MEOs): the root follows the jump's height profile on top of
// its own path, the legs are re-solved so the feet stay where they are on the ground and rise with
// the body (plus the tuck) in the air.
void apply_jump(const JumpPlan& plan, const MotionAnalysis& a, Motion* work);

// Raises the heels about the toes of the planted feet so the waist can rise by `lift` at `frame`;
// returns the lift reached (at most `lift`).
double rise_onto_toes(PoseEditor* pose, const MotionAnalysis& a, int frame, double lift);

}  // namespace meo
