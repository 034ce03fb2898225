// The reader's stage 1 (rule_reader.hpp; docs/NATURAL_LANGUAGE.md, "How an instruction is read"): the
// words split into clauses, and the time phrases taken out of them ("at the start", "when the X is highest").
#include <algorithm>
#include <cstdlib>

#include "rule_text.hpp"

namespace meo::llm::detail {
using program::TimeFn;

// ---- stage 1: clauses ------------------------------------------------------------------------

// "X and Y" / "X, then Y" / "X then Y", where Y starts with a verb of its own.
Expected<std::vector<Clause>> Reader::split_clauses(const Words& w) const {
  std::vector<Clause> out(1);
  for (size_t i = 0; i < w.size(); ++i) {
    const bool then = w[i] == "then" || (w[i] == "," && i + 1 < w.size() && w[i + 1] == "then");
    // "lean forward while bending the knees": two edits at once.
    const bool while_verb = w[i] == "while" && i + 1 < w.size() && (is_verb(w[i + 1]) || !ing_stem(w[i + 1]).empty());
    const bool joiner = then || w[i] == "and" || w[i] == "," || while_verb;
    size_t next = i + 1;
    if (w[i] == "," && next < w.size() && (w[next] == "then" || w[next] == "and")) ++next;
    const Words& left = out.back().words;
    const bool left_says = has_predicate(left) || first_action(left) != Action::kNone;
    // "head up, chest out": a comma, then a body part with its own direction.
    bool part_clause = false;
    if (w[i] == "," && next < w.size()) {
      size_t k = next;
      if (is_any(w[k], {"the", "his", "her", "your", "their"}) && k + 1 < w.size()) ++k;
      Words rest;
      for (size_t j = k; j < w.size() && w[j] != ","; ++j) rest.push_back(w[j]);
      part_clause = !find_parts({w[k]}).empty() && has_predicate(rest);
    }
    // "look up while raising the hands": the -ing form starts the second clause, read as the verb.
    const std::string stem = w[i] == "while" && next < w.size() ? ing_stem(w[next]) : "";
    if (joiner && left_says && next < w.size() && (then || is_verb(w[next]) || part_clause || !stem.empty())) {
      Clause c;
      c.after_then = then;
      if (!stem.empty()) {
        c.words.push_back(stem);
        ++next;
      }
      out.push_back(c);
      i = next - 1;
      continue;
    }
    out.back().words.push_back(w[i]);
  }
  out.erase(std::remove_if(out.begin(), out.end(), [](const Clause& c) { return c.words.empty(); }), out.end());
  if (out.empty()) return InvalidArgument("I did not understand \"" + req_.instruction + "\".");
  return out;
}

// The time clause of the sentence: "when the right foot is highest, ...", "... while you kick",
// "as soon as you land, ...". Removes it from `w`; kNone when there is none.
Expected<When> Reader::take_time_clause(Words* w) {
  Words& x = *w;
  const std::string occurrence = read_time_count(&x);
  for (size_t i = 0; i < x.size(); ++i) {
    if (!is_any(x[i], {"when", "as", "while", "after", "before", "once", "until", "during"})) continue;
    if (x[i] == "as" && i + 1 < x.size() && is_any(x[i + 1], {"well", "much", "far", "high", "if", "a"})) continue;
    size_t stop = i + 1;
    while (stop < x.size() && x[stop] != ",") ++stop;
    if (stop == x.size()) {
      // No comma: the clause ends after its action or moment word ("before the kick should be slower").
      size_t end = i + 1;
      for (size_t k = i + 1; k < x.size(); ++k) {
        if (action_of(x[k]) != Action::kNone ||
            is_any(x[k], {"highest", "lowest", "furthest", "farthest", "closest", "nearest", "touches", "hits", "lands",
                          "leaves", "top", "peak", "bottom", "air", "airborne"})) {
          end = k + 1;
          break;
        }
      }
      while (end > i + 1 && end < x.size() &&
             is_any(x[end], {"the", "ground", "floor", "down", "off", "out", "from", "to", "body", "of", "its", "jump",
                             "kick", "left", "right"}))  // "when you throw the right"
        ++end;
      if (end > i + 1) stop = end;
    }
    Words clause(x.begin() + static_cast<long>(i), x.begin() + static_cast<long>(stop));
    auto wh = read_clause_time(clause);
    if (!wh.ok()) return wh;
    if (wh->kind == When::kNone) continue;
    if (i == 0 && stop >= x.size()) {
      return InvalidArgument("I did not understand what to do " + join(clause) +
                             "; put a comma after the moment, "
                             "for example \"when the right foot is highest, raise your left hand\".");
    }
    if (wh->occurrence.empty()) wh->occurrence = occurrence;
    time_words_ = join(clause);
    // The comma that ended the clause goes with it; a clause that ended without one keeps the next word.
    const size_t cut = stop < x.size() && x[stop] == "," ? stop + 1 : stop;
    x.erase(x.begin() + static_cast<long>(i), x.begin() + static_cast<long>(cut));
    if (!x.empty() && x.back() == ",") x.pop_back();
    return wh;
  }
  return When{};
}

// "every time the foot lands", "the second time he kicks", "whenever": the time clause's "when" and
// which occurrence it counts ("all" or a number; "" for none). Rewrites the words to "when".
std::string Reader::read_time_count(Words* w) const {
  static const std::pair<const char*, const char*> kCount[] = {{"first", "1"},  {"second", "2"}, {"third", "3"},
                                                               {"fourth", "4"}, {"fifth", "5"},  {"every", "all"},
                                                               {"each", "all"}, {"any", "all"}};
  Words& x = *w;
  for (size_t i = 0; i < x.size(); ++i) {
    if (x[i] == "whenever") {
      x[i] = "when";
      return "all";
    }
    if (x[i] != "time" || i == 0 || i + 1 >= x.size()) continue;
    for (const auto& [word, n] : kCount) {
      if (x[i - 1] != word) continue;
      size_t from = i - 1;
      if (from > 0 && x[from - 1] == "the") --from;
      if (from > 0 && is_any(x[from - 1], {"on", "at", "by"})) --from;
      x.erase(x.begin() + static_cast<long>(from), x.begin() + static_cast<long>(i));
      x[from] = "when";
      return n;
    }
  }
  return "";
}

// One time clause: "when" + an action ("you kick", "landing"), "in the air", or a part and a moment
// ("the right foot is highest", "the left hand is furthest out", "the left foot hits the ground").
Expected<When> Reader::read_clause_time(const Words& clause) {
  Words c = clause;
  auto scope = read_scope(&c);
  if (!scope.ok()) return scope.status();
  auto wh = read_clause_moment(c);
  if (wh.ok() && wh->kind != When::kNone) wh->occurrence = *scope;
  return wh;
}

// "when you throw the right", "as the left kicks": the clause's own side names the acting limb, at
// the action's moment; false (and `wh` as it was) for a clause with no one side or no strike.
bool Reader::sided_action_time(const Words& c, Action a, When* wh) {
  const bool left = has(c, "left"), right = has(c, "right");
  if (left == right || (a != Action::kPunch && a != Action::kKick)) return false;
  auto am = action_moment(a);
  if (!am.ok()) return false;
  wh->kind = When::kJoint;
  wh->joint = std::string(left ? "left_" : "right_") + (a == Action::kKick ? "foot" : "hand");
  wh->moment = am->second;
  if (wh->fn == TimeFn::kAsJoint) wh->fn = TimeFn::kWhenJoint;
  return true;
}

Expected<When> Reader::read_clause_moment(const Words& c) {
  When wh;
  const std::string& k = c[0];
  wh.fn = k == "after" || k == "once"     ? TimeFn::kAfterJoint
          : k == "before" || k == "until" ? TimeFn::kBeforeJoint
          : k == "as" || k == "while"     ? TimeFn::kAsJoint
                                          : TimeFn::kWhenJoint;
  std::string moment;
  for (const auto& x : c) {
    if (is_any(x, {"highest", "top", "peak"})) moment = "highest";
    if (is_any(x, {"lowest", "bottom"})) moment = "lowest";
    if (is_any(x, {"furthest", "farthest"})) moment = "furthest_from_body";
    if (is_any(x, {"closest", "nearest"})) moment = "closest_to_body";
    if (is_any(x, {"touches", "hits", "plants", "lands", "touch", "hit"})) moment = "touches_ground";
    if (is_any(x, {"leaves", "leave"}) || has_phrase(c, "lifts off") || has_phrase(c, "takes off"))
      moment = "leaves_ground";
  }
  const Action a = first_action(c, 1);
  const auto parts = find_parts(Words(c.begin() + 1, c.end()));
  // "while the leg is up", "when the arm is raised": the part at its highest.
  if (moment.empty() && !parts.empty() && has_any(c, {"up", "raised", "lifted", "aloft", "high", "air", "airborne"}))
    moment = "highest";
  // "as the left heel strikes": a foot striking is the foot touching the ground, not a punch.
  const bool foot = std::any_of(parts.begin(), parts.end(), [](const PartRef& q) { return q.part == Part::kFoot; });
  if (foot && (has_any(c, {"strikes", "strike", "contacts", "meets", "down", "planted"}) ||
               has_phrase(c, "on the ground") || has_phrase(c, "on the floor")))
    moment = "touches_ground";
  const bool body = std::none_of(parts.begin(), parts.end(), [](const PartRef& q) { return q.part != Part::kGround; });
  if (body && a == Action::kNone && (moment == "leaves_ground" || moment == "touches_ground")) {
    // "right before he takes off", "as soon as he touches down": the foot that leaves the ground most.
    wh.kind = When::kJoint;
    wh.joint = joint_name(Part::kFoot, motion_side(Part::kFoot, "the foot that leaves the ground"));
    wh.moment = moment;
    if (wh.fn == TimeFn::kAsJoint) wh.fn = TimeFn::kWhenJoint;
    return wh;
  }
  if ((has_phrase(c, "in the air") || has_phrase(c, "airborne")) && parts.empty()) {
    wh.kind = When::kJoint;  // the body at its highest
    wh.joint = "waist";
    wh.moment = "highest";
    wh.fn = TimeFn::kWhenJoint;
    return wh;
  }
  PartRef p;
  for (const PartRef& q : parts) {
    if (q.part != Part::kGround) {
      p = q;
      break;
    }
  }
  if (p.part != Part::kNone && !moment.empty()) {
    Part part = p.part == Part::kHip && p.plural ? Part::kWaist : p.part;
    Side s = p.side == Side::kActing ? action_side(leg_part(part) ? Action::kKick : Action::kPunch) : p.side;
    if (part != Part::kWaist && part != Part::kHead && part != Part::kChest &&
        (s == Side::kUnknown || s == Side::kBoth)) {
      s = action_side(leg_part(part) ? Action::kKick : Action::kPunch);
    }
    wh.kind = When::kJoint;
    wh.joint = joint_name(part, s);
    wh.moment = moment;
    if (wh.fn == TimeFn::kAsJoint) wh.fn = TimeFn::kWhenJoint;
    return wh;
  }
  if (moment.empty() && sided_action_time(c, a, &wh)) return wh;
  if (a != Action::kNone) {
    wh.kind = When::kAction;
    wh.action = a;
    if (!moment.empty() && moment != "touches_ground" && moment != "leaves_ground") {
      auto am = action_moment(a);
      if (!am.ok()) return am.status();
      wh.kind = When::kJoint;
      wh.joint = am->first;
      wh.moment = moment;
      if (wh.fn == TimeFn::kAsJoint) wh.fn = TimeFn::kWhenJoint;
    }
    return wh;
  }
  if (auto t = motion_clause_time(c, wh.fn)) return *t;  // "when he scoops" (rule_motion_times.cpp)
  return When{};
}

// "at the start", "in the middle", "at frame 30", "right here", "at the top of the jump": read and
// removed from the clause.
namespace {

// Takes the first occurrence of `phrase` out of `w` (with a preposition before its "the": "on the last
// frame", "in the final second" go with the time, while "move the hand in at the start" keeps its
// direction); false when `w` does not hold it.
bool take_time_phrase(Words* w, const char* phrase) {
  const auto p = tokenize(phrase);
  for (size_t i = 0; i + p.size() <= w->size(); ++i) {
    if (!std::equal(p.begin(), p.end(), w->begin() + static_cast<long>(i))) continue;
    const bool prep = i > 0 && p[0] == "the" &&
                      is_any((*w)[i - 1], {"on", "in", "at", "for", "during", "by", "near", "towards", "toward",
                                           "around", "until", "till"});
    w->erase(w->begin() + static_cast<long>(prep ? i - 1 : i), w->begin() + static_cast<long>(i + p.size()));
    return true;
  }
  return false;
}

// Takes every phrase of `phrases` that `w` holds; true when one was.
template <typename Phrases>
bool take_time_phrases(Words* w, const Phrases& phrases) {
  bool found = false;
  for (const char* p : phrases) found = take_time_phrase(w, p) || found;
  return found;
}
bool take_time_phrases(Words* w, std::initializer_list<const char*> phrases) {
  return take_time_phrases<std::initializer_list<const char*>>(w, phrases);
}

// The start and the end of the clip, as notes say them.
const char* const kStartPhrases[] = {"the opening seconds",
                                     "the opening frames",
                                     "for the first half",
                                     "the first half",
                                     "first half",
                                     "the first part",
                                     "the opening",
                                     "early on",
                                     "at the start",
                                     "at the beginning",
                                     "to start",
                                     "at first",
                                     "the start of",
                                     "the beginning of",
                                     "start of",
                                     "beginning of",
                                     "the first frame",
                                     "the first second",
                                     "the first moment",
                                     "the first pose",
                                     "the opening pose",
                                     "the first few frames",
                                     "the first few seconds",
                                     "the first seconds",
                                     "early in the clip",
                                     "the start",
                                     "the beginning"};
const char* const kEndPhrases[] = {"for the second half", "the second half",
                                   "second half",         "the last part",
                                   "the final part",      "the last frame",
                                   "the final frame",     "the last second",
                                   "the final second",    "the last moment",
                                   "the final moment",    "the last pose",
                                   "the final pose",      "the last few frames",
                                   "the final moments",   "the last few seconds",
                                   "the final seconds",   "the closing seconds",
                                   "late in the clip",    "later on",
                                   "from the middle on",  "from the middle onwards",
                                   "from halfway on",     "at the end",
                                   "the end of",          "end of",
                                   "to finish",           "at the finish",
                                   "in the end",          "the end"};

// "at frame 40", "frame 40": the frame number, taken out of `w`; false when `w` names none.
bool take_frame_number(Words* w, When* wh) {
  const int i = find_any(*w, {"frame"});
  const size_t n = static_cast<size_t>(i + 1);
  if (i < 0 || n >= w->size() || (*w)[n].empty() || !std::all_of((*w)[n].begin(), (*w)[n].end(), ::isdigit))
    return false;
  wh->kind = When::kFrame;
  wh->frame = std::atoll((*w)[n].c_str());
  const size_t from = i > 0 && is_any((*w)[static_cast<size_t>(i - 1)], {"at", "on", "by"}) ? i - 1 : i;
  w->erase(w->begin() + static_cast<long>(from), w->begin() + static_cast<long>(n + 1));
  return true;
}

// "now hold the point longer", "right now it looks low, kick higher": a "now" that words of the
// note follow is the conversation's next step or "as it is", not the playhead; the playhead's "now"
// ends its clause ("freeze right now", "pause now, then ...") or comes before a bare order ("now
// leap"). Such a "now" is taken out of `w`.
void drop_discourse_now(Words* w) {
  for (size_t i = 0; i < w->size(); ++i) {
    // ("now leap": a bare order after it is still done at the playhead)
    if ((*w)[i] != "now" || i + 2 >= w->size() || is_any((*w)[i + 1], {",", "and", "then", "please", "."}) ||
        is_any((*w)[i + 2], {",", "and", "then", "please", "."}))
      continue;
    const size_t from = i > 0 && (*w)[i - 1] == "right" ? i - 1 : i;
    w->erase(w->begin() + static_cast<long>(from), w->begin() + static_cast<long>(i + 1));
    i = from - (from > 0 ? 1 : 0);
  }
}

}  // namespace

// "the leg in the air", "the arm up in the air": one limb said to be in the air is the one the motion
// lifts, at its highest, not the body's top ("tuck the legs in the air" is the jump's); the limb's
// word stays, "in the air" is taken out.
bool Reader::limb_in_the_air(Words* words, When* wh) const {
  Words& w = *words;
  for (size_t i = 1; i + 2 < w.size(); ++i) {
    if (w[i] != "in" || w[i + 1] != "the" || w[i + 2] != "air") continue;
    const size_t p = w[i - 1] == "up" && i >= 2 ? i - 2 : i - 1;
    const auto parts = find_parts(Words{w[p]});
    if (parts.empty() || parts[0].plural || (parts[0].part != Part::kFoot && parts[0].part != Part::kHand)) continue;
    const Part part = parts[0].part;
    Reader* self = const_cast<Reader*>(this);
    const Side side = parts[0].side == Side::kLeft || parts[0].side == Side::kRight
                          ? parts[0].side
                          : self->motion_side(part, "the one in the air");
    wh->kind = When::kJoint;
    wh->fn = TimeFn::kWhenJoint;
    wh->joint = joint_name(part, side);
    wh->moment = "highest";
    w.erase(w.begin() + static_cast<long>(p + 1), w.begin() + static_cast<long>(i + 3));
    return true;
  }
  return false;
}

When Reader::read_global_time(Words* w) const {
  When wh;
  auto any = [&](std::initializer_list<const char*> phrases) { return take_time_phrases(w, phrases); };
  if (const_cast<Reader*>(this)->read_phase_time(w, &wh)) return wh;
  if (read_extreme_time(w, &wh)) return wh;
  if (any({"the whole time", "all the time", "throughout", "always", "the entire time", "the entire motion",
           "all along", "the whole motion", "the whole clip", "the whole thing"})) {
    wh.kind = When::kGlobal;
    wh.moment = "entire_motion";
  } else if (take_time_phrases(w, kStartPhrases)) {
    wh.kind = When::kGlobal;
    wh.moment = "start_of_motion";
  } else if (take_time_phrases(w, kEndPhrases)) {
    wh.kind = When::kGlobal;
    wh.moment = "end_of_motion";
  } else if (any({"in the middle", "at the middle", "the middle part", "the midpoint", "halfway through", "halfway",
                  "midway", "the middle of", "middle of", "the middle"})) {
    wh.kind = When::kGlobal;
    wh.moment = "middle_of_motion";
  } else if (drop_discourse_now(w), any({"right here", "right now", "this frame", "at this point", "here", "now"})) {
    wh.kind = When::kCurrent;
  } else if (limb_in_the_air(w, &wh)) {
    // "the leg in the air - straighten that knee": the lifted limb, at its highest
  } else if (any({"in the air", "while airborne"})) {
    wh.kind = When::kJoint;  // "tuck the knees in the air": the body at its highest
    wh.joint = "waist";
    wh.moment = "highest";
  } else if (any({"top of your jump"})) {
    wh.kind = When::kAction;
    wh.action = Action::kJump;
  } else {
    take_frame_number(w, &wh);
  }
  // "in the middle of the clip": the clip itself is no part of the edit.
  if (wh.kind == When::kGlobal) {
    any({"of the clip", "of the motion", "of the animation", "of the take", "of the shot", "of the sequence",
         "of the video", "of the move", "of the routine", "of the clip", "of it"});
  }
  return wh;
}

// "at the lowest point", "at the bottom of the bow", "at the top of the hop", "at its peak": the
// extreme of the whole body (a dip is the waist at its lowest), or of the action named after "of".
// Read and removed from the clause.
bool Reader::read_extreme_time(Words* w, When* wh) const {
  Words& x = *w;
  for (size_t i = 0; i < x.size(); ++i) {
    const bool top = is_any(x[i], {"top", "peak", "highest", "height", "apex"});
    const bool bottom = is_any(x[i], {"bottom", "lowest", "low", "deepest"});
    if (!top && !bottom) continue;
    if (i == 0 || !is_any(x[i - 1], {"the", "its", "his", "her", "their"})) continue;
    if (x[i] == "low" && (i + 1 >= x.size() || x[i + 1] != "point")) continue;
    size_t from = i - 1, to = i + 1;
    if (from > 0 && is_any(x[from - 1], {"at", "in", "on", "near", "around", "by"})) --from;
    if (to < x.size() && x[to] == "point") ++to;
    Action a = Action::kNone;
    const bool bare = !(to + 1 < x.size() && x[to] == "of");  // "at the top", not "at the top of the bow"
    if (!bare) {
      size_t k = to + 1;
      if (k < x.size() && is_any(x[k], {"the", "his", "her", "your", "their", "each", "a"})) ++k;
      if (k >= x.size()) continue;
      a = action_of(x[k]);
      const bool dip = is_any(x[k], {"bow", "dip", "bend", "squat", "crouch", "lunge", "plie", "duck", "scoop"});
      // "the top of the raise", "the peak of the lift": a movement the grammar does not name is the
      // motion's own top or bottom (rule_phases.cpp); "the top of the head" is a place.
      const bool movement = a == Action::kNone && !dip && find_parts(Words{x[k]}).empty() && x[k].size() >= 4 &&
                            const_cast<Reader*>(this)->motion_phase(top).has_value();
      if (a == Action::kNone && !dip && !movement) continue;
      to = k + 1;
    } else if (x[i] == "height" || x[i] == "apex") {
      continue;
    } else {
      a = first_action(x);  // "snap the kicking leg straight at the top": the kick's top
    }
    Reader* self = const_cast<Reader*>(this);
    const auto hand = a == Action::kPunch && top
                          ? self->action_moment(a)
                          : Expected<std::pair<std::string, std::string>>(InvalidArgument("no hand"));
    if (hand.ok()) {
      // "the top of the swing", "at the peak of the chop": a strike's top is its hand's highest, where
      // its moment ("the punch") is the reach.
      wh->kind = When::kJoint;
      wh->joint = hand->first;
      wh->moment = "highest";
    } else if (a != Action::kNone && a != Action::kSquat && top) {
      wh->kind = When::kAction;
      wh->action = a;
    } else if (auto p = a == Action::kNone ? self->motion_phase(top) : std::nullopt) {
      *wh = *p;  // "at the top", "the bottom of the bow" of what the motion does (rule_phases.cpp)
    } else {
      wh->kind = When::kJoint;
      wh->joint = "waist";
      wh->moment = top ? "highest" : "lowest";
    }
    wh->fn = TimeFn::kWhenJoint;
    x.erase(x.begin() + static_cast<long>(from), x.begin() + static_cast<long>(to));
    return true;
  }
  return false;
}

}  // namespace meo::llm::detail
