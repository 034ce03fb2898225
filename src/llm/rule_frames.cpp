// The reader's stages 2 and 3 (rule_reader.hpp; docs/NATURAL_LANGUAGE.md, "How an instruction is read"):
// a clause read as a frame, and the frame resolved (scope, pronouns, "too", sides).
#include <algorithm>

#include "notes_conversation.hpp"
#include "notes_negation.hpp"
#include "rule_text.hpp"

namespace meo::llm::detail {
using program::Op;
using program::TimeFn;

// ---- stage 2: frames -------------------------------------------------------------------------

Expected<Frame> Reader::read_frame(const Clause& c, const When& shared) {
  Frame f;
  f.words = c.words;
  f.after_then = c.after_then;
  auto scope = read_scope(&f.words);
  if (!scope.ok()) return scope.status();
  When own = read_global_time(&f.words);
  f.own_time = own.kind != When::kNone;
  f.when = f.own_time ? own : shared;
  if (!scope->empty()) {
    // "the second kick higher": the action's (or the time clause's) moment, that occurrence.
    if (f.when.kind != When::kNone && f.when.kind != When::kAction && f.when.kind != When::kJoint) {
      return InvalidArgument("I did not understand when to edit: the instruction names one kick, punch or jump (" +
                             *scope + ") and also a time of the clip; say only one of them.");
    }
    f.when.occurrence = *scope;
  }
  f.words.erase(std::remove(f.words.begin(), f.words.end(), ","), f.words.end());
  f.parts = find_parts(f.words);
  f.action = first_action(f.words);
  // "punch lower, into the belly", "kick at the head": the part a strike aims at is no part that moves.
  if (f.action == Action::kPunch || f.action == Action::kKick) {
    f.parts.erase(std::remove_if(f.parts.begin(), f.parts.end(),
                                 [&](const PartRef& p) {
                                   size_t k = static_cast<size_t>(p.index);
                                   while (k > 0 && is_any(f.words[k - 1], {"the", "his", "her", "their", "your"})) --k;
                                   return k > 0 && is_any(f.words[k - 1], {"into", "at", "towards", "toward"});
                                 }),
                  f.parts.end());
  }
  // "the punches are too high" on "a right then a left punch": both limbs that do them (rule_actions.cpp).
  if (f.parts.empty() && plural_action_on_both_sides(f.words, req_.context, f.action))
    f.parts.push_back({f.action == Action::kPunch ? Part::kHand : Part::kFoot, Side::kBoth, true, -1, "limbs"});
  // "swing your arms" is a movement of the arms, not the strike called a swing.
  if (f.action == Action::kPunch && has_any(f.words, {"swing", "throw"}) && !f.parts.empty()) f.action = Action::kNone;
  f.amount = amount_of(f.words);
  // "the right hand too" is also; "too bouncy", "too high" is a degree.
  bool too = false;
  for (size_t i = 0; i < f.words.size(); ++i)
    too = too || (f.words[i] == "too" &&
                  (i + 1 == f.words.size() ||
                   (!is_any(f.words[i + 1],
                            {"bouncy", "springy", "much",     "high",    "low",     "far",     "stiff", "rigid",
                             "big",    "small",   "wide",     "narrow",  "deep",    "shallow", "bent",  "straight",
                             "jerky",  "floaty",  "cartoony", "hunched", "upright", "loose",   "tight", "heavy"}) &&
                    !degree_after_too(f.words[i + 1]))));
  f.also = too || has(f.words, "also") ||
           (has(f.words, "both") && !f.parts.empty() && f.parts[0].side == Side::kBoth && !has_predicate(f.words) &&
            f.action == Action::kNone);
  f.pronoun = has_any(f.words, {"it", "one", "them"});
  return f;
}

// ---- stage 3: resolution ---------------------------------------------------------------------

Expected<Frame> Reader::resolve(Frame f) {
  if (f.action == Action::kKick && !f.parts.empty() && f.parts[0].side == Side::kBoth && leg_part(f.parts[0].part)) {
    return InvalidArgument("I cannot kick with both legs at once: a kick edit moves one foot; say which leg.");
  }
  const bool part_or_one = !f.parts.empty() || has(f.words, "one");
  if (f.also || (part_or_one && !has_predicate(f.words) && f.action == Action::kNone && last_program())) {
    if (Status s = resolve_also(&f); !s.ok()) return s;
  }
  if (f.copied.empty()) {
    resolve_pronoun(&f);
    resolve_sides(&f);
  }
  for (const PartRef& p : f.parts) {
    if (p.part != Part::kGround) {
      previous_part_ = p;
      break;
    }
  }
  return f;
}

// "the second kick", "every punch", "this kick", "the kick here", "the kick at the playhead": which
// occurrence of a repeated moment the words name (docs/MEO_LANGUAGE.md, "Repeated moments"): "" none,
// "all", "playhead" or a number. Removes "here" / "at the playhead" when they scope the action, so
// they are not read as the playhead frame itself. "the last kick" is refused: the engine counts
// occurrences from the first.
Expected<std::string> Reader::read_scope(Words* words) const {
  static const std::pair<const char*, const char*> kOrdinal[] = {
      {"first", "1"},  {"1st", "1"},         {"second", "2"},         {"2nd", "2"}, {"third", "3"},   {"3rd", "3"},
      {"fourth", "4"}, {"4th", "4"},         {"fifth", "5"},          {"5th", "5"}, {"every", "all"}, {"each", "all"},
      {"all", "all"},  {"this", "playhead"}, {"current", "playhead"}, {"last", ""}, {"final", ""},    {"both", "all"}};
  static const std::initializer_list<const char*> kEvent = {
      "kick", "kicks", "punch",  "punches", "jump", "jumps", "hop",     "hops",     "step", "steps",
      "wave", "waves", "strike", "strikes", "jab",  "jabs",  "landing", "landings", "leap", "leaps"};
  Words& w = *words;
  for (size_t i = 0; i + 1 < w.size(); ++i) {
    const std::pair<const char*, const char*>* ord = nullptr;
    for (const auto& o : kOrdinal) {
      if (w[i] == o.first) ord = &o;
    }
    if (!ord) continue;
    size_t k = i + 1;
    if (w[k] == "the" && k + 1 < w.size()) ++k;
    if (!is_any(w[k], kEvent)) continue;
    if (!*ord->second) {
      return Unsupported("I cannot pick out \"" + w[i] + " " + w[k] +
                         "\": occurrences of a repeated moment are counted from the first, so say which one, for "
                         "example \"the second " +
                         w[k] + "\" or \"every " + w[k] + "\".");
    }
    return std::string(ord->second);
  }
  // "kick higher every time": every occurrence of the clause's action.
  for (size_t i = 0; i + 1 < w.size(); ++i) {
    if (is_any(w[i], {"every", "each"}) && w[i + 1] == "time" && (i + 2 == w.size() || w[i + 2] == ",") &&
        first_action(w) != Action::kNone) {
      w.erase(w.begin() + static_cast<long>(i), w.begin() + static_cast<long>(i + 2));
      return std::string("all");
    }
  }
  // "the kick here", "the punch right here", "the kick at the playhead".
  for (size_t i = 0; i < w.size(); ++i) {
    if (!is_any(w[i], kEvent)) continue;
    size_t k = i + 1;
    if (k < w.size() && w[k] == "right") ++k;
    if (k < w.size() && w[k] == "here") {
      w.erase(w.begin() + static_cast<long>(i + 1), w.begin() + static_cast<long>(k + 1));
      return std::string("playhead");
    }
  }
  for (size_t i = 0; i + 2 < w.size(); ++i) {
    if (w[i] == "at" && w[i + 1] == "the" && w[i + 2] == "playhead" && first_action(w) != Action::kNone) {
      w.erase(w.begin() + static_cast<long>(i), w.begin() + static_cast<long>(i + 3));
      return std::string("playhead");
    }
  }
  return std::string();
}

// The side and part a context string names ("a person lifts the left arm"), if it names one like `like`.
std::optional<PartRef> Reader::context_part(Part like) const {
  const auto words = normalize(tokenize(req_.context));
  for (PartRef p : find_parts(words)) {
    if (p.side != Side::kLeft && p.side != Side::kRight) continue;
    // "on the right leg": the leg stood on, so the context's moving leg is the other one.
    if (p.index > 0 && support_side(words, static_cast<size_t>(p.index) - 1))
      p.side = p.side == Side::kLeft ? Side::kRight : Side::kLeft;
    if (like == Part::kNone || (leg_part(like) && leg_part(p.part)) || (arm_part(like) && arm_part(p.part))) return p;
  }
  return std::nullopt;
}

// Pronouns: "lift it more", "and the right one": the joint of the last edit, else the limb the context
// names, else the action the context names ("make it higher" of a hop).
void Reader::resolve_pronoun(Frame* f) {
  const bool named =
      std::any_of(f->parts.begin(), f->parts.end(), [](const PartRef& p) { return p.part != Part::kGround; });
  // "lower the left": a side without its noun.
  Side said = Side::kUnknown;
  for (size_t i = 0; i < f->words.size(); ++i) {
    const bool noun_follows = i + 1 < f->words.size() && f->words[i + 1] == "one";
    const bool bare = i + 1 == f->words.size() && !named;
    if (!noun_follows && !bare) continue;
    if (f->words[i] == "left") said = Side::kLeft;
    if (f->words[i] == "right") said = Side::kRight;
    if (f->words[i] == "other") said = Side::kOther;
  }
  const bool speed = has_any(f->words, {"faster", "slower", "slow", "fast", "pause", "freeze", "speed"});
  if (named || speed || (!f->pronoun && said == Side::kUnknown)) return;
  PartRef p;
  auto last = last_program();
  if (f->when.kind == When::kJoint && f->when.joint != "waist" && f->when.joint != "head") {
    p = part_of_joint(f->when.joint);  // "when the right hand is furthest out, push it further"
  } else if (previous_part_) {
    p = *previous_part_;  // "raise the left hand at the start and lower it at the end"
  } else if (last && !last->ops.empty() && !last->ops[0].joint.empty()) {
    p = part_of_joint(last->ops[0].joint);
    if (f->when.kind == When::kNone && f->action == Action::kNone && last->ops[0].time.fn == TimeFn::kWhenJoint) {
      f->when.kind = When::kJoint;
      f->when.joint = last->ops[0].time.joint;
      f->when.moment = last->ops[0].time.moment;
    }
    notes_.push_back("\"it\" is " + last->ops[0].joint + " (the last edit)");
  } else if (auto c = context_part(Part::kNone)) {
    p = *c;
    notes_.push_back("\"it\" is the " + joint_name(p.part, p.side) + " (the context)");
  } else if (const Action a = first_action(tokenize(req_.context)); a != Action::kNone && f->action == Action::kNone) {
    f->action = a;
    notes_.push_back("\"it\" is the movement the context names");
    return;
  } else {
    return;
  }
  if (said == Side::kOther) said = other(p.side);
  if (said != Side::kUnknown) p.side = said;
  p.index = -1;
  f->parts.insert(f->parts.begin(), p);
}

// "too", "also", "as well", "both": an elliptic "the right hand too" repeats the last edit on the
// named side; one with a verb ("wave with the other hand too") takes the direction the context or
// the last edit gave the first limb.
Status Reader::resolve_also(Frame* f) {
  PartRef named;
  for (const PartRef& p : f->parts) {
    if (p.part != Part::kGround) {
      named = p;
      break;
    }
  }
  if (named.part == Part::kNone && has(f->words, "one")) {
    if (auto c = context_part(Part::kNone)) named.part = c->part, named.word = c->word;
    if (auto last = last_program(); last && !last->ops.empty()) {
      const PartRef lp = part_of_joint(last->ops[0].joint);
      named.part = lp.part;
      named.word = lp.word;
    }
    for (size_t i = 0; i + 1 < f->words.size(); ++i) {
      if (f->words[i + 1] == "one" && f->words[i] == "left") named.side = Side::kLeft;
      if (f->words[i + 1] == "one" && f->words[i] == "right") named.side = Side::kRight;
      if (f->words[i + 1] == "one" && f->words[i] == "other") named.side = Side::kOther;
    }
    if (named.part != Part::kNone) f->parts.insert(f->parts.begin(), named);
  }
  const std::string limb = leg_part(named.part) ? "leg" : arm_part(named.part) ? "arm" : "";
  auto last = last_program(limb.empty() ? nullptr : &limb);
  const bool elliptic = !has_predicate(f->words) && f->action == Action::kNone &&
                        !orders_own_change(f->words);  // "also point the toes" (notes_conversation.hpp)
  if (elliptic && last) {
    for (Op o : last->ops) {
      const PartRef was = part_of_joint(o.joint);
      if (was.side != Side::kLeft && was.side != Side::kRight) continue;
      if (!limb.empty() && !of_limb(o.joint, limb)) continue;
      const Side want = named.side == Side::kLeft || named.side == Side::kRight ? named.side : other(was.side);
      if (want != was.side) mirror(&o, limb);
      f->copied.push_back(o);
    }
    if (!f->copied.empty()) {
      notes_.push_back("the last edit (" + last->load + " -> " + last->save + ") repeated on the " +
                       (f->copied[0].joint.empty() ? std::string("other side") : f->copied[0].joint));
      return Status();
    }
  }
  // What the first limb does, from the context: "a person raises the left hand", "waves", "punches".
  const auto ctx = normalize(tokenize(req_.context));
  const auto cp = context_part(named.part);
  if (named.side == Side::kOther || named.side == Side::kUnknown) {
    if (cp) named.side = other(cp->side);
  }
  if (elliptic || (!has_direction(f->words) && f->action != Action::kNone && f->action != Action::kKick)) {
    const bool up = has_any(
        ctx, {"raise", "raises", "raising", "lift", "lifts", "lifting", "wave", "waves", "waving", "up", "raised"});
    const Action ca = first_action(ctx);
    if (ca == Action::kPunch || f->action == Action::kPunch)
      f->words.push_back("further");
    else if (up || f->action == Action::kWave)
      f->words.push_back("higher");
    else if (elliptic && f->also)
      return InvalidArgument("I did not understand what the " + named.word +
                             " should do too; say for example \"raise the right hand too\".");
    if (f->action == Action::kWave) f->action = Action::kNone;
  }
  if (named.part != Part::kNone && !f->parts.empty()) {
    f->parts[0].side = named.side == Side::kOther ? Side::kUnknown : named.side;
    if (f->parts[0].side == Side::kLeft || f->parts[0].side == Side::kRight)
      notes_.push_back("\"too\": the " + joint_name(f->parts[0].part, f->parts[0].side) +
                       " does what the other one does");
  }
  return Status();
}

// "the other hand", "the kicking leg", "the raised arm": sides from the context, the last edit or
// the motion.
void Reader::resolve_sides(Frame* f) {
  for (PartRef& p : f->parts) {
    if (p.side == Side::kActing) {
      const Action a = f->action != Action::kNone ? f->action : leg_part(p.part) ? Action::kKick : Action::kPunch;
      p.side = side_from_context(req_.context, a);
      if (p.side == Side::kUnknown)
        p.side = f->action != Action::kNone ? action_side(f->action)
                                            : motion_side(p.part, "the " + p.word + " that moves most");
    } else if (p.side == Side::kOther) {
      Side first = Side::kUnknown;
      if (auto cp = context_part(p.part)) first = cp->side;
      const std::string limb = leg_part(p.part) ? "leg" : "arm";
      if (first == Side::kUnknown) {
        if (auto last = last_program(&limb)) {
          for (const Op& o : last->ops) {
            const PartRef was = part_of_joint(o.joint);
            if (first == Side::kUnknown && (was.side == Side::kLeft || was.side == Side::kRight) &&
                of_limb(o.joint, limb))
              first = was.side;
          }
        }
      }
      // "the standing knee" in a kick: the leg that does not kick, the same kick the times use.
      const Move move = main_move(req_.context);
      if (first == Side::kUnknown && move == Move::kKick && leg_part(p.part)) first = action_side(Action::kKick);
      if (first == Side::kUnknown && move == Move::kPunch && arm_part(p.part)) first = action_side(Action::kPunch);
      if (first == Side::kUnknown) first = motion_side(p.part, "the " + p.word + " that moves most");
      p.side = other(first);
    }
  }
}

}  // namespace meo::llm::detail
