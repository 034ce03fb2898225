// The rotation MEO's notion of "how flexed is this joint", one definition per joint and direction,
// used both to make the edit and to check it (Fidelity-Auto). Every measure is an angle in degrees
// with an anatomical limit; do_rotate moves the measure a fraction of the way to the limit:
//   knees, elbows     bend between the two bones; flex limit 150 (knee) / 145 (elbow), extend 0.
//   hips, shoulders   flex / extend / abduct: the bone's elevation in the sagittal / frontal plane
//                     of the pelvis / chest frame (0 = hanging down; flex 170 / 110, extend -50 / -30,
//                     abduct 170 / 50 for shoulder / hip), moved in that plane (docs/ENGINE.md,
//                     "Anatomical planes"). Adduct, and a bone almost along the plane's normal: the
//                     angle between the bone and a limit direction (limit 0), moved by the shortest arc.
//   waist             trunk pitch in the pelvis frame, forward positive; flex 90, extend -30. Applied
//                     to the three spine joints, so the legs do not move.
//   head              head pitch in the chest frame, chin-down positive; flex 55, extend -50.
// Left and right use the same table, mirrored.
#pragma once

#include <string>

#include "meo/core/engine/pose_editor.hpp"
#include "meo/core/program/typed_program.hpp"

namespace meo {

struct RotationMeasure {
  double value = 0;  // degrees
  double limit = 0;  // degrees
  double distance() const { return value > limit ? value - limit : limit - value; }
};

// `joint` is a canonical id (kLeftKnee, ...); `direction` kFlex / kExtend / kAbduct / kAdduct.
RotationMeasure measure_rotation(const PoseEditor& pose, int joint, program::Direction direction);

// Moves the measure `fraction` of the way to the limit. Returns the measure after the edit.
RotationMeasure apply_rotation(PoseEditor* pose, int joint, program::Direction direction, double fraction);

// slightly 0.25, normal 0.5, a_lot 0.85.
double rotation_fraction(program::Amount amount);

// The fraction for a rotation over a stretch of frames (a posture: "walk with the knees bent"): the
// measure moves at most 15 / 30 / 45 degrees (slightly / normal / a lot) toward the limit, or
// rotation_fraction's share of `distance` (degrees left to the limit) when that is less
// (docs/MEO_LANGUAGE.md, "The operators").
double stretch_rotation_fraction(program::Amount amount, double distance);

}  // namespace meo
