// The rotation MEO's notion of "how flexed is this joint", one definition per joint and direction,
// used both to make the edit and to check it (Fidelity-Auto). Every measure is an angle in degrees
// with an anatomical limit; do_rotate moves the measure a fraction of the way to the limit:
//   knees, elbows     bend between the two bones; flex limit 150 (knee) / 145 (elbow), extend 0.
//   hips, shoulders   flex / extend / abduct: the bone's elevation in the sagittal / frontal plane
//                     of the pelvis / chest frame (0 = hanging down; flex 170 / 110, extend -50 / -30,
//                     abduct 170 / 50 for shoulder / hip), moved in that plane (docs/ENGINE.md,
//                     "Anatomical planes"). Adduct, and a bone almost along the plane's normal: the
//                     angle between the bone and a limit direction (limit 0), moved by the shortest arc.
//   ankles            flex (dorsiflexion, toes toward the shin) / extend (plantarflexion, toes
//                     pointed): the angle between shin and foot (ankle to toe joint) the clip's own
//                     planted foot has (MeasureReference), less the pose's, so 0 = standing as in
//                     the clip wherever the rig puts its toe joint; flex limit 20, extend -50. On a
//                     planted foot the foot stays and the shin moves over it (stance.hpp).
//   waist             trunk pitch in the pelvis frame, forward positive; flex 90, extend -30. Applied
//                     to the three spine joints, so the legs do not move.
//   head              head pitch in the chest frame, chin-down positive; flex 55, extend -50.
// Left and right use the same table, mirrored.
#pragma once

#include <array>
#include <string>

#include "meo/core/engine/pose_editor.hpp"
#include "meo/core/program/typed_program.hpp"
#include "meo/core/query/motion_query.hpp"

namespace meo {

struct RotationMeasure {
  double value = 0;  // degrees
  double limit = 0;  // degrees
  double distance() const { return value > limit ? value - limit : limit - value; }
};

// What the measures take from the loaded clip: each ankle's shin-to-foot angle (degrees) standing,
// the median over the frames its foot is planted (115 when it never is).
struct MeasureReference {
  std::array<double, 2> ankle_standing = {115.0, 115.0};  // left, right
};
MeasureReference measure_reference(const MotionAnalysis& loaded);

// `joint` is a canonical id (kLeftKnee, ...); `direction` kFlex / kExtend / kAbduct / kAdduct.
// `ref` is the loaded clip's (only the ankles use it).
RotationMeasure measure_rotation(const PoseEditor& pose, int joint, program::Direction direction,
                                 const MeasureReference& ref = {});

// Moves the measure `fraction` of the way to the limit. Returns the measure after the edit.
RotationMeasure apply_rotation(PoseEditor* pose, int joint, program::Direction direction, double fraction,
                               const MeasureReference& ref = {});

// slightly 0.25, normal 0.5, a_lot 0.85.
double rotation_fraction(program::Amount amount);

// The fraction for a rotation over a stretch of frames (a posture: "walk with the knees bent"): the
// measure moves at most 15 / 30 / 45 degrees (slightly / normal / a lot) toward the limit, or
// rotation_fraction's share of `distance` (degrees left to the limit) when that is less
// (docs/MEO_LANGUAGE.md, "The operators").
double stretch_rotation_fraction(program::Amount amount, double distance);

}  // namespace meo
