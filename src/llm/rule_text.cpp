// The word tests the reader's stages share (rule_text.hpp; docs/NATURAL_LANGUAGE.md, "How an instruction
// is read"): is a word a verb, does a clause say a change, which part a joint name is.
#include "rule_text.hpp"

#include <algorithm>

namespace meo::llm::detail {

Translation not_understood(const std::string& what) {
  Translation t;
  t.kind = Translation::Kind::kNotUnderstood;
  t.message = what;
  return t;
}

bool is_any(const std::string& x, std::initializer_list<const char*> words) {
  for (const char* c : words) {
    if (x == c) return true;
  }
  return false;
}

// Words that say what to do (a verb, a direction or a speed); a clause without one is elliptic.
bool has_predicate(const Words& w) {
  static const std::initializer_list<const char*> kPredicate = {
      "higher", "lower",   "up",      "down",   "forward",    "forwards", "back",    "backward", "backwards",
      "out",    "outward", "in",      "inward", "further",    "farther",  "wider",   "sideways", "across",
      "raise",  "lift",    "drop",    "bend",   "straighten", "lean",     "look",    "put",      "keep",
      "hold",   "move",    "bring",   "push",   "pull",       "spread",   "tuck",    "swing",    "reach",
      "extend", "open",    "cross",   "clap",   "catch",      "touch",    "guard",   "cover",    "squat",
      "crouch", "stand",   "freeze",  "pause",  "stop",       "slower",   "faster",  "slow",     "fast",
      "speed",  "plant",   "high",    "low",    "nod",        "bow",      "arch",    "straight", "bent",
      "flex",   "rest",    "place",   "apart",  "together",   "on",       "behind",  "above",    "below",
      "under",  "away",    "towards", "toward", "beside",     "over",     "against", "onto",     "wave",
      "jump",   "hop",     "leap",    "kick",   "punch"};
  return std::any_of(w.begin(), w.end(), [](const std::string& x) { return is_any(x, kPredicate); });
}

// Verbs that start a clause of their own ("raise the hand and bend the knee").
bool is_verb(const std::string& x) {
  return is_any(x, {"raise",  "lift",  "drop",  "lower", "bend",  "straighten", "lean",  "look",   "put",   "keep",
                    "hold",   "move",  "bring", "push",  "pull",  "spread",     "tuck",  "swing",  "reach", "extend",
                    "open",   "cross", "clap",  "touch", "guard", "cover",      "squat", "crouch", "stand", "freeze",
                    "pause",  "stop",  "slow",  "speed", "walk",  "jump",       "hop",   "leap",   "kick",  "punch",
                    "finish", "end",   "point", "tilt",  "nod",   "bow",        "play",  "make",   "have",  "get",
                    "duck",   "sink",  "dip",   "curl",  "tip",   "plant",      "pin"});
}

// The verb of an -ing form ("raising" -> "raise", "dropping" -> "drop"), "" when it is none.
std::string ing_stem(const std::string& x) {
  if (x.size() < 5 || x.compare(x.size() - 3, 3, "ing") != 0) return "";
  const std::string base = x.substr(0, x.size() - 3);
  for (const std::string& v : {base, base + "e", base.substr(0, base.size() - 1)}) {
    if (is_verb(v)) return v;
  }
  return "";
}

// Words that say which way; "wave with the other hand too" has none and borrows the first hand's.
bool has_direction(const Words& w) {
  return has_any(
      w, {"higher", "lower",  "up",      "down",    "forward", "forwards", "back",   "backward", "out",  "outward",
          "in",     "inward", "further", "farther", "wider",   "sideways", "across", "raise",    "lift", "drop"});
}

PartRef part_of_joint(const std::string& joint) {
  PartRef p;
  p.side = joint.rfind("left_", 0) == 0 ? Side::kLeft : joint.rfind("right_", 0) == 0 ? Side::kRight : Side::kUnknown;
  const std::string base = joint.substr(joint.find('_') == std::string::npos ? 0 : joint.find('_') + 1);
  static const std::pair<const char*, Part> kBase[] = {
      {"hand", Part::kHand},   {"foot", Part::kFoot},         {"knee", Part::kKnee},
      {"elbow", Part::kElbow}, {"shoulder", Part::kShoulder}, {"hip", Part::kHip},
      {"head", Part::kHead},   {"chest", Part::kChest},       {"waist", Part::kWaist}};
  for (const auto& [name, part] : kBase) {
    if (base == name) p.part = part;
  }
  p.word = p.part == Part::kShoulder ? "arm" : p.part == Part::kHip ? "leg" : base;
  return p;
}

bool leg_part(Part p) { return p == Part::kFoot || p == Part::kKnee || p == Part::kHip; }
bool arm_part(Part p) { return p == Part::kHand || p == Part::kElbow || p == Part::kShoulder; }

}  // namespace meo::llm::detail
