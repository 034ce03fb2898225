// Amounts, actions and sides (rule_words.hpp; docs/NATURAL_LANGUAGE.md, "How an instruction is read"): the
// intensity words, the action a word names, the side the context says performs it, and joint names by side.
#include <algorithm>

#include "rule_words.hpp"

namespace meo::llm::detail {

std::string amount_of(const std::vector<std::string>& w) {
  if (has_phrase(w, "a bit") || has_phrase(w, "a little") ||
      has_any(w, {"slightly", "somewhat", "little", "bit", "tad", "small", "tiny", "subtly", "gently", "lightly"})) {
    return "slightly";
  }
  if (has_phrase(w, "a lot") ||
      has_any(w, {"much", "way", "really", "very", "lots", "even", "far", "extremely", "hard", "harder", "more", "big",
                  "huge", "fully", "completely"}) ||
      has_phrase(w, "all the way")) {
    return "a_lot";
  }
  return "normal";
}

Action action_of(const std::string& x) {
  if (x == "kick" || x == "kicks" || x == "kicking" || x == "kicked") return Action::kKick;
  if (x == "punch" || x == "punches" || x == "punching" || x == "swing" || x == "swings" || x == "strike" ||
      x == "strikes" || x == "jab" || x == "hit" || x == "throw" || x == "slash" || x == "slashes" || x == "slashing" ||
      x == "shot" || x == "shoot" || x == "shoots" || x == "shooting" || x == "throws" || x == "jabs") {
    return Action::kPunch;
  }
  if (x == "jump" || x == "jumps" || x == "jumping" || x == "hop" || x == "hops" || x == "hopping" || x == "leap" ||
      x == "leaps" || x == "jumped" || x == "hopped") {
    return Action::kJump;
  }
  if (x == "land" || x == "lands" || x == "landing") return Action::kLand;
  if (x == "step" || x == "steps" || x == "stepping") return Action::kStep;
  if (x == "squat" || x == "squats" || x == "crouch" || x == "duck") return Action::kSquat;
  if (x == "wave" || x == "waves" || x == "waving") return Action::kWave;
  return Action::kNone;
}

Action first_action(const std::vector<std::string>& w, size_t from, size_t to) {
  for (size_t i = from; i < w.size() && i < to; ++i) {
    const Action a = action_of(w[i]);
    // "throws a high kick": a light verb whose object names an action is that action.
    const bool light = is_one_of(w[i], {"throw", "throws", "throwing", "threw"}) && i + 1 < w.size() &&
                       first_action(w, i + 1, std::min(to, i + 5)) != Action::kNone;
    if (a != Action::kNone && !light) return a;
  }
  return Action::kNone;
}

Side side_from_context(const std::string& context, Action action) {
  const auto w = tokenize(context);
  const bool legs = action == Action::kKick || action == Action::kStep || action == Action::kLand;
  for (size_t i = 0; i + 1 < w.size(); ++i) {
    if (w[i] != "left" && w[i] != "right") continue;
    const std::string& next = w[i + 1];
    const bool limb_leg = next == "leg" || next == "foot" || next == "kick" || next == "knee";
    const bool limb_arm = next == "hand" || next == "arm" || next == "fist" || next == "handed" || next == "punch" ||
                          next == "hook" || next == "jab";
    if ((legs && limb_leg) || (!legs && limb_arm)) {
      // "an arabesque on the right leg": the leg stood on; the other one does the movement.
      if (legs && support_side(w, i)) return w[i] == "left" ? Side::kRight : Side::kLeft;
      return w[i] == "left" ? Side::kLeft : Side::kRight;
    }
  }
  return Side::kUnknown;
}

bool context_names_both_sides(const std::string& context, Action action) {
  const auto w = tokenize(context);
  const bool legs = action == Action::kKick || action == Action::kStep || action == Action::kLand;
  // (each list is its own call: an initializer_list chosen by a conditional would outlive its array)
  const auto limb = [&](const std::string& x) {
    return legs ? is_one_of(x, {"legs", "feet"}) : is_one_of(x, {"hands", "arms", "fists"});
  };
  bool left = false, right = false, acts = false;
  for (size_t i = 0; i < w.size(); ++i) {
    if (w[i] == "both" && i + 1 < w.size() && limb(w[i + 1])) return true;
    left = left || w[i] == "left";
    right = right || w[i] == "right";
    acts = acts || action_of(w[i]) == action;
  }
  // Both sides said where the context names the action itself: each side does one of them.
  return left && right && acts;
}

bool plural_action_on_both_sides(const std::vector<std::string>& w, const std::string& context, Action action) {
  if (action == Action::kNone) return false;
  const bool plural = std::any_of(w.begin(), w.end(), [&](const std::string& x) {
    if (x.size() < 5 || x.back() != 's' || action_of(x) != action) return false;
    return action_of(x.substr(0, x.size() - 1)) == action || action_of(x.substr(0, x.size() - 2)) == action;
  });
  return plural && context_names_both_sides(context, action);
}

std::string joint_name(Part part, Side side) {
  const std::string s = side == Side::kLeft ? "left_" : "right_";
  switch (part) {
    case Part::kHand:
      return s + "hand";
    case Part::kFoot:
      return s + "foot";
    case Part::kKnee:
      return s + "knee";
    case Part::kElbow:
      return s + "elbow";
    case Part::kShoulder:
      return s + "shoulder";
    case Part::kHip:
      return s + "hip";
    case Part::kHead:
      return "head";
    case Part::kChest:
      return "chest";
    case Part::kWaist:
      return "waist";
    case Part::kGround:
      return "ground";
    case Part::kNone:
      return "";
  }
  return "";
}

Side other(Side s) {
  if (s == Side::kLeft) return Side::kRight;
  if (s == Side::kRight) return Side::kLeft;
  return s;
}

}  // namespace meo::llm::detail
