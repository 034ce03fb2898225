// The motion's own extremes for the notes reader (docs/NATURAL_LANGUAGE.md, "Phases of the motion"):
// where a joint already goes furthest one way, read from the clip instead of the context's words.
// Private to src/llm.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "meo/core/program/program.hpp"
#include "meo/core/query/motion_query.hpp"
#include "meo/core/session/translator.hpp"

namespace meo::llm::detail {

// A joint's one distinct excursion toward a moment: its frame and how far it goes there (metres,
// the joint's range over the clip).
struct MotionExtreme {
  std::string joint;   // MEO name: "waist", "left_hand", ...
  std::string moment;  // "highest", "lowest" or "furthest_from_body"
  int frame = 0;
  double travel = 0;
  double from_start = 0;  // how far past the clip's first frame (metres): the way the motion goes
};

// Whether the note as said asks for a degree of what the motion does: "more", "less", "too",
// "enough", "extra", "barely", "hardly", "full", "fully" or a comparative ("lower", "wider"). A fix the describe stage
// made of a problem
// ("the foot drags": the foot higher) is no deepening of the motion's extreme.
bool asks_degree(const std::vector<std::string>& said);

// `joint`'s extreme toward `moment` when it is one distinct excursion of the motion: a range far
// enough (a hand or foot 0.2 m, the head 0.15 m, the waist 0.1 m, scaled to the body), reached at most
// twice (a walk's repeated steps are no one extreme), not where the clip starts (a clip that starts
// high has no top to deepen), in a clip of at most 8 s. std::nullopt otherwise.
std::optional<MotionExtreme> distinct_extreme(const MotionAnalysis& an, const std::string& joint,
                                              const std::string& moment);

// Where an op of how far the motion goes acts, when the motion has it: a translation up at the
// joint's highest, down at its lowest, forward or out at its furthest from the body; a rotation at
// the extreme of the limb it moves (a shoulder raising the hand: the hand's highest; a hip raising
// the foot: the foot's highest; knees bending: the waist's lowest; the waist bending: the head's
// lowest; an elbow straightening: the hand's furthest reach; an ankle pointing: the foot's highest).
// `less`: the note asks for less of what the motion does, so the op's opposite direction decides.
std::optional<MotionExtreme> extreme_of_op(const MotionAnalysis& an, const program::Op& op, bool less);

// The clip's own top or bottom, with no context to say what the motion is: the bottom is the head's
// lowest when the head drops far more than the waist (a bow), else the waist's lowest (a squat, a
// landing), else a hand's (a scoop); the top is the waist's highest when both feet are off the ground
// there (a jump, a leap), else the hand or foot that rises furthest. std::nullopt for a motion with none (a walk).
std::optional<MotionExtreme> clip_extreme(const MotionAnalysis& an, bool top);

// The clip's distinct extremes and its top and bottom, as prompt comment lines for the LLM
// translator (the same phases the rule translator places edits at), or a line saying it has none.
std::string clip_phase_notes(const Motion& motion, double body_height);

// "going down", "coming back up": the way down or up, rewritten as "the way down" / "the way up".
void spell_the_way(std::vector<std::string>* words);

// "deeper", "go higher", "a bit lower pls" with no part, a first note the reader refused: the clip's
// own bottom (or top) deepened, read as the grammar's words for it ("lower the hips", "bend
// further at the waist", "the right hand higher"), with that reading in the assumptions.
std::optional<Translation> read_bare_degree(const TranslationRequest& req);

}  // namespace meo::llm::detail
