// The spatial MEOs (rotate, translate, relative translate, fix joint) applied to the keyframes of a
// working copy of the loaded motion (docs/ENGINE.md, "The pipeline", step 2). Each call resolves its times, edits
// the frames it names in place, and records what it did in an OpOutcome for the report and the
// fidelity checks. Magnitudes scale with the body (MotionAnalysis::body().scale).
#pragma once

#include <string>
#include <vector>

#include "meo/core/engine/time_resolver.hpp"
#include "meo/core/motion.hpp"
#include "meo/core/program/program.hpp"
#include "meo/core/program/typed_program.hpp"
#include "meo/core/query/motion_query.hpp"

namespace meo {

struct OpOutcome {
  int index = 0;              // position in the program
  program::Op op;             // the call as written (after normalize_program)
  program::TypedOp typed;     // the same call compiled (typed_program.hpp); the engine reads this one
  std::string text;           // the call as canonical Python
  std::vector<int> frames;    // keyframes this op edited (frames of the loaded motion)
  int first = -1, last = -1;  // the resolved time or interval
  int joint = -1;             // canonical id of the edited joint (-1 for speed)
  bool moves_root = false;
  bool left_leg = false, right_leg = false;  // legs this op moves on purpose (no foot clean-up)
  double magnitude = 0;                      // metres (translations) or degrees (rotations) intended
  // Fidelity-Auto (filled by check_fidelity / the speed stage).
  bool passed = false;
  bool at_limit =
      false;  // passed mostly on frames at a limit: a joint stop, the floor, a straight limb pointing the asked way
  std::string check;  // what was tested, with the measured value
  // A waist lift the planted legs could not reach (docs/ENGINE.md, "Jumps from the ground"):
  // a jump (takeoff >= 0; `first` is the apex) or a rise onto the toes.
  int takeoff = -1, landing = -1;
  double air_seconds = 0;
  bool on_toes = false;
  // A hip or knee rotation on a planted leg (stance.hpp): frames where the body moved instead of the
  // foot, those where no pelvis height reached the asked measure, and the largest pelvis drop (m).
  int stance_frames = 0, stance_limited = 0;
  double stance_drop = 0;
  // Speed ops: the segment in output seconds and its source length.
  double source_seconds = 0, output_seconds = 0, hold_seconds = 0;
};

struct SpatialContext {
  const MotionAnalysis* loaded = nullptr;  // analysis of the loaded (unedited) motion
  TimeResolver* times = nullptr;           // resolves the op's times on that motion
  // The whole program's ops, when known: a hip rotation looks for the ops it is part of (a bow, a
  // squat: stance.hpp, hip_keeps_foot).
  const std::vector<program::TypedOp>* ops = nullptr;
};

// Rotate, translate, relative translate, fix joint. `work` has the loaded motion's frame count.
Status apply_spatial_op(const program::TypedOp& op, const SpatialContext& ctx, Motion* work, OpOutcome* out);

// Offset a translate MEO asks for at a frame (facing frame, scaled to the body).
// `joint` is a canonical id (kLeftWrist, kPelvis, ...).
Vec3 translate_offset(int joint, program::Direction direction, program::Amount amount, const MotionAnalysis& analysis,
                      int frame);

// slightly 0.5, normal 1, a_lot 1.8.
double translate_factor(program::Amount amount);

}  // namespace meo
