// The table of MEO concepts that WordNet maps unseen words onto (docs/NATURAL_LANGUAGE.md, "The
// language libraries"): each concept is the word the grammar reads, the WordNet lemmas whose
// senses stand for it, and its opposite (what an antonym of a seed reads as). The table is small
// and tested (tests/llm/notes_reader_test.cpp); the words that reach it come from WordNet.
#include "concepts.hpp"

namespace meo::llm::nlp {

const std::vector<Concept>& concepts() {
  static const std::vector<Concept> kConcepts = {
      // rotations
      {"bend", "bend flex fold crouch curl tuck crook contract", "straighten", Pos::kVerb},
      {"straighten", "straighten extend stiffen unfold open_up", "bend", Pos::kVerb},
      {"bent", "bent crooked hunched curled stooped bowed", "straight", Pos::kAdj},
      {"straight", "straight stiff rigid erect upright extended unbent", "bent", Pos::kAdj},
      {"hunch", "slump slouch hunch stoop double_over", "", Pos::kVerb},
      {"drop", "droop sag hang", "raise", Pos::kVerb},
      {"lean", "lean tilt tip incline slant list", "", Pos::kVerb},
      {"spread", "spread splay widen broaden", "", Pos::kVerb},
      {"arch", "arch", "", Pos::kVerb},
      // translations
      {"raise", "raise lift hoist elevate heighten boost hike heave uplift", "lower", Pos::kVerb},
      {"lower", "lower drop sink depress let_down dip", "raise", Pos::kVerb},
      {"higher", "high tall elevated lofty", "lower", Pos::kAdj},
      {"lower", "low short deep", "higher", Pos::kAdj},
      {"wider", "wide broad spread", "narrower", Pos::kAdj},
      {"further", "far distant extended", "closer", Pos::kAdj},
      {"closer", "near close", "further", Pos::kAdj},
      // speed
      {"faster", "fast quick rapid swift speedy brisk snappy hasty", "slower", Pos::kAdj},
      {"slower", "slow sluggish leisurely unhurried gradual languid", "faster", Pos::kAdj},
      {"speed up", "accelerate hasten hurry rush quicken", "slow down", Pos::kVerb},
      {"slow down", "decelerate slow_down delay linger dawdle drag prolong protract", "speed up", Pos::kVerb},
      {"pause", "pause halt freeze", "", Pos::kVerb},
      // actions (what a time phrase or an edit refers to: "on the thrusts", "when he scoops")
      {"punch", "thrust stab jab lunge poke", "", Pos::kNoun},
      {"punch", "thrust stab jab lunge poke", "", Pos::kVerb},
      {"squat", "scoop", "", Pos::kVerb},
      {"jump", "leap vault", "", Pos::kVerb},
      {"step", "step stride footstep", "", Pos::kNoun},
      // body words and props
      {"hand", "hand fist wrist finger palm thumb knuckle", "", Pos::kNoun},
      {"hand", "weapon sword bat racket club stick ball cup glass bottle tool implement container", "", Pos::kNoun},
      {"arm", "arm forearm", "", Pos::kNoun},
      {"foot", "foot toe heel sole ankle shoe boot", "", Pos::kNoun},
      {"leg", "leg thigh shin calf limb", "", Pos::kNoun},
      {"head", "head face chin jaw neck skull forehead nose eye mouth", "", Pos::kNoun},
      {"chest", "chest thorax breast torso trunk shoulder_blade rib_cage bosom", "", Pos::kNoun},
      {"hips", "hip pelvis buttocks waist belly abdomen stomach", "", Pos::kNoun},
  };
  return kConcepts;
}

}  // namespace meo::llm::nlp
