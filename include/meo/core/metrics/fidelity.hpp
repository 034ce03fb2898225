// Fidelity-Auto (docs/MEO_LANGUAGE.md, "Fidelity-Auto"): one binary test per MEO, on joint positions, that the change
// it asks for happened. The tests, with margins scaled to the body (s = height / 1.75 m):
//   rotate        at >= 80% of its frames the joint moved toward its limit by at least half the
//                 intended amount and 2 degrees (a joint already within 4 degrees of it passes)
//   translate     at >= 80% of its frames the joint moved along the direction by >= half the offset
//   relative      at >= 80% of the interval's frames the relation holds: above/below by 5 cm s,
//                 in front/behind by 5 cm s along the facing, contact within 15 cm s, next to within
//                 35 cm s on the joint's side, towards/away 5 cm s closer/further than before
//   fix_joint     at >= 90% of the interval's frames the joint is within 3 cm s of its pin (in place,
//                 ground), or within 15 cm s of the other joint
//   change_speed  (checked by the engine) fast: segment <= 0.8 x, slow: >= 1.25 x its source length;
//                 pause: the pose holds (every joint within 1 cm) for >= 80% of the pause
#pragma once

#include <string>

#include "meo/core/engine/operators.hpp"
#include "meo/core/query/motion_query.hpp"

namespace meo {

// `before` analyses the loaded motion, `after` the edited one (same frames, before any retiming).
void check_fidelity(const MotionAnalysis& before, const MotionAnalysis& after, OpOutcome* op);

// The frames a jump's check text starts with ("jump: take-off frame T, apex frame A, landing frame
// L, "), so the text can follow the frames when the report moves to the whole clip's numbering.
std::string jump_frames_text(const OpOutcome& op);

}  // namespace meo
