// Verbs and the limbs they name (docs/NATURAL_LANGUAGE.md, "The notes reader"): a limb said by
// what it does is the acting or the other limb, a movement named only as what the change replaces
// is left out, a gaze is the order "look" (read in notes_gaze.cpp), a hand points, and a pointed or
// flexed foot turns at the ankle.
#include "notes_verbs.hpp"

#include "nlp/concepts.hpp"
#include "nlp/nlp.hpp"
#include "notes_gaze.hpp"

namespace meo::llm::detail {
namespace {

using Words = std::vector<std::string>;

bool determiner(const std::string& x) { return is_one_of(x, {"the", "a", "his", "her", "their", "your", "that"}); }

// A limb whose side a note can pick: a hand or arm, a foot or leg, a knee, an elbow, a shoulder, a hip.
bool limb(const std::string& x) {
  const std::vector<PartRef> p = find_parts({x});
  return !p.empty() && (p[0].part == Part::kHand || p[0].part == Part::kFoot || p[0].part == Part::kKnee ||
                        p[0].part == Part::kElbow || p[0].part == Part::kShoulder || p[0].part == Part::kHip);
}

// The clause around word i: from after the last "," / "and" / "then" before it to the next one.
std::pair<size_t, size_t> clause_of(const Words& x, size_t i) {
  size_t a = i, b = i;
  while (a > 0 && !is_one_of(x[a - 1], {",", "and", "then"})) --a;
  while (b < x.size() && !is_one_of(x[b], {",", "and", "then"})) ++b;
  return {a, b};
}

// The -ing form of a verb's base form ("wave" -> "waving", "kick" -> "kicking").
std::string ing_form(const std::string& base) {
  if (base.size() > 2 && base.back() == 'e' && base[base.size() - 2] != 'e')
    return base.substr(0, base.size() - 1) + "ing";
  return base + "ing";
}

// A verb's base form from WordNet's morphy; "" when the word is no verb.
std::string verb_base(const std::string& x) {
  if (!find_parts({x}).empty() || determiner(x)) return "";
  const std::vector<std::string> b = nlp::base_forms(x, nlp::Pos::kVerb);
  return b.empty() ? "" : b[0];
}

// "the arm that's not waving", "the leg that isn't kicking", "the hand that waves", "the leg he
// stands on", "the hand he is not waving with": a limb said by what it does (or does not do) is the
// acting limb (or the other one), which the grammar reads as "the waving arm" / "the standing leg" /
// "the other arm" and resolves from the context and the motion.
bool limb_by_clause(Words* w, size_t i, std::vector<std::string>* said) {
  Words& x = *w;
  if (i + 2 >= x.size() || !limb(x[i])) return false;
  const bool relative = is_one_of(x[i + 1], {"that", "thats", "which", "who", "whos"});
  const bool subject = is_one_of(x[i + 1], {"he", "she", "they", "you", "hes", "shes"});
  if (!relative && !subject) return false;
  size_t k = i + 2;
  bool negated = false;
  for (; k < x.size(); ++k) {
    if (is_one_of(x[k], {"not", "isnt", "doesnt", "dont", "arent", "never", "wasnt"})) {
      negated = true;
    } else if (!is_one_of(x[k], {"is", "s", "are", "does", "do", "was"})) {
      break;
    }
  }
  if (k >= x.size()) return false;
  const std::string base = verb_base(x[k]);
  if (base.empty() || base == "be" || base == "do") return false;
  // What the limb does ("waves", "is waving", "kicks"), not a state it is in ("that is bent").
  const std::string& v = x[k];
  const bool doing =
      v == base || v == base + "s" || v == base + "es" || (v.size() > 4 && v.compare(v.size() - 3, 3, "ing") == 0);
  if (!doing) return false;
  std::string side = "other";
  if (!negated) {
    // The verb's -ing form when the grammar reads it as a side ("kicking", "standing"), else "moving".
    const std::string ing = ing_form(base);
    const std::vector<PartRef> p = find_parts({"the", ing, x[i]});
    side = !p.empty() && (p[0].side == Side::kActing || p[0].side == Side::kOther) ? ing : "moving";
  }
  // "the leg he stands on", "the arm he waves with": the preposition ends the clause.
  if (subject && k + 1 < x.size() && is_one_of(x[k + 1], {"with", "on", "by"})) ++k;
  if (said)
    said->push_back("read \"the " + x[i] + " " + x[i + 1] + " ... " + x[k] + "\" as \"the " + side + " " + x[i] + "\"");
  const std::string part = x[i];
  x.erase(x.begin() + static_cast<long>(i), x.begin() + static_cast<long>(k + 1));
  Words in = {side, part};
  if (i == 0 || !determiner(x[i - 1])) in.insert(in.begin(), "the");
  x.insert(x.begin() + static_cast<long>(i), in.begin(), in.end());
  return true;
}

// "the non kicking leg" ("non-kicking" is two words): the limb that does not do it.
bool non_acting(Words* w, size_t i, std::vector<std::string>* said) {
  Words& x = *w;
  if (x[i] != "non" || i + 2 >= x.size() || !limb(x[i + 2]) || verb_base(x[i + 1]).empty()) return false;
  if (said) said->push_back("read \"non " + x[i + 1] + " " + x[i + 2] + "\" as \"the other " + x[i + 2] + "\"");
  x[i] = "other";
  x.erase(x.begin() + static_cast<long>(i + 1));
  return true;
}

// "squat instead of bending over", "rather than leaning, bend the knees": the movement after
// "instead of" / "rather than" is what the change replaces, not a change asked for.
bool replaced_movement(Words* w, size_t i, std::vector<std::string>* said) {
  Words& x = *w;
  const bool instead = x[i] == "instead" && i + 1 < x.size() && x[i + 1] == "of";
  const bool rather = x[i] == "rather" && i + 1 < x.size() && x[i + 1] == "than";
  if (!(instead || rather) || i + 2 >= x.size()) return false;
  const std::string& v = x[i + 2];
  // Or a part, when another part was said before: "bend the knees instead of only the back".
  size_t p = i + 2;
  while (p < x.size() && (is_one_of(x[p], {"only", "just"}) || determiner(x[p]))) ++p;
  bool part_before = false;
  for (size_t k = 0; k < i; ++k) part_before = part_before || !find_parts({x[k]}).empty();
  const bool part = p < x.size() && (!find_parts({x[p]}).empty() || x[p] == "back") && part_before;  // "the back"
  const bool ing = v.size() >= 5 && v.compare(v.size() - 3, 3, "ing") == 0 && !verb_base(v).empty();
  if (!ing && !part) return false;
  size_t e = i + 2;
  while (e < x.size() && x[e] != ",") ++e;
  if (e < x.size() && i == 0) ++e;  // "instead of bending, squat": the comma goes too
  std::string c;
  for (size_t k = i; k < e && x[k] != ","; ++k) c += (c.empty() ? "" : " ") + x[k];
  if (said) said->push_back("left out \"" + c + "\" (what the change replaces)");
  x.erase(x.begin() + static_cast<long>(i), x.begin() + static_cast<long>(e));
  return true;
}

// Whether word i stands where a verb does: a clause's first word, or after a subject, a modal, "to"
// or "please" ("at the lowest point", "the high point" are nouns).
bool verb_slot(const Words& x, size_t i) {
  if (i == 0 || is_one_of(x[i - 1], {",", "and", "then"})) return true;
  return is_one_of(x[i - 1], {"to", "please", "you", "he", "she", "they", "should", "must", "can", "could", "would",
                              "will", "just", "now", "also", "always", "dont", "lets"});
}

bool foot_word(const std::string& x) { return is_one_of(x, {"toe", "toes", "foot", "feet", "ankle", "ankles"}); }

bool point_word(const std::string& x) { return is_one_of(x, {"point", "points", "pointing", "pointed"}); }

// "point up", "point higher to the ceiling": WordNet's first sense of the verb is to indicate a
// direction, which a person does with the hand; with no part said, the hand moves that way.
// "point the toes" keeps its word for ankle_turn(); "point the hand up" is "move the hand up".
bool pointing(Words* w, size_t i, std::vector<std::string>* said) {
  Words& x = *w;
  if (!point_word(x[i]) || x[i] == "pointed" || i + 1 >= x.size() || is_one_of(x[i + 1], {"of", ","}) ||
      !verb_slot(x, i))
    return false;
  const auto [a, b] = clause_of(x, i);
  bool foot = false, hand = false;
  for (size_t k = a; k < b; ++k) {
    foot = foot || foot_word(x[k]);
    const std::vector<PartRef> p = find_parts({x[k]});
    hand = hand || (!p.empty() && p[0].part == Part::kHand) || is_one_of(x[k], {"finger", "fingers"});
  }
  if (foot) {
    // "point the toes": the toes of one foot (WordNet: a toe is one of the digits of the foot), so
    // the side is the foot's, not both.
    for (size_t k = a; k < b; ++k)
      if (x[k] == "toes" && (k == 0 || x[k - 1] != "both")) x[k] = "toe";
    return false;
  }
  if (said) said->push_back("read \"" + x[i] + "\" as " + (hand ? "\"move\"" : "\"move the hand\" (a hand points)"));
  x[i] = "move";
  if (!hand) x.insert(x.begin() + static_cast<long>(i + 1), {"the", "hand"});
  return true;
}

// "duck at the start, like a punch goes over his head", "as if he is tired, lean back": a clause led
// by "like" or "as if" / "as though" says what the movement should look like, not what to change;
// it is left out when the note says more than it.
bool simile(Words* w, size_t i, std::vector<std::string>* said) {
  Words& x = *w;
  if (!(i == 0 || x[i - 1] == ",") || i + 2 >= x.size()) return false;
  size_t e = i + 1;
  while (e < x.size() && x[e] != ",") ++e;
  // "like" leads a clause: a subject ("like he is presenting"), or a noun and its verb ("like a punch
  // goes over"); "like a lot more" is an amount.
  bool verb = false;
  for (size_t k = i + 2; k < e && k < i + 4; ++k)
    verb = verb || (x[k].size() > 3 && x[k].back() == 's' && !verb_base(x[k]).empty() && verb_base(x[k]) != x[k]);
  const bool subject = is_one_of(x[i + 1], {"he", "she", "they", "someone", "somebody", "you", "hes", "shes"});
  const bool like = x[i] == "like" && (subject || ((determiner(x[i + 1]) || x[i + 1] == "an") && verb));
  const bool as_if = x[i] == "as" && is_one_of(x[i + 1], {"if", "though"});
  if (!like && !as_if) return false;
  // The rest must be an order of its own: a body part or an action ("deeper, like he means it" is not).
  bool order = false;
  for (size_t k = 0; k < x.size(); ++k)
    if (k < i || k >= e) order = order || limb(x[k]) || !find_parts({x[k]}).empty() || action_of(x[k]) != Action::kNone;
  if (!order) return false;
  const size_t from = i > 0 ? i - 1 : i;                 // the comma before it goes with it
  const size_t to = i == 0 && e < x.size() ? e + 1 : e;  // or the comma after it, when it leads
  if (from == 0 && to >= x.size()) return false;         // the whole note: nothing else is said
  std::string c;
  for (size_t k = i; k < e; ++k) c += (c.empty() ? "" : " ") + x[k];
  if (said) said->push_back("left out \"" + c + "\" (it says what the movement looks like)");
  x.erase(x.begin() + static_cast<long>(from), x.begin() + static_cast<long>(to));
  return true;
}

// "tilt the head forward", "lean the head back", "tip the chin forward": a lean of the head is its
// rotation (WordNet: the verb's concept is "lean"), forward down and back up, which the grammar reads
// as "tilt the head down" / "tilt the head back"; the head itself does not move like a hand.
bool head_tilt(Words* w, size_t i, std::vector<std::string>* said) {
  Words& x = *w;
  if (i + 3 >= x.size() || !is_one_of(x[i + 2], {"head", "chin", "neck"}) || !determiner(x[i + 1])) return false;
  const bool lean = is_one_of(x[i], {"lean", "tilt", "tip"}) || nlp::meaning_of(x[i]).reads == "lean";
  if (!lean || !is_one_of(x[i + 3], {"forward", "forwards", "back", "backward", "backwards"})) return false;
  const bool forward = x[i + 3].rfind("forward", 0) == 0;
  if (said) said->push_back("read \"" + x[i] + " the " + x[i + 2] + " " + x[i + 3] + "\" as the head's tilt");
  x[i] = "tilt";
  x[i + 2] = "head";
  x[i + 3] = forward ? "down" : "back";
  return true;
}

// "push off harder", "spring off the floor stronger": the takeoff (a verb with "off", the floor
// after it or not) said with its force is more of the jump it starts, so the body higher.
bool harder_takeoff(Words* w, size_t i, std::vector<std::string>* said) {
  Words& x = *w;
  if (i + 2 >= x.size() || x[i + 1] != "off" ||
      !is_one_of(x[i], {"push", "pushes", "take", "takes", "spring", "springs", "drive", "drives", "kick"}))
    return false;
  size_t k = i + 2;
  if (k + 1 < x.size() && determiner(x[k]) && is_one_of(x[k + 1], {"floor", "ground"})) k += 2;
  if (k >= x.size() || !is_one_of(x[k], {"harder", "stronger", "more", "strongly"})) return false;
  if (said)
    said->push_back("read \"" + x[i] + " off " + x[k] +
                    "\" as \"jump higher\" (the takeoff's force is the jump's height)");
  x.erase(x.begin() + static_cast<long>(i), x.begin() + static_cast<long>(k + 1));
  x.insert(x.begin() + static_cast<long>(i), {"jump", "higher"});
  return true;
}

}  // namespace

// "jump higher and farther", "kick higher and further out": two places joined by "and" after one
// action's verb are both asked of that action; the verb is said again before the second, so each
// is a change of its own ("jump higher and jump farther").
bool shared_verb(Words* w, size_t i, std::vector<std::string>* said) {
  Words& x = *w;
  static const std::initializer_list<const char*> kPlaces = {"higher", "lower",   "farther", "further", "wider",
                                                             "deeper", "forward", "up",      "down",    "out"};
  if (i < 2 || i + 1 >= x.size() || x[i] != "and" || !is_one_of(x[i - 1], kPlaces) || !is_one_of(x[i + 1], kPlaces))
    return false;
  if (x[i - 1] == x[i + 1] || action_of(x[i - 2]) == Action::kNone) return false;
  if (said)
    said->push_back("read \"" + x[i - 2] + " " + x[i - 1] + " and " + x[i + 1] + "\" as two changes of the " +
                    x[i - 2]);
  x.insert(x.begin() + static_cast<long>(i + 1), x[i - 2]);
  return true;
}

// "a bigger step with the front foot", "kick higher with the lead leg": the limb said after an
// action, by its place in the action and not by its side, is the limb that does the action, which
// the action already picks (from the context, else the motion); the phrase is left out.
bool action_limb_phrase(Words* w, size_t i, std::vector<std::string>* said) {
  Words& x = *w;
  if (x[i] != "with" || i == 0 || i + 2 >= x.size()) return false;
  Action a = Action::kNone;
  for (size_t k = i; k > 0 && k + 3 > i && a == Action::kNone; --k) a = action_of(x[k - 1]);
  if (a == Action::kNone || a == Action::kJump || a == Action::kSquat) return false;
  size_t k = i + 1;
  if (is_one_of(x[k], {"the", "his", "her", "your", "their"})) ++k;
  if (k + 1 >= x.size() ||
      !is_one_of(x[k], {"front", "lead", "leading", "stepping", "kicking", "punching", "striking"}))
    return false;
  const bool legs = a == Action::kKick || a == Action::kStep || a == Action::kLand;
  const bool limb = legs ? is_one_of(x[k + 1], {"foot", "leg"}) : is_one_of(x[k + 1], {"hand", "arm", "fist"});
  if (!limb) return false;
  if (said) said->push_back("read \"with the " + x[k] + " " + x[k + 1] + "\" as the limb that does the action");
  x.erase(x.begin() + static_cast<long>(i), x.begin() + static_cast<long>(k + 2));
  return true;
}

Words read_verbs(const Words& words, std::vector<std::string>* said) {
  Words x = words;
  for (size_t i = 0; i < x.size(); ++i) {
    if (simile(&x, i, said)) {
      i = static_cast<size_t>(-1);  // read again from the start
      continue;
    }
  }
  for (size_t i = 0; i < x.size(); ++i) {
    gaze_verb(&x, i, said);
    head_tilt(&x, i, said);
    if (limb_by_clause(&x, i, said) || non_acting(&x, i, said)) continue;
    if (replaced_movement(&x, i, said)) {
      --i;
      continue;
    }
    pointing(&x, i, said);
    harder_takeoff(&x, i, said);
    shared_verb(&x, i, said);
    if (i < x.size()) action_limb_phrase(&x, i, said);
  }
  return x;
}

const char* ankle_turn(const Words& m, const std::vector<PartRef>& parts) {
  bool toes_or_ankle = false, foot = false;
  for (const PartRef& p : parts) {
    if (p.part != Part::kFoot) continue;
    foot = foot || foot_word(p.word);
    toes_or_ankle = toes_or_ankle || is_one_of(p.word, {"toe", "toes", "ankle", "ankles"});
  }
  if (!foot) return nullptr;
  // "point the toe down": a direction said is where the foot goes, which the grammar reads.
  if (has_any(m, {"up", "down", "forward", "back", "out", "in", "higher", "lower", "outward", "inward", "sideways",
                  "towards", "toward"}) &&
      !has_any(m, {"flex", "flexed"}))
    return nullptr;
  // A pointed foot is the ankle extended (plantar flexion, docs/MEO_LANGUAGE.md: an ankle "extend"):
  // "point the toes", "toes pointed", "pointed feet"; "the highest point" is no pointing.
  for (size_t i = 0; i < m.size(); ++i) {
    if (!point_word(m[i])) continue;
    const size_t k = i + 1 < m.size() && determiner(m[i + 1]) ? i + 2 : i + 1;
    if ((k < m.size() && foot_word(m[k])) || (i > 0 && foot_word(m[i - 1]))) return "extend";
    // "the kicking foot should point more", "his foot must be more pointed": the foot is the
    // subject, and only a modal, a copula or a degree stands between it and the pointing.
    for (size_t j = i; j > 0; --j) {
      if (foot_word(m[j - 1])) return "extend";
      if (!is_one_of(m[j - 1], {"should", "must", "needs", "need", "to", "be", "is", "are", "more", "could", "has",
                                "have", "got", "a", "bit", "lot", "much", "really", "way"}))
        break;
    }
  }
  if (!toes_or_ankle) return nullptr;
  // "flex the ankles": the foot turns up (an ankle "flex"); "extend the ankle" points it.
  if (has_any(m, {"flex", "flexed"})) return "flex";
  if (has_any(m, {"extend", "extended"})) return "extend";
  return nullptr;
}

}  // namespace meo::llm::detail
