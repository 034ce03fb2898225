// Planted legs keep their contacts (docs/ENGINE.md, "Planted legs"): a knee or ankle rotation
// asked on a leg whose foot is planted at that frame moves the body, not the foot (a planted ankle
// flexes by the shin tilting over the foot as the pelvis lowers). A hip rotation keeps its planted
// foot where that leg carries the body (hip_keeps_foot); elsewhere it moves its leg ("raise your
// knee" lifts the foot). The pelvis is
// lowered (or raised) until the two-bone IK that puts every planted foot back on its place gives the
// joint the measure the rotation asked for; the other planted foot keeps its place too. Where no
// pelvis height gets there with the feet in reach, the nearest one is used and the outcome says so.
#pragma once

#include <array>
#include <vector>

#include "meo/core/engine/anatomy.hpp"
#include "meo/core/engine/pose_editor.hpp"
#include "meo/core/motion.hpp"
#include "meo/core/program/program.hpp"
#include "meo/core/query/motion_query.hpp"

namespace meo {

// Where a planted foot stays: the ankle's world position and orientation before the rotation.
struct FootPin {
  bool planted = false;
  Vec3 position = Vec3::Zero();
  Quat rotation = Quat::Identity();
};

// The two feet of `frame` of `work`: planted where the source (`a`) is in contact there, or the ankle
// is within 3 cm of its lowest point.
std::array<FootPin, 2> pin_feet(const Motion& work, int frame, const MotionAnalysis& a);

struct StanceOutcome {
  bool kept = false;     // the leg was planted: the body moved instead of the foot
  bool limited = false;  // no pelvis height reached the asked measure with the feet planted
  double drop = 0;       // metres the pelvis went down (negative: up), or radians tilted (stance_move)
  double vertical = 0;   // metres the pelvis went down (0 for a tilt)
  double reached = 0;    // the joint's measure after (degrees)
};

// The hip rule (docs/ENGINE.md, "Planted legs"), per frame of a hip op on `side` (0 left, 1
// right) with `pins` per frame: whether its foot stays (the body moves) rather than the leg lifting.
// It stays where `partner` (per frame: the same program flexes or extends the other hip the same
// way, the waist the same way, or a knee when the hip flexes, within 0.25 s: a bow, a squat, a
// crouch, both legs carrying the body) says so, or where the other foot is not planted to stand on:
// at a moment, at that frame; over a stretch (`stretch`, a posture), on every planted frame when the
// other foot is up on any of them (the feet take turns, as in a walk). With both feet planted and no
// partner the leg lifts: a knee raised, a kick, a leg swing.
std::vector<bool> hip_keeps_foot(int side, const std::vector<std::array<FootPin, 2>>& pins,
                                 const std::vector<bool>& partner, bool stretch);

// How the body moves to give a planted leg's joint its measure: the pelvis down (a knee, an ankle), or
// for a hip the pelvis and trunk tilted about that hip, forward for a flex (a bow, the hips going
// back) and back for an extend (the thigh over the planted foot keeps its place, the pelvis turns
// on it).
struct StanceMove {
  bool tilt = false;  // tilt about `hip` by the amount (radians) instead of lowering by it (metres)
  int hip = -1;
};
StanceMove stance_move(int joint);

// After a rotation of `joint` (a knee, ankle or hip) at `frame` of `work` made its
// measure `wanted` (measure_rotation with `direction` and `ref`), puts the planted `pins` back and
// moves the body (stance_move) so the joint's measure is as close to `wanted` as the legs allow.
// Nothing changes (kept false) when the joint's own foot is not planted; when no height keeps the
// planted feet in reach, nothing changes either and `limited` says so (the report warns). A foot in the air that the
// lowered pelvis would put through the floor (below its lowest point in `a`) is lifted onto it; a
// height from which its leg cannot fold enough to lift it is out of reach, unless no height is.
StanceOutcome keep_stance(Motion* work, int frame, int joint, program::Direction direction, double wanted,
                          const std::array<FootPin, 2>& pins, const MotionAnalysis& a,
                          const MeasureReference& ref = {});

// An ankle extended (pointed) on a planted foot: the foot pivots about its toe joint by `degrees`,
// lifting the heel, and the leg is re-solved to the raised ankle (the hips stay). The toe keeps its
// place on the floor; the ankle leaves its place on purpose (a heel raise).
void raise_heel(PoseEditor* pose, int ankle, double degrees);

// For an op of `joint` over many frames: the pelvis heights (or a hip's tilts, stance_move) found
// frame by frame are made continuous (frames with no planted foot take the drop of their
// neighbours, then a 0.15 s moving average, no lower on a frame than keeps its feet in the air above
// the floor), and the planted feet are put back on `pins` after. `drops` holds, per frame of `work`,
// the drop made (NaN where the op did not keep a stance).
void smooth_stance(Motion* work, const std::vector<double>& drops, const std::vector<std::array<FootPin, 2>>& pins,
                   const MotionAnalysis& a, int joint);

}  // namespace meo
