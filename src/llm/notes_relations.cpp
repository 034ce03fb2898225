// A hand or foot placed at a body part (docs/NATURAL_LANGUAGE.md, "The notes reader"): any
// preposition of place between a moving limb and a body part says where the limb goes, which the
// grammar reads as its relation words ("to the ear": contact with the head).
#include "notes_relations.hpp"

#include <algorithm>

#include "nlp/concepts.hpp"
#include "nlp/nlp.hpp"
#include "notes_gaze.hpp"
#include "rule_words.hpp"

namespace meo::llm::detail {
namespace {

using Words = std::vector<std::string>;

bool determiner(const std::string& x) { return is_one_of(x, {"the", "a", "an", "his", "her", "their", "your", "its"}); }

// A part of the body a limb can be placed at (not the ground: "at the ground" is where one looks).
bool body_part(const std::string& x) {
  const std::vector<PartRef> p = find_parts({x});
  return !p.empty() && p[0].part != Part::kGround;
}

// A hand or a foot, the limbs the grammar moves to a place.
bool mover(const std::string& x) {
  const std::vector<PartRef> p = find_parts({x});
  return !p.empty() && (p[0].part == Part::kHand || p[0].part == Part::kFoot);
}

std::pair<size_t, size_t> clause_of(const Words& x, size_t i) {
  size_t a = i, b = i;
  while (a > 0 && !is_one_of(x[a - 1], {",", "and", "then"})) --a;
  while (b < x.size() && !is_one_of(x[b], {",", "and", "then"})) ++b;
  return {a, b};
}

// Where on the body a worn thing is, from WordNet: a kind of it named "<part>_<thing>" among the
// hyponyms of its first sense ("pocket" -> "hip_pocket": at the hip); "" when none is.
std::string worn_at(const std::string& thing) {
  if (thing.size() < 4 || !nlp::wordnet_ready()) return "";
  const std::vector<std::string> base = nlp::base_forms(thing, nlp::Pos::kNoun);  // "pockets" -> "pocket"
  if (base.empty()) return "";
  for (const nlp::Synset& s : nlp::synsets(base[0], nlp::Pos::kNoun, 1)) {
    for (const auto& p : s.pointers) {
      if (p.symbol != "~") continue;
      for (const std::string& l : nlp::synset_at(p.pos, p.offset).words) {
        const size_t u = l.find('_');
        if (u == std::string::npos || l.substr(u + 1) != base[0]) continue;
        if (body_part(l.substr(0, u))) return l.substr(0, u);
      }
    }
  }
  return "";
}

// The index of the body part a preposition at i names ("at the ear", "round his mouth"); 0 when the
// words after it name none, or name a height ("at knee height") rather than the part.
size_t target_after(const Words& x, size_t i) {
  size_t k = i + 1;
  if (k < x.size() && determiner(x[k])) ++k;
  if (k < x.size() && is_one_of(x[k], {"left", "right", "other", "own"})) ++k;
  if (k >= x.size() || !body_part(x[k])) return 0;
  if (k + 1 < x.size() && is_one_of(x[k + 1], {"height", "level", "high", "line"})) return 0;
  return k;
}

// "at the side of the head", "on top of the head", "at the back of the head", "hands at the back":
// a region of a part is a place beside, over or behind it; "the back" with a determiner is the body's
// back, behind the waist (without one, "back" is a direction).
bool region_of(Words* w, size_t i, std::vector<std::string>* said) {
  Words& x = *w;
  if (!is_one_of(x[i], {"at", "on", "to", "by", "against", "onto"}) || i + 2 >= x.size()) return false;
  const auto [a, b] = clause_of(x, i);
  bool moves = false;
  for (size_t k = a; k < i; ++k) moves = moves || mover(x[k]);
  if (!moves) return false;
  size_t k = i + 1;
  if (determiner(x[k])) ++k;
  if (k >= x.size() || !is_one_of(x[k], {"side", "top", "back"})) return false;
  const bool of = k + 1 < x.size() && x[k + 1] == "of";
  const size_t t = of ? target_after(x, k + 1) : 0;
  if (of && t == 0) return false;
  if (!of && (x[k] != "back" || k == i + 1)) return false;  // "the back" needs its determiner
  const std::string target = of ? x[t] : "waist";
  const bool on = is_one_of(x[i], {"on", "against", "onto"});  // "on the side of the head": touching it
  const Words place = x[k] == "side" && !on ? Words{"next", "to"} : x[k] == "back" ? Words{"behind"} : Words{"on"};
  if (said)
    said->push_back("read \"" + x[i] + " the " + x[k] + (of ? " of the " + x[t] : "") + "\" as \"" + place[0] +
                    (place.size() > 1 ? " to" : "") + " the " + target + "\"");
  x.erase(x.begin() + static_cast<long>(i), x.begin() + static_cast<long>(of ? t + 1 : k + 1));
  Words in = place;
  in.push_back("the");
  in.push_back(target);
  x.insert(x.begin() + static_cast<long>(i), in.begin(), in.end());
  return true;
}

// "right hand at the ear", "cup the hands round his mouth", "the fist in the belly": a limb placed
// at a body part, said with a preposition the grammar does not read as a place, goes to it.
bool place_preposition(Words* w, size_t i, std::vector<std::string>* said) {
  Words& x = *w;
  if (!is_one_of(x[i], {"at", "around", "round", "in", "into", "inside"})) return false;
  size_t t = target_after(x, i);
  std::string worn;  // "in the pocket": where the pocket is worn
  if (t == 0 && i + 2 < x.size() && determiner(x[i + 1]) && !(worn = worn_at(x[i + 2])).empty()) t = i + 2;
  if (t == 0) return false;
  // "a bag in his left hand": what is in a hand is held there (held_in_hand()), not placed.
  const std::vector<PartRef> tp0 = find_parts({worn.empty() ? x[t] : worn});
  if (x[i] != "at" && !tp0.empty() && tp0[0].part == Part::kHand) return false;
  const auto [a, b] = clause_of(x, i);
  bool moves = false;
  for (size_t k = a; k < i; ++k) moves = moves || mover(x[k]);
  for (size_t k = a; k < b; ++k)  // "look at his hands", "stare at the feet": a gaze, not a place
    if (is_one_of(x[k], {"look", "looks", "looking", "stare", "stares", "staring", "gaze", "glance", "eyes"}))
      return false;
  if (!moves) return false;
  // "bend the leg at the knee", "straighten the arm at the elbow": where a limb bends, not a place.
  const Part tp = find_parts({x[t]}).empty() ? Part::kNone : find_parts({x[t]})[0].part;
  if (tp == Part::kKnee || tp == Part::kElbow || tp == Part::kShoulder) return false;
  for (size_t k = a; k < b; ++k)
    if (is_one_of(x[k], {"bend", "bent", "straighten", "straight", "flex", "extend", "fold", "lock", "rotate"}))
      return false;
  const std::string part = worn.empty() ? x[t] : worn;
  if (said)
    said->push_back("read \"" + x[i] + " the " + x[t] + "\" as \"to the " + part + "\"" +
                    (worn.empty() ? "" : " (WordNet: a kind of it is named after the " + worn + ")"));
  x[i] = "to";
  x[t] = part;
  return true;
}

// The relation words of the grammar (rule_emit.cpp) that a part follows.
bool relation_word(const std::string& x) {
  return is_one_of(x, {"to", "on", "onto", "against", "above", "over", "below", "under", "behind", "near", "by",
                       "towards", "toward", "beside", "touch", "touching"});
}

// "both hands to the face": "both" before a plural part only says its two sides, which the plural
// says too; dropped when the clause places the part, so that it is not read as "too".
bool both_placed(Words* w, size_t i, std::vector<std::string>* said) {
  Words& x = *w;
  if (x[i] != "both" || i + 1 >= x.size()) return false;
  const std::vector<PartRef> p = find_parts({x[i + 1]});
  if (p.empty() || !p[0].plural || !mover(x[i + 1])) return false;
  const auto [a, b] = clause_of(x, i);
  bool placed = false;
  for (size_t k = i + 2; k < b; ++k) placed = placed || (relation_word(x[k]) && target_after(x, k) != 0);
  if (!placed) return false;
  if (said) said->push_back("read \"both " + x[i + 1] + "\" as \"" + x[i + 1] + "\"");
  x.erase(x.begin() + static_cast<long>(i));
  return true;
}

// "a heavy bag in his left hand", "a coffee in his right hand" (a held thing, or the hand the props
// stage read it as): the note says which hand holds it, so it is that hand.
bool held_in_hand(Words* w, size_t i, std::vector<std::string>* said) {
  Words& x = *w;
  if (i + 4 >= x.size() || x[i + 1] != "in" || !determiner(x[i + 2]) || !is_one_of(x[i + 3], {"left", "right"}) ||
      !is_one_of(x[i + 4], {"hand", "arm", "fist"}))
    return false;
  const bool thing = x[i] == "hand" || (find_parts({x[i]}).empty() && !nlp::base_forms(x[i], nlp::Pos::kNoun).empty());
  if (!thing) return false;
  size_t from = i;  // back over its adjectives to its determiner: "a heavy bag"
  for (size_t k = i; k > 0 && i - k < 3; --k)
    if (determiner(x[k - 1])) {
      from = k - 1;
      break;
    }
  if (said)
    said->push_back("read \"" + x[i] + " in " + x[i + 2] + " " + x[i + 3] + " hand\" as that hand (it holds it)");
  x.erase(x.begin() + static_cast<long>(from), x.begin() + static_cast<long>(i + 2));
  return true;
}

// "she carries a cup of hot tea: the right hand stays in front": a thing held, read as "a hand",
// is in the one hand the note names with a side.
bool held_side(Words* w, size_t i, std::vector<std::string>* said) {
  Words& x = *w;
  if (x[i] != "hand" || i == 0 || x[i - 1] != "a") return false;
  std::string side;
  for (size_t k = 0; k + 1 < x.size(); ++k) {
    if (!is_one_of(x[k], {"left", "right"}) || !is_one_of(x[k + 1], {"hand", "arm", "fist"})) continue;
    if (!side.empty() && side != x[k]) return false;  // both sides named: no one hand holds it
    side = x[k];
  }
  if (side.empty()) return false;
  if (said) said->push_back("read the thing held as the " + side + " hand (the hand the note names)");
  x.insert(x.begin() + static_cast<long>(i), side);
  return true;
}

// Whether a noun's first sense has `kind` among its hypernyms ("artifact", "body_part").
bool first_sense_is(const std::string& x, const char* kind) {
  if (x.size() < 4 || !find_parts({x}).empty() || !nlp::wordnet_ready()) return false;
  const std::vector<std::string> base = nlp::base_forms(x, nlp::Pos::kNoun);
  if (base.empty()) return false;
  std::vector<nlp::Synset> s = nlp::synsets(base[0], nlp::Pos::kNoun, 1);
  for (int depth = 0; depth < 12 && !s.empty(); ++depth) {
    for (const std::string& l : s[0].words)
      if (l == kind) return true;
    const auto up = std::find_if(s[0].pointers.begin(), s[0].pointers.end(),
                                 [](const nlp::Synset::Pointer& p) { return p.symbol == "@"; });
    if (up == s[0].pointers.end()) return false;
    s = {nlp::synset_at(up->pos, up->offset)};
  }
  return false;
}

// "bring the phone to the ear", "hold the umbrella over the head": a made thing placed at a body
// part, in a clause that names no hand, is in the hand that carries it there.
bool placed_thing(Words* w, size_t i, std::vector<std::string>* said) {
  Words& x = *w;
  if (i == 0 || !determiner(x[i - 1]) || i + 1 >= x.size()) return false;
  size_t at = i + 1;
  if (x[at] == "up" || x[at] == "closer" || x[at] == "higher") ++at;
  if (at + 2 < x.size() && x[at] == "in" && x[at + 1] == "front" && x[at + 2] == "of") at += 2;
  if (at >= x.size() || !(relation_word(x[at]) || x[at] == "of") || target_after(x, at) == 0) return false;
  const auto [a, b] = clause_of(x, i);
  for (size_t k = a; k < b; ++k)
    if (mover(x[k])) return false;                      // the note names the hand (or foot) itself
  if (!first_sense_is(x[i], "artifact")) return false;  // a made thing
  if (said) said->push_back("read \"" + x[i - 1] + " " + x[i] + "\" as the hand that holds it (WordNet: a made thing)");
  x[i] = "hand";
  return true;
}

// The first hand or foot word of the clause before word i; "" when none.
std::string clause_mover(const Words& x, size_t i) {
  const auto [a, b] = clause_of(x, i);
  for (size_t k = a; k < i && k < b; ++k)
    if (mover(x[k])) return x[k];
  return "";
}

// After a relation word, "the right one" is the clause's limb on that side ("the left hand over the
// right one").
bool relation_object(Words* w, size_t i, std::vector<std::string>* said) {
  Words& x = *w;
  if (!relation_word(x[i]) || i + 1 >= x.size()) return false;
  size_t k = i + 1;
  if (determiner(x[k])) ++k;
  if (k + 1 >= x.size() || !is_one_of(x[k], {"left", "right", "other"}) || !is_one_of(x[k + 1], {"one", "ones"}))
    return false;
  const std::string m = clause_mover(x, i);
  if (m.empty()) return false;
  if (said) said->push_back("read \"" + x[k] + " one\" as \"" + x[k] + " " + m + "\"");
  x[k + 1] = m;
  return true;
}

// "he carries a bag in his left hand, drop that shoulder": "that" before a part without a side
// points back at the side said last.
bool that_side(Words* w, size_t i, std::vector<std::string>* said) {
  Words& x = *w;
  if (x[i] != "that" || i + 1 >= x.size() || find_parts({x[i + 1]}).empty()) return false;
  std::string side;
  for (size_t k = 0; k < i; ++k)
    if (is_one_of(x[k], {"left", "right"}) && k + 1 < x.size() && !find_parts({x[k + 1]}).empty()) side = x[k];
  if (side.empty()) return false;
  if (said)
    said->push_back("read \"that " + x[i + 1] + "\" as \"the " + side + " " + x[i + 1] + "\" (the side said before)");
  x[i] = side;
  x.insert(x.begin() + static_cast<long>(i), "the");
  return true;
}

// "wave it above the head", "kick it over his head": "it" before a place, after a verb that is an
// action, is the limb that does the action (a wave or a punch is a hand's, a kick or a step a foot's).
bool action_pronoun(Words* w, size_t i, std::vector<std::string>* said) {
  Words& x = *w;
  if (i == 0 || i + 2 >= x.size() || !is_one_of(x[i], {"it", "them"})) return false;
  const Action a = action_of(x[i - 1]);
  if (a == Action::kNone || a == Action::kJump || a == Action::kSquat) return false;
  const size_t at = x[i + 1] == "in" && x[i + 2] == "front" && i + 3 < x.size() ? i + 3 : i + 1;
  if (!(relation_word(x[at]) || at != i + 1) || target_after(x, at) == 0) return false;
  const bool hand = a == Action::kPunch || a == Action::kWave;
  const std::string limb = hand ? (x[i] == "them" ? "hands" : "hand") : (x[i] == "them" ? "feet" : "foot");
  if (said) said->push_back("read \"" + x[i] + "\" as \"the " + limb + "\" (the limb that does the " + x[i - 1] + ")");
  x[i] = limb;
  x.insert(x.begin() + static_cast<long>(i), "the");
  return true;
}

// "wave over your head", "punch above his head": a place said right after the action's verb, in a
// clause that names no limb before it, places the limb that does the action, as "wave it over".
bool action_place(Words* w, size_t i, std::vector<std::string>* said) {
  Words& x = *w;
  if (i == 0 || !is_one_of(x[i], {"over", "above", "below", "under", "behind"}) || target_after(x, i) == 0)
    return false;
  const Action a = action_of(x[i - 1]);
  if (a == Action::kNone || a == Action::kJump || a == Action::kSquat || a == Action::kLand) return false;
  for (size_t k = 0; k + 1 < i; ++k) {
    if (is_one_of(x[k], {",", "and", "then"})) continue;
    if (!find_parts({x[k]}).empty()) return false;
  }
  x.insert(x.begin() + static_cast<long>(i), "it");
  return action_pronoun(w, i, said);
}

// "fingertips to the sky", "reach for the ceiling": a limb or a reach sent to a place over a standing
// body goes up ("reach up", "fingertips up"); a gaze there is left to the gaze readings.
bool overhead_goal(Words* w, size_t i, std::vector<std::string>* said) {
  Words& x = *w;
  if (i == 0 || !is_one_of(x[i], {"to", "towards", "toward", "for"})) return false;
  size_t k = i + 1;
  if (k < x.size() && x[k] == "the") ++k;
  if (k >= x.size() || !overhead_place(x[k])) return false;
  size_t a = i;
  while (a > 0 && !is_one_of(x[a - 1], {",", ".", "and", "then", "but"})) --a;
  bool limb = false;
  for (size_t j = a; j < i; ++j) {
    if (gaze_word(x[j])) return false;
    limb = limb || !find_parts({x[j]}).empty() || is_one_of(x[j], {"reach", "reaches", "stretch", "fingertips"});
  }
  if (!limb) return false;
  if (said) said->push_back("read \"" + x[i] + " the " + x[k] + "\" as \"up\" (a place over the body)");
  x.erase(x.begin() + static_cast<long>(i), x.begin() + static_cast<long>(k + 1));
  x.insert(x.begin() + static_cast<long>(i), "up");
  return true;
}

// Whether a verb is a kind of touching in WordNet: "touch" among its first two senses or their
// hypernyms, two steps up ("hug" -> "squeeze" -> "press" -> "touch", "pat", "stroke").
bool touching_verb(const std::string& x) {
  const std::vector<std::string> base = nlp::base_forms(x, nlp::Pos::kVerb);
  return !base.empty() && nlp::reaches_hypernym(base[0], nlp::Pos::kVerb, "touch", 2, 3, 16);
}

// "hug the chest with both arms", "hide the face with the hands": a verb the grammar does not read,
// with the part it is done to and the hand that does it, puts the hand there: "touch".
bool touch_with(Words* w, size_t i, std::vector<std::string>* said) {
  Words& x = *w;
  if (x[i].size() < 3 || !find_parts({x[i]}).empty() || is_one_of(x[i], {"touch", "with", "the"})) return false;
  size_t k = i + 1;
  if (k < x.size() && determiner(x[k])) ++k;
  if (k + 1 >= x.size() || !body_part(x[k]) || x[k + 1] != "with") return false;
  bool hand = false;
  for (size_t j = k + 2; j < x.size() && j < k + 6; ++j) {
    const std::vector<PartRef> p = find_parts({x[j]});
    hand = hand || (!p.empty() && p[0].part == Part::kHand);
  }
  // A verb the grammar reads ("cover the face with the hands" is a guard) keeps its own reading.
  const std::vector<std::string>& g = grammar_words();
  if (!hand || std::find(g.begin(), g.end(), x[i]) != g.end() || nlp::base_forms(x[i], nlp::Pos::kVerb).empty())
    return false;
  // Done to a part with the hand, any verb puts the hand on it ("hide the face with the hands",
  // "clutch the chest with the right hand"); WordNet says whether it is a kind of touching.
  const bool touching = touching_verb(x[i]);
  if (said)
    said->push_back("read \"" + x[i] + "\" as \"touch\" (" +
                    (touching ? "WordNet: a kind of touching" : "done to the " + x[k] + " with the hand") + ")");
  x[i] = "touch";
  return true;
}

// "bring the fists back to the chest after each strike": a place is held over one interval, but
// "each" asks for every occurrence, which only a movement can take (docs/MEO_LANGUAGE.md, "Repeated
// moments"); with a direction said, the note asks that movement ("back"), so the place is left out.
bool every_time_direction(Words* w, size_t i, std::vector<std::string>* said) {
  Words& x = *w;
  if (!is_one_of(x[i], {"to", "towards", "toward"}) || i == 0) return false;
  const size_t t = target_after(x, i);
  if (t == 0) return false;
  bool every = false, direction = false, moves = false;
  for (size_t k = 0; k + 1 < x.size(); ++k)
    every = every || (is_one_of(x[k], {"each", "every"}) && action_of(x[k + 1]) != Action::kNone);
  const auto [a, b] = clause_of(x, i);
  for (size_t k = a; k < i; ++k) {
    direction = direction || is_one_of(x[k], {"back", "backward", "backwards", "up", "down", "forward", "out", "in"});
    moves = moves || mover(x[k]);
  }
  if (!every || !direction || !moves) return false;
  if (said)
    said->push_back("left out \"" + x[i] + " the " + x[t] +
                    "\": a place cannot be held at every occurrence, the direction can");
  x.erase(x.begin() + static_cast<long>(i), x.begin() + static_cast<long>(t + 1));
  return true;
}

// "shield the eyes with the right hand", "a finger to the lips": a body word the grammar does not
// list, where a place or a hand's object is named, is the part WordNet makes it part of ("eye" ->
// the head). Not a hand: what WordNet reads as a hand is mostly a thing held.
bool body_noun(Words* w, size_t i, std::vector<std::string>* said) {
  Words& x = *w;
  if (i + 2 >= x.size() || !determiner(x[i + 1]) || !find_parts({x[i + 2]}).empty()) return false;
  const bool place = relation_word(x[i]) || is_one_of(x[i], {"at", "around", "round", "in", "into", "inside"});
  const bool object = i + 3 < x.size() && x[i + 3] == "with" && !nlp::base_forms(x[i], nlp::Pos::kVerb).empty();
  if (!place && !object) return false;
  const std::vector<std::string>& g = grammar_words();  // "the back" is the grammar's own word
  if (std::binary_search(g.begin(), g.end(), x[i + 2])) return false;
  if (!first_sense_is(x[i + 2], "body_part")) return false;  // not "the top", "the middle", "the side"
  const nlp::Meaning m = nlp::meaning_of(x[i + 2], true);
  if (!is_one_of(m.reads, {"head", "foot", "leg", "chest", "hips", "arm"})) return false;
  if (said) said->push_back("read \"" + x[i + 2] + "\" as \"" + m.reads + "\" (" + m.why + ")");
  x[i + 2] = m.reads;
  return true;
}

}  // namespace

Words read_relations(const Words& words, std::vector<std::string>* said) {
  Words x = words;
  for (size_t i = 0; i < x.size(); ++i) overhead_goal(&x, i, said);
  for (size_t i = 0; i < x.size(); ++i) body_noun(&x, i, said);
  for (size_t i = 0; i < x.size(); ++i) held_in_hand(&x, i, said);
  for (size_t i = 0; i < x.size(); ++i) held_side(&x, i, said);
  for (size_t i = 0; i < x.size(); ++i) placed_thing(&x, i, said);
  for (size_t i = 0; i < x.size(); ++i) action_pronoun(&x, i, said) || action_place(&x, i, said);
  for (size_t i = 0; i < x.size(); ++i) region_of(&x, i, said);
  for (size_t i = 0; i < x.size(); ++i) place_preposition(&x, i, said);
  for (size_t i = 0; i < x.size(); ++i) both_placed(&x, i, said);
  for (size_t i = 0; i < x.size(); ++i) relation_object(&x, i, said);
  for (size_t i = 0; i < x.size(); ++i) that_side(&x, i, said);
  for (size_t i = 0; i < x.size(); ++i) touch_with(&x, i, said);
  for (size_t i = 0; i < x.size(); ++i) every_time_direction(&x, i, said);
  return x;
}

}  // namespace meo::llm::detail
