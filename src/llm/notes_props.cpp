// Props and body words (docs/NATURAL_LANGUAGE.md, "The notes reader"): a held thing is the hand that
// holds it, a distance to the ground beside a body part is a height, a lean said without a direction
// leans forward, and a movement a note says is missing is asked for.
#include "notes_props.hpp"

#include <algorithm>

#include "notes_relations.hpp"
#include "notes_verbs.hpp"
#include "rule_words.hpp"

namespace meo::llm::detail {
namespace {

using Words = std::vector<std::string>;

bool limb_word(const std::string& x) {
  return is_one_of(x, {"hand", "hands", "arm", "arms", "fist", "fists", "wrist", "wrists", "elbow", "elbows", "side"});
}

bool determiner(const std::string& x) { return is_one_of(x, {"the", "a", "his", "her", "their", "your", "that"}); }

// "the ball", "the basketball" (not "the ball hand"): the hand that holds it. The grammar's own
// reading of the ball ("bounce the ball", "the ball hand") keeps the word before it.
void ball_as_hand(Words* w, std::vector<std::string>* said) {
  Words& x = *w;
  // "bounce the ball", "the ball bounces": the grammar reads the ball's own bounce.
  if (std::any_of(x.begin(), x.end(), [](const std::string& y) { return y.rfind("bounc", 0) == 0; })) return;
  // "the ball in the left hand": the note names the hand itself.
  if (std::any_of(x.begin(), x.end(), [](const std::string& y) { return limb_word(y); })) return;
  for (size_t i = 1; i < x.size(); ++i) {
    if (!is_one_of(x[i], {"ball", "basketball", "football", "soccerball"}) || !determiner(x[i - 1])) continue;
    if (i + 1 < x.size() && limb_word(x[i + 1])) continue;
    if (said) said->push_back("read \"" + x[i - 1] + " " + x[i] + "\" as the hand that holds it");
    x[i] = "hand";
  }
}

// "closer to the ground", "nearer the floor": lower, when the note names what goes lower.
void ground_distance(Words* w, std::vector<std::string>* said) {
  Words& x = *w;
  const bool part = std::any_of(x.begin(), x.end(), [](const std::string& y) {
    return limb_word(y) || is_one_of(y, {"foot", "feet", "knee", "knees", "hips", "head", "body", "leg", "legs"});
  });
  if (!part) return;
  for (size_t i = 0; i + 2 < x.size(); ++i) {
    if (!is_one_of(x[i], {"closer", "nearer"})) continue;
    size_t k = i + 1;
    if (x[k] == "to") ++k;
    if (k < x.size() && x[k] == "the") ++k;
    if (k >= x.size() || !is_one_of(x[k], {"ground", "floor"})) continue;
    if (said) said->push_back("read \"" + x[i] + " to the " + x[k] + "\" as \"lower\"");
    x[i] = "lower";
    x.erase(x.begin() + static_cast<long>(i + 1), x.begin() + static_cast<long>(k + 1));
  }
}

// "the dash has no lean", "his walk has no bounce", "there is no lean": the missing movement, asked
// for ("lean more"); the subject was the motion, which the edit is on anyway.
void missing_movement(Words* w, std::vector<std::string>* said) {
  Words& x = *w;
  for (size_t i = 1; i + 1 < x.size(); ++i) {
    if (x[i] != "no" || !is_one_of(x[i - 1], {"has", "have", "had", "with", "theres", "is", "shows"})) continue;
    if (!is_one_of(x[i + 1], {"lean", "bounce", "arch", "spring", "swing"})) continue;
    size_t from = i - 1;
    while (from > 0 && !is_one_of(x[from - 1], {",", "and", "but"})) --from;
    const std::string y = x[i + 1];
    if (said) said->push_back("read \"no " + y + "\" as \"" + y + " more\"");
    x.erase(x.begin() + static_cast<long>(from), x.begin() + static_cast<long>(i + 2));
    x.insert(x.begin() + static_cast<long>(from), {y, "more"});
  }
}

// "lean more", "more lean": with no direction in the note, a lean goes forward.
void lean_forward(Words* w, std::vector<std::string>* said) {
  Words& x = *w;
  static const std::initializer_list<const char*> kWhere = {
      "forward", "forwards", "back", "backward", "backwards", "left", "right",    "in",      "into", "over",
      "away",    "out",      "to",   "towards",  "toward",    "side", "sideways", "against", "on",   "onto"};
  const auto lean = std::find(x.begin(), x.end(), "lean");
  if (lean == x.end()) return;
  for (const std::string& y : x)
    if (is_one_of(y, kWhere)) return;
  if (said) said->push_back("read \"lean\" as \"lean forward\" (no direction said)");
  x.insert(lean + 1, "forward");
}

// "the sword never gets above his head", "the hand doesn't reach the head": at its highest the part
// stays short of the target, so it goes higher there ("the hand higher when the hand is highest").
void short_reach(Words* w, std::vector<std::string>* said) {
  Words& x = *w;
  for (size_t i = 1; i + 2 < x.size(); ++i) {
    if (!is_one_of(x[i], {"never", "doesnt", "dont", "cant", "not", "wont"})) continue;
    if (!is_one_of(x[i + 1], {"gets", "get", "goes", "go", "reaches", "reach", "comes", "come", "rises", "rise"}))
      continue;
    // "doesn't reach the head" (or "high") names a target; "is not reach enough" a degree: too little
    // reach, which the negation stage reads as more of the movement's own way.
    const bool target = determiner(x[i + 2]) || !find_parts({x[i + 2]}).empty() || is_one_of(x[i + 2], {"high", "up"});
    const bool past = is_one_of(x[i + 2], {"above", "over", "past"}) || (x[i + 1].rfind("reach", 0) == 0 && target);
    if (!past) continue;
    Words subject(x.begin(), x.begin() + static_cast<long>(i));
    if (subject.empty() || !determiner(subject[0])) return;
    Words out = subject;
    out.push_back("higher");
    out.push_back("when");
    out.insert(out.end(), subject.begin(), subject.end());
    out.push_back("is");
    out.push_back("highest");
    if (said) said->push_back("read \"" + x[i] + " " + x[i + 1] + " " + x[i + 2] + "\" as higher at its highest");
    x = out;
    return;
  }
}

// "stretch the legs", "stretch up": the stretch of a joint is its straightening, of the body
// standing taller; "stretch the arms out" keeps its direction, "stretch it out" is a duration.
void stretch(Words* w, std::vector<std::string>* said) {
  Words& x = *w;
  for (size_t i = 0; i + 1 < x.size(); ++i) {
    if (!is_one_of(x[i], {"stretch", "stretches"})) continue;
    // "stretch up more with that hand": a stretch up done with a hand or an arm is its reach.
    if (x[i + 1] == "up" && std::any_of(x.begin() + static_cast<long>(i + 2), x.end(), [](const std::string& y) {
          return is_one_of(y, {"hand", "hands", "arm", "arms", "fingers", "fingertips"});
        })) {
      if (said) said->push_back("read \"stretch up\" with the hand as \"reach up\"");
      x[i] = "reach";
      continue;
    }
    if (x[i + 1] == "up" || (x[i + 1] == "tall" || x[i + 1] == "taller")) {
      if (said) said->push_back("read \"stretch " + x[i + 1] + "\" as \"stand taller\"");
      x[i] = "stand";
      x[i + 1] = "taller";
      if (i + 2 < x.size() && is_one_of(x[i + 2], {"tall", "taller"})) x.erase(x.begin() + static_cast<long>(i + 2));
      continue;
    }
    size_t k = i + 1;
    if (determiner(x[k]) && k + 1 < x.size()) ++k;
    const auto joint_word = [](const std::string& y) {
      return is_one_of(y, {"leg", "legs", "knee", "knees", "elbow", "elbows", "arm", "arms", "back", "spine"});
    };
    // "the jab arm", "the punching arm", "the kicking leg": the limb named by its action, whose own
    // way is out, so "out" there is how far it reaches, not a new direction.
    const bool by_action = k + 1 < x.size() && joint_word(x[k + 1]) &&
                           (action_of(x[k]) == Action::kPunch || action_of(x[k]) == Action::kKick ||
                            is_one_of(x[k], {"punching", "kicking", "jab", "jabbing", "striking"}));
    if (k + 1 < x.size() && joint_word(x[k + 1]) && !joint_word(x[k])) ++k;
    const bool joint = joint_word(x[k]);
    const bool direction = std::any_of(x.begin() + static_cast<long>(k), x.end(), [](const std::string& y) {
      return is_one_of(y,
                       {"out", "up", "down", "forward", "back", "outward", "apart", "wide", "wider", "over", "above"});
    });
    const bool only_out = std::none_of(x.begin() + static_cast<long>(k), x.end(), [](const std::string& y) {
      return is_one_of(y, {"up", "down", "forward", "back", "outward", "apart", "wide", "wider", "over", "above"});
    });
    if (!joint || (direction && x[k] != "back" && !(by_action && only_out))) continue;
    if (said) said->push_back("read \"" + x[i] + "\" as \"straighten\"");
    x[i] = "straighten";
  }
}

}  // namespace

Words read_props(const Words& words, std::vector<std::string>* said) {
  // The limbs said by what they do and the verbs first (notes_verbs.cpp), then places at the body
  // (notes_relations.cpp): the readings below see the grammar's words for them.
  Words out = read_relations(read_verbs(words, said), said);
  short_reach(&out, said);
  stretch(&out, said);
  ball_as_hand(&out, said);
  ground_distance(&out, said);
  missing_movement(&out, said);
  lean_forward(&out, said);
  return out;
}

}  // namespace meo::llm::detail
