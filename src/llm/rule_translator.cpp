// The RuleTranslator (docs/NATURAL_LANGUAGE.md, "How an instruction is read"): the stages of rule_reader.hpp, the
// session's history (undo, again, "no, the other hand"), and resolving sides and moments against the context
// string and the motion. The emitters are in rule_emit.cpp; the vocabulary in rule_words.cpp.
#include "meo/llm/rule_translator.hpp"

#include <algorithm>
#include <cstdlib>

#include "meo/core/program/parser.hpp"
#include "meo/core/program/validator.hpp"
#include "meo/core/query/motion_query.hpp"
#include "meo/core/rig/canonical_body.hpp"
#include "nlp/nlp.hpp"
#include "notes_clauses.hpp"
#include "notes_describe.hpp"
#include "notes_duration.hpp"
#include "notes_negation.hpp"
#include "notes_parse.hpp"
#include "notes_props.hpp"
#include "notes_refusal.hpp"
#include "notes_tokens.hpp"
#include "rule_reader.hpp"

namespace meo::llm {
namespace detail {
using program::Op;
using program::OpKind;
using program::TimeExpr;
using program::TimeFn;

TimeExpr global_time(const std::string& moment) {
  TimeExpr t;
  t.fn = TimeFn::kGlobalMoment;
  t.moment = moment;
  return t;
}

TimeExpr joint_time(TimeFn fn, const std::string& joint, const std::string& moment) {
  TimeExpr t;
  t.fn = fn;
  t.joint = joint;
  t.moment = moment;
  return t;
}

std::string join(const Words& v) {
  std::string s;
  for (const auto& x : v) {
    if (x == ",") continue;
    s += (s.empty() ? "" : " ") + x;
  }
  return s;
}

bool of_limb(const std::string& joint, const std::string& limb) {
  if (limb.empty()) return true;
  const bool leg = joint.find("foot") != std::string::npos || joint.find("knee") != std::string::npos ||
                   joint.find("hip") != std::string::npos;
  return limb == "leg" ? leg : !leg;
}

bool mirror(Op* op, const std::string& limb) {
  bool changed = false;
  auto flip = [&](std::string* name) {
    if (!of_limb(*name, limb)) return;
    if (name->rfind("left_", 0) == 0) {
      *name = "right_" + name->substr(5);
      changed = true;
    } else if (name->rfind("right_", 0) == 0) {
      *name = "left_" + name->substr(6);
      changed = true;
    }
  };
  flip(&op->joint);
  flip(&op->target);
  flip(&op->time.joint);
  if (op->end) flip(&op->end->joint);
  return changed;
}

namespace {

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

// Whether the words from `from` on say a change ("..., straighten it out").
bool says_after(const Words& raw, size_t from) {
  for (size_t i = from; i < raw.size(); ++i) {
    if (is_verb(raw[i]) || is_any(raw[i], {"higher", "lower", "further", "faster", "slower"})) return true;
  }
  return false;
}

// The opposite change: "leans forward" -> "lean back", "bends the knees" -> "straighten the knees".
Words invert(const Words& w) {
  static const std::pair<const char*, const char*> kOpposite[] = {{"forward", "back"},
                                                                  {"forwards", "back"},
                                                                  {"back", "forward"},
                                                                  {"backward", "forward"},
                                                                  {"backwards", "forward"},
                                                                  {"up", "down"},
                                                                  {"down", "up"},
                                                                  {"higher", "lower"},
                                                                  {"lower", "higher"},
                                                                  {"in", "out"},
                                                                  {"out", "in"},
                                                                  {"bend", "straighten"},
                                                                  {"bends", "straighten"},
                                                                  {"bending", "straighten"},
                                                                  {"straighten", "bend"},
                                                                  {"straightens", "bend"},
                                                                  {"raise", "lower"},
                                                                  {"raises", "lower"},
                                                                  {"lift", "lower"},
                                                                  {"lifts", "lower"},
                                                                  {"leans", "lean"},
                                                                  {"leaning", "lean"},
                                                                  {"wide", "narrower"},
                                                                  {"apart", "closer"},
                                                                  {"spreads", "closer"},
                                                                  {"high", "lower"},
                                                                  {"low", "higher"}};
  Words out;
  for (const auto& x : w) {
    std::string y = x;
    for (const auto& [from, to] : kOpposite) {
      if (x == from) y = to;
    }
    out.push_back(y);
  }
  return out;
}

// States (state_rewrites()): "the kick is a little low" -> "the kick is a little higher", when the
// sentence is a description (it does not start with a verb) and asks nothing after it.
Words apply_states(const Words& raw) {
  if (raw.empty() || is_verb(normalize(raw)[0])) return raw;
  Words out = raw;
  for (size_t i = 1; i < out.size(); ++i) {
    bool copula = false;
    for (size_t k = i >= 4 ? i - 4 : 0; k < i; ++k) {
      copula = copula || is_any(out[k], {"is", "are", "looks", "look", "seems", "seem", "feels", "sits", "sit", "hangs",
                                         "hang", "stays", "isnt", "arent", "was", "were"});
    }
    if (!copula || (i + 1 < out.size() && out[i + 1] == "enough") || says_after(raw, i + 1)) continue;
    for (const PhraseRewrite& st : state_rewrites()) {
      if (out[i] == st.phrase) out[i] = st.canonical;
    }
  }
  return out;
}

// Descriptive notes (note_rewrites()): "his knees look too stiff" -> "his knees look bend". A sentence
// that also says what to do ("too high, bring it down") keeps its own words and drops the note.
Words apply_notes(const Words& raw) {
  const auto& notes = note_rewrites();
  for (size_t i = 0; i < raw.size(); ++i) {
    size_t best = notes.size(), len = 0;
    for (size_t k = 0; k < notes.size(); ++k) {
      const auto p = tokenize(notes[k].phrase);
      if (p.size() > len && i + p.size() <= raw.size() &&
          std::equal(p.begin(), p.end(), raw.begin() + static_cast<long>(i))) {
        best = k;
        len = p.size();
      }
    }
    // "stop the foot from sliding" is no note: normalize() reads "from sliding" as "still"; nor is
    // "make him more hunched" (normalize(): "hunch more").
    if (best == notes.size() || (i > 0 && is_any(raw[i - 1], {"from", "more", "less", "stop", "dont", "no"}))) continue;
    Words rest(raw.begin(), raw.begin() + static_cast<long>(i));
    rest.insert(rest.end(), raw.begin() + static_cast<long>(i + len), raw.end());
    const Words says = normalize(rest);
    // A change is asked by a verb that starts a clause ("too high, bring it down"), not by one inside
    // a description ("the kick looks weak", "the hands aren't high enough at the end").
    bool asks = false;
    for (size_t j = 0; j < says.size(); ++j) {
      const std::string& x = says[j];
      const bool starts = j == 0 || is_any(says[j - 1], {",", "and", "then", "please", "just", "maybe", "you", "to",
                                                         "try", "now", "so", "perhaps", "pls"});
      const bool noun = is_any(x, {"look", "walk"}) || action_of(x) != Action::kNone;
      asks = asks || (is_verb(x) && !noun && starts) ||
             is_any(x, {"higher", "lower", "further", "faster", "slower", "wider"});
    }
    Words out(raw.begin(), raw.begin() + static_cast<long>(i));
    // "she leans forward too much": what she does, overdone; the fix is the opposite ("raise the arm,
    // but not too much" starts with its verb: no description).
    const bool overdone = is_any(notes[best].canonical, {"less", "closer"}) && i > 0 && !is_verb(normalize(raw)[0]) &&
                          !says_after(raw, i + len) && invert(out) != out;
    if (overdone) {
      Words fixed = invert(out);
      fixed.insert(fixed.end(), raw.begin() + static_cast<long>(i + len), raw.end());
      return apply_notes(fixed);
    }
    if (!asks) {
      for (const auto& x : tokenize(notes[best].canonical)) out.push_back(x);
    }
    out.insert(out.end(), raw.begin() + static_cast<long>(i + len), raw.end());
    return apply_notes(out);
  }
  return apply_states(raw);
}

}  // namespace

Reader::Reader(const TranslationRequest& r) : req_(r), s_(*r.session), raw_(tokenize(r.instruction)) {
  // Misspellings first ("sholder" -> "shoulder"; docs/NATURAL_LANGUAGE.md, "Misspellings").
  std::vector<SpellingFix> fixes;
  Words said = raw_;
  raw_ = correct_spelling(raw_, &fixes);
  // A word hunspell knows is no misspelling ("deep" is not "keep"; docs/NATURAL_LANGUAGE.md, "The
  // language libraries").
  if (raw_ != said && nlp::speller_ready(grammar_words())) {  // only when a word was changed
    for (size_t i = 0; i < raw_.size() && i < said.size(); ++i) {
      if (raw_[i] == said[i] || !nlp::spelled_right(said[i])) continue;
      fixes.erase(std::remove_if(fixes.begin(), fixes.end(), [&](const SpellingFix& f) { return f.said == said[i]; }),
                  fixes.end());
      raw_[i] = said[i];
    }
  }
  for (const SpellingFix& f : fixes) notes_.push_back("read \"" + f.said + "\" as \"" + f.read + "\"");
  // Then the language libraries and the negation stage (docs/NATURAL_LANGUAGE.md, "The notes reader").
  const Words state = read_described_state(raw_, &notes_);  // before tokens (notes_describe.cpp)
  const Words props = read_props(read_tokens(read_parse(state, &notes_), &notes_, tokenize(r.context)), &notes_);
  const Words described = read_description(read_described_motion(props, &notes_, r.context), &notes_);
  raw_ = read_negation(read_speed_nouns(described, &notes_), &notes_);
  // "don't stay down longer" is no pause: read_negation() has already turned it ("stay up longer").
  if (!says_no(described)) raw_ = read_stay_longer(raw_, &notes_);
  w_ = normalize(apply_notes(raw_));
  // "would you mind raising the hand", "keep lifting it": the -ing form after such a verb is the verb.
  for (size_t i = 1; i < w_.size(); ++i) {
    const std::string stem = ing_stem(w_[i]);
    if (!stem.empty() && is_any(w_[i - 1], {"mind", "try", "keep", "start", "begin", "consider"})) {
      w_[i] = stem;
      if (w_[i - 1] != "keep") w_.erase(w_.begin() + static_cast<long>(i - 1));
    }
  }
}

Translation Reader::make(std::vector<Op> ops, int load, const std::string& reading) const {
  Translation t;
  t.program.function_name = "edit";
  t.program.load = "motion_" + std::to_string(load);
  t.program.save = s_.next_name();
  t.program.ops = std::move(ops);
  t.message = reading;
  for (const auto& n : notes_) t.message += (t.message.empty() ? "" : "; ") + n;
  t.assumptions = notes_;
  return t;
}

// Times shared between clauses: a clause that is only a time, or only names an action, gives it to the
// next; a clause without its own time takes the time of a clause it is joined to with "and".
void Reader::share_times(std::vector<Frame>* frames) const {
  std::vector<Frame>& fr = *frames;
  // "at the top of the jump, raise your hands": a clause that was only a time gives it to the next.
  for (size_t i = 0; i + 1 < fr.size(); ++i) {
    if (!fr[i].words.empty() || !fr[i].own_time) continue;
    if (!fr[i + 1].own_time) {
      fr[i + 1].when = fr[i].when;
      fr[i + 1].own_time = true;
    }
    fr.erase(fr.begin() + static_cast<long>(i));
    --i;
  }
  // "on the third kick, lean back", "during the jump, raise the arms": a clause that only names an
  // action gives its moment (and which occurrence) to the next.
  for (size_t i = 0; i + 1 < fr.size(); ++i) {
    const Words& x = fr[i].words;
    const bool only_action = !x.empty() && is_any(x[0], {"on", "at", "during", "in", "for", "with", "by"}) &&
                             fr[i].action != Action::kNone && fr[i].parts.empty() && !has_direction(x) &&
                             std::none_of(x.begin(), x.end(), [](const std::string& y) {
                               return is_verb(y) && action_of(y) == Action::kNone;
                             });
    if (!only_action || fr[i + 1].own_time) continue;
    When wh = fr[i].when;
    if (wh.kind == When::kNone) {
      wh.kind = When::kAction;
      wh.action = fr[i].action;
      wh.fn = x[0] == "during" ? TimeFn::kAsJoint : TimeFn::kWhenJoint;
    }
    fr[i + 1].when = wh;
    fr[i + 1].own_time = true;
    fr.erase(fr.begin() + static_cast<long>(i));
    --i;
  }
  // "look up and lean back at the end": a clause without its own time or action takes the time of
  // a clause it is joined to with "and".
  for (size_t i = 0; i < fr.size(); ++i) {
    if (fr[i].own_time || fr[i].action != Action::kNone || fr[i].when.kind != When::kNone) continue;
    for (size_t k = 0; k < fr.size(); ++k) {
      const bool joined = k > i ? !fr[k].after_then : !fr[i].after_then;
      if (k != i && fr[k].own_time && joined && std::max(i, k) - std::min(i, k) == 1) fr[i].when = fr[k].when;
    }
  }
}

// The whole reading: meta instructions, then the stages in order.
Expected<Translation> Reader::read() {
  if (raw_.empty()) {
    // Empty only when it is: text in another script (Cyrillic, CJK, ...) or only punctuation has
    // no word the rule translator knows.
    if (req_.instruction.find_first_not_of(" \t\r\n") == std::string::npos) {
      return not_understood("The instruction is empty; say what to change, for example \"kick higher\".");
    }
    return not_understood("The instruction \"" + req_.instruction +
                          "\" has no words the rule translator knows: it reads English (letters a-z), for "
                          "example \"kick higher\"; for other languages use an LLM translator (--llm).");
  }
  latest_ = req_.from >= 0 ? req_.from : s_.motion_count() - 1;
  if (auto meta = read_meta()) return *meta;
  Words words = w_;
  // "lower the foot so it is flat on the ground": the purpose says why, the clause before it what.
  for (size_t i = 1; i + 1 < words.size(); ++i) {
    if (words[i] != "so" || !is_any(words[i + 1], {"it", "that", "he", "she", "they", "its", "the", "his", "her"}))
      continue;
    const Words before(words.begin(), words.begin() + static_cast<long>(i));
    if (has_predicate(before)) words.resize(i);
  }
  while (!words.empty() && words.back() == ",") words.pop_back();
  auto shared = take_time_clause(&words);
  if (!shared.ok()) return not_understood(shared.status().message());
  auto clauses = split_clauses(words);
  if (!clauses.ok()) return not_understood(clauses.status().message());
  std::vector<Frame> frames;
  for (const Clause& c : *clauses) {
    auto f = read_frame(c, *shared);
    if (!f.ok()) return not_understood(f.status().message());
    frames.push_back(std::move(f).value());
  }
  share_times(&frames);
  std::vector<Op> ops;
  for (size_t i = 0; i < frames.size(); ++i) {
    // "the raised arm is bent, straighten it": the first clause says what "it" is, the second what to do.
    const bool says_what = !frames[i].words.empty() && !is_verb(frames[i].words[0]) &&
                           has_any(frames[i].words, {"is", "are", "looks", "seems", "feels", "was"}) &&
                           i + 1 < frames.size() && frames[i + 1].pronoun && !frames[i].parts.empty();
    auto r = resolve(std::move(frames[i]));
    if (!r.ok()) return not_understood(r.status().message());
    if (says_what) continue;
    const std::string occurrence = r->when.occurrence;
    auto o = emit(*r);
    if (!o.ok()) return not_understood(o.status().message());
    if (r->copied.empty()) place_at_phase(*r, &*o);
    if (!r->own_time && r->copied.empty()) hold_at_last_moment(r->words, ops, &*o);  // "... and hold it there"
    const bool scoped = std::any_of(o->begin(), o->end(), [](const Op& x) {
      return !x.time.occurrence.empty() || (x.end && !x.end->occurrence.empty());
    });
    if (!occurrence.empty() && !scoped && r->copied.empty()) {
      return not_understood("I did not understand which moment \"" + join(r->words) +
                            "\" picks out: the edit has no kick, punch, jump or step to count.");
    }
    ops.insert(ops.end(), o->begin(), o->end());
  }
  // "pause after each punch": every occurrence is for rotations and translations only
  // (docs/MEO_LANGUAGE.md, "Repeated moments"); say so instead of writing a program that fails.
  for (const Op& o : ops) {
    const bool every = o.time.occurrence == "all" || (o.end && o.end->occurrence == "all");
    if (every && o.kind != OpKind::kRotate && o.kind != OpKind::kTranslate)
      return not_understood(
          "I cannot change the speed of, pin or place a part at every occurrence at once: that edit spans one "
          "interval, so say which one, for example \"the second kick\".");
  }
  return make(ops, latest_, explain(ops));
}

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
                             "kick"}))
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
  const bool in_air = has_phrase(c, "in the air") || has_phrase(c, "airborne");
  if (in_air && parts.empty()) {
    wh.kind = When::kJoint;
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

}  // namespace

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
  } else if (any({"right here", "right now", "this frame", "at this point", "here", "now"})) {
    wh.kind = When::kCurrent;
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
      if (a == Action::kNone && !dip) continue;
      to = k + 1;
    } else if (x[i] == "height" || x[i] == "apex") {
      continue;
    } else {
      a = first_action(x);  // "snap the kicking leg straight at the top": the kick's top
    }
    if (a != Action::kNone && a != Action::kSquat && top) {
      wh->kind = When::kAction;
      wh->action = a;
    } else if (auto p = a == Action::kNone && bare ? const_cast<Reader*>(this)->motion_phase(top) : std::nullopt) {
      *wh = *p;  // "at the top" of what the motion does (rule_phases.cpp)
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
  const auto parts = find_parts(normalize(tokenize(req_.context)));
  for (const PartRef& p : parts) {
    if (p.side != Side::kLeft && p.side != Side::kRight) continue;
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
  const bool elliptic = !has_predicate(f->words) && f->action == Action::kNone;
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

// ---- the session's history -------------------------------------------------------------------

std::optional<program::Program> Reader::last_program(const std::string* limb) const {
  auto has_side = [](const program::Program& p, const std::string& l) {
    for (const Op& op : p.ops) {
      for (const std::string* j : {&op.joint, &op.target, &op.time.joint}) {
        if ((j->rfind("left_", 0) == 0 || j->rfind("right_", 0) == 0) && of_limb(*j, l)) return true;
      }
    }
    return false;
  };
  int i = latest_;
  while (i >= 1) {
    const SessionEntry& e = s_.entry(i);
    if (e.ir && (!limb || has_side(*e.ir, *limb))) return *e.ir;  // the typed history, not its text
    i = e.loaded_from;
  }
  return std::nullopt;
}

// "undo", "undo the last two changes", "scrap that", "go back to the original", "start over": a
// sentence made only of undo words. Undo after undo keeps stepping back, as Session::undo() does
// (Session::undo_target()); "two" / "twice" steps back that many edits, "the original" to motion_0.
std::optional<Translation> Reader::read_undo() {
  static const std::initializer_list<const char*> kVerb = {
      "undo",    "revert", "scrap",  "cancel", "discard", "forget",    "scratch", "rollback", "reset",
      "restart", "remove", "delete", "erase",  "reverse", "nevermind", "restore", "rewind",   "ignore"};
  static const std::initializer_list<const char*> kFiller = {
      "that",    "it",       "this",   "the",       "last",    "latest",     "previous", "change",  "changes", "edit",
      "edits",   "step",     "steps",  "one",       "ones",    "my",         "those",    "them",    "these",   "please",
      "just",    "actually", "oops",   "no",        "wait",    "hmm",        "ugh",      "sorry",   "go",      "back",
      "to",      "how",      "was",    "before",    "all",     "everything", "original", "version", "two",     "three",
      "twice",   "thrice",   "2",      "3",         "again",   "mind",       "never",    "out",     "take",    "put",
      "start",   "over",     "roll",   "beginning", "scratch", "from",       "of",       "way",     "what",    "i",
      "did",     "had",      "made",   "first",     "motion",  "clip",       "and",      "let",     "lets",    "s",
      "nope",    "worse",    "better", "liked",     "prefer",  "preferred",  "was",      "is",      "looked",  "thats",
      "changed", "mind",     "looks",  "wrong",     "bad",     "both",       "ctrl",     "z",       "cmd"};
  const bool said = has_any(w_, kVerb) || has_phrase(w_, "go back") || has_phrase(w_, "take that back") ||
                    has_phrase(w_, "take it back") || has_phrase(w_, "start over") || has_phrase(w_, "roll back") ||
                    has_phrase(w_, "never mind") || has_phrase(w_, "put it back") || has(w_, "back") ||
                    has_phrase(w_, "ctrl z") || has_phrase(w_, "take that out") || has_phrase(w_, "take it out") ||
                    (has(w_, "before") && has_any(w_, {"better", "liked", "prefer", "preferred"}));
  if (!said) return std::nullopt;
  // "undo the kick change", "revert the arm": a sentence that starts with undo is one, whatever it names.
  const bool leads = is_any(w_[0], {"undo", "revert"});
  for (const auto& x : w_) {
    if (!leads && x != "," && !is_any(x, kVerb) && !is_any(x, kFiller) && x.rfind("motion_", 0) != 0)
      return std::nullopt;
  }
  if (latest_ == 0) return not_understood("There is nothing to undo: no edit has been made yet.");
  // "go back to motion_1": that motion.
  for (const auto& x : w_) {
    const auto n = x.rfind("motion_", 0) == 0 ? program::motion_index(x) : std::nullopt;
    if (!n) continue;
    if (*n < 0 || *n > latest_) {
      return not_understood("There is no " + x + " to go back to: the session has motion_0 to motion_" +
                            std::to_string(latest_) + ".");
    }
    Translation t;
    t.kind = Translation::Kind::kRestore;
    t.restore = *n;
    t.undo = true;
    t.message = "undo: back to " + x;
    return t;
  }
  const bool original = has_any(w_, {"original", "everything", "beginning", "reset", "restart"}) ||
                        has_phrase(w_, "start over") || has_phrase(w_, "from scratch") || has_phrase(w_, "all the");
  const int steps = original                                     ? 1 << 20
                    : has_any(w_, {"three", "thrice", "3"})      ? 3
                    : has_any(w_, {"two", "twice", "2", "both"}) ? 2
                                                                 : 1;
  int target = s_.undo_target(latest_);
  if (target < 0) return not_understood("There is nothing left to undo: the session is back at motion_0.");
  for (int k = 1; k < steps && target > 0; ++k) {
    int i = target;
    while (i > 0 && s_.entry(i).undo) i = s_.entry(i).loaded_from;
    target = i > 0 ? std::max(0, s_.entry(i).loaded_from) : 0;
  }
  Translation t;
  t.kind = Translation::Kind::kRestore;
  t.restore = target;
  t.undo = true;
  t.message = "undo: back to motion_" + std::to_string(t.restore);
  return t;
}

// "less", "tone it down", "not so much", "make it smaller": the last edit again, from the motion it was
// applied to, one amount smaller (a_lot -> normal -> slightly).
std::optional<Translation> Reader::read_less(const std::optional<program::Program>& last) {
  static const std::initializer_list<const char*> kWords = {
      "less",   "smaller", "a",    "bit",    "little", "slightly", "it",   "that", "thats",
      "please", "now",     "just", "much",   "so",     "not",      "make", "way",  "lot",
      "tad",    "the",     "edit", "change", "bit",    "do",       "a",    "and",  ","};
  if (!has_any(w_, {"less", "smaller"})) return std::nullopt;
  for (const auto& x : w_) {
    if (!is_any(x, kWords)) return std::nullopt;
  }
  if (!last) return std::nullopt;
  program::Program p = *last;
  for (Op& op : p.ops) {
    if (op.kind == OpKind::kFixJoint) continue;
    op.amount = op.amount == "a_lot" ? "normal" : "slightly";
  }
  const auto load = program::motion_index(p.load);
  if (!load) return std::nullopt;
  return make(p.ops, *load, "the last edit, smaller, applied to " + p.load);
}

// undo, "no, the other hand", again / "and higher".
std::optional<Translation> Reader::read_meta() {
  const std::string all = join(w_);
  if (auto u = read_undo()) return u;
  auto last = last_program();
  if (auto f = read_followup(last)) return f;
  if (auto c = read_side_swap(last)) return c;
  if (auto l = read_less(last)) return l;
  // "do it again but with the other hand": the last edit once more, mirrored, on top of it.
  if (has(w_, "again") && has_any(w_, {"other", "opposite"}) && !has_direction(w_) && last) {
    program::Program p = *last;
    for (Op& op : p.ops) mirror(&op, "");
    return make(p.ops, latest_, "the last edit again on the other side, on motion_" + std::to_string(latest_));
  }
  return read_repeat(last, all);
}

// "no, the other hand", "wrong side", "swap sides", "mirror it": the last edit on the other side, in
// place of it.
std::optional<Translation> Reader::read_side_swap(const std::optional<program::Program>& last) {
  const bool also = has_any(w_, {"too", "also", "both"});
  const bool swap = has_any(w_, {"swap", "switch", "flip", "mirror", "mirrored"}) && !has_direction(w_) &&
                    (w_.size() <= 5 || has_any(w_, {"side", "sides", "hands", "legs", "arms", "feet"}));
  const bool wrong = has(w_, "wrong") && !has_predicate(w_) &&
                     has_any(w_, {"side", "hand", "arm", "leg", "foot", "one", "knee", "elbow"});
  const bool correction =
      !also && (swap || wrong ||
                (has_any(w_, {"other", "opposite"}) &&
                 (has_any(w_, {"no", "not", "wrong", "instead"}) || (w_.size() <= 5 && !has_predicate(w_)))));
  if (correction) {
    // "the other leg" switches the legs only; "the other side" everything.
    std::string limb;
    for (const PartRef& part : find_parts(w_)) {
      if (leg_part(part.part)) limb = "leg";
      if (arm_part(part.part)) limb = "arm";
    }
    auto sided = last_program(&limb);
    if (!sided) {
      return not_understood(last ? "No earlier edit has a left or right " +
                                       (limb.empty() ? std::string("side") : limb) + " to switch."
                                 : "There is no earlier edit to switch to the other side.");
    }
    program::Program p = *sided;
    bool changed = false;
    for (Op& op : p.ops) changed = mirror(&op, limb) || changed;
    if (!changed) return not_understood("The last edit has no left or right side to switch.");
    // The correction replaces the last edit: start again from the motion it was applied to.
    const int load = *program::motion_index(p.load);
    return make(p.ops, load, "the other side of the last edit, applied to " + p.load);
  }
  return std::nullopt;
}

// "again", "higher", "even higher", "a bit more": the last edit once more on the latest motion, with
// the new amount or direction. `all` is the note's words joined.
std::optional<Translation> Reader::read_repeat(const std::optional<program::Program>& last, const std::string& all) {
  const bool again = all == "again" || has_phrase(w_, "do it again") || has_phrase(w_, "do that again") ||
                     has_phrase(w_, "once more") || all == "repeat" || all == "more" || all == "even more" ||
                     has_phrase(w_, "one more time") || has_phrase(w_, "same again") || all == "repeat that" ||
                     all == "again please";
  // "higher", "and higher", "even higher", "higher still", "a bit more": only comparatives and intensity words.
  static const char* kComparative[] = {
      "higher",   "lower", "further", "farther", "more", "wider", "even", "a",  "bit",  "little",  "lot", "much", "way",
      "slightly", "still", "again",   ",",       "and",  "now",   "yet",  "up", "down", "forward", "out", "back"};
  // Words that make a follow-up only when there is an edit to follow: "make it bigger", "push it further please".
  static const char* kFollowUp[] = {"make", "it", "that", "please", "just", "bigger", "stronger", "do", "go",
                                    "push", "of", "good", "is",     "its",  "thats",  "now",      "but"};
  const bool and_then = !raw_.empty() && raw_[0] == "and";  // "and up": the same part, a new direction
  bool comparative_only =
      !w_.empty() && (has_any(w_, {"higher", "lower", "further", "farther", "more", "wider", "bigger", "stronger"}) ||
                      (and_then && has_any(w_, {"up", "down", "forward", "out", "back"})));
  bool follow_up = false;
  for (const auto& x : w_) {
    bool ok = false, extra = false;
    for (const char* c : kComparative) ok = ok || x == c;
    for (const char* c : kFollowUp) extra = extra || x == c;
    follow_up = follow_up || (!ok && extra);
    comparative_only = comparative_only && (ok || extra);
  }
  if (follow_up && !last) comparative_only = false;
  if ((again || comparative_only) && !has_any(w_, {"faster", "slower", "quicker"})) {
    if (!last) return not_understood("There is no earlier edit to repeat.");
    program::Program p = *last;
    const std::string amount = amount_of(w_);
    // "and higher" after "punch further": the same joint and time, the new direction.
    static const std::pair<const char*, const char*> kDir[] = {
        {"higher", "up"}, {"lower", "down"}, {"further", "forward"}, {"farther", "forward"}, {"wider", "outward"},
        {"up", "up"},     {"down", "down"},  {"forward", "forward"}, {"out", "outward"},     {"back", "backward"}};
    std::string dir;
    for (const auto& [word, d] : kDir) {
      if (has(w_, word)) dir = d;
    }
    if (!dir.empty()) p = last_moving_program(p);
    for (Op& op : p.ops) {
      if (amount != "normal") op.amount = amount;
      if (has(w_, "even")) op.amount = "a_lot";
      if (!dir.empty() && op.kind == OpKind::kTranslate && (op.joint != "waist" || dir == "up" || dir == "down")) {
        if (op.direction != dir) op.amount = amount;
        op.direction = dir;
      }
    }
    return make(p.ops, latest_, "the last edit again, on motion_" + std::to_string(latest_));
  }
  return std::nullopt;
}

// ---- sides and moments -----------------------------------------------------------------------

// The joint and moment an action happens at.
Expected<std::pair<std::string, std::string>> Reader::action_moment(Action a) {
  switch (a) {
    case Action::kJump:
      return std::make_pair(std::string("waist"), std::string("highest"));
    case Action::kSquat:
      return std::make_pair(std::string("waist"), std::string("lowest"));
    case Action::kKick:
    case Action::kStep:
    case Action::kLand:
      return std::make_pair(joint_name(Part::kFoot, action_side(a)),
                            std::string(a == Action::kKick ? "highest" : "touches_ground"));
    case Action::kPunch:
    case Action::kWave:
      return std::make_pair(joint_name(Part::kHand, action_side(a)),
                            std::string(a == Action::kPunch ? "furthest_from_body" : "highest"));
    case Action::kNone:
      break;
  }
  return InvalidArgument("I did not understand which movement the instruction refers to.");
}

// The side an action is done with: the context says, else the limb that does it most in the motion.
Side Reader::action_side(Action a) {
  Side s = side_from_context(req_.context, a);
  if (s != Side::kUnknown) return s;
  const bool leg_action = a == Action::kKick || a == Action::kStep || a == Action::kLand;
  // "straighten the right arm when punching": the clause's own limb is the one that punches.
  if (Side said = leg_action ? said_leg_ : said_arm_; said != Side::kUnknown) return said;
  const Motion& m = s_.motion(latest_);
  const MotionAnalysis an(m, s_.body_height());
  const bool legs = a == Action::kKick || a == Action::kStep || a == Action::kLand;
  const int l = legs ? canonical::kLeftAnkle : canonical::kLeftWrist;
  const int r = legs ? canonical::kRightAnkle : canonical::kRightWrist;
  auto peak = [&](int j) {
    const int f = *an.moment_frame(j, legs ? "highest" : "furthest_from_body");
    return legs ? an.height_of(f, j) - an.lowest(j) : an.distance_from_body(f, j);
  };
  s = peak(l) > peak(r) ? Side::kLeft : Side::kRight;
  const std::string word = legs ? (a == Action::kKick ? "kick" : "step") : (a == Action::kPunch ? "punch" : "wave");
  const std::string note = "the " + word + " is done with " + std::string(s == Side::kLeft ? "the left" : "the right") +
                           (legs ? " leg" : " hand") + " (it reaches furthest in motion_" + std::to_string(latest_) +
                           "; the context did not say)";
  if (std::find(notes_.begin(), notes_.end(), note) == notes_.end()) notes_.push_back(note);
  return s;
}

// The hand (or foot) whose height changes most in the motion, for "the arm" when the context names none.
Side Reader::motion_side(Part part, const std::string& why, bool clear_only) {
  const Motion& m = s_.motion(latest_);
  const MotionAnalysis an(m, s_.body_height());
  const bool leg = leg_part(part);
  const int l = leg ? canonical::kLeftAnkle : canonical::kLeftWrist;
  const int r = leg ? canonical::kRightAnkle : canonical::kRightWrist;
  auto range = [&](int j) { return an.height_of(*an.moment_frame(j, "highest"), j) - an.lowest(j); };
  const double rl = range(l), rr = range(r);
  // Only a clear difference decides: one limb rising at least 1.5 times as much as the other.
  if (clear_only && std::max(rl, rr) < 1.5 * std::min(rl, rr)) return Side::kUnknown;
  const Side s = rl > rr ? Side::kLeft : Side::kRight;
  notes_.push_back(std::string(s == Side::kLeft ? "the left" : "the right") + (leg ? " leg" : " arm") + " is " + why +
                   " (it rises most in motion_" + std::to_string(latest_) + "; the context did not say which)");
  return s;
}

// The sides a part refers to: explicit, plural, the action's limb, the context's, or the motion's
// when the context talks about that limb (or is empty) without a side.
Status Reader::sides(const PartRef& p, Action action, std::vector<Side>* out) {
  out->clear();
  if (p.side == Side::kBoth) {
    *out = {Side::kLeft, Side::kRight};
    return Status();
  }
  if (p.side == Side::kLeft || p.side == Side::kRight) {
    *out = {p.side};
    return Status();
  }
  const bool leg = leg_part(p.part);
  Action a = action;
  // "just after the punch lands, pull the hand back": the limb of the time's action.
  const bool time_limb =
      when_.kind == When::kAction &&
      (leg ? when_.action == Action::kKick : when_.action == Action::kPunch || when_.action == Action::kWave);
  if (a == Action::kNone && time_limb) action = a = when_.action;
  if (a == Action::kNone) a = leg ? Action::kKick : Action::kPunch;
  const Side ctx = side_from_context(req_.context, a);
  if (ctx != Side::kUnknown && (action != Action::kNone || !req_.context.empty())) {
    *out = {ctx};
    return Status();
  }
  if (action != Action::kNone) {
    *out = {action_side(action)};
    return Status();
  }
  const auto c = normalize(tokenize(req_.context));
  const bool talks =
      req_.context.empty() || (leg ? has_any(c, {"leg", "legs", "foot", "feet", "knee", "kick", "kicks", "kicking"})
                                   : has_any(c, {"hand", "hands", "arm", "arms", "wave", "waves", "waving", "raises",
                                                 "raise", "punch", "punches", "fist", "elbow"}));
  // "the hand" in a punch, "the foot" in a kick: the limb that punches or kicks, as the times use it.
  const Move move = main_move(req_.context);
  if ((move == Move::kPunch && !leg) || (move == Move::kKick && leg)) {
    *out = {action_side(move == Move::kPunch ? Action::kPunch : Action::kKick)};
    return Status();
  }
  if (talks) {
    const Side s = motion_side(p.part, "the one that moves", true);
    if (s != Side::kUnknown) {
      *out = {s};
      return Status();
    }
  }
  // Sides from the motion, not a refusal (docs/NATURAL_LANGUAGE.md, "Sides from the motion"): with a
  // context that says what the motion is, the limb that moves most, named in the assumptions. With
  // no context and no clear difference, the side is asked for.
  if (!req_.context.empty()) {
    *out = {motion_side(p.part, "the one that moves most, so the one meant")};
    return Status();
  }
  const char* word = p.part == Part::kHand ? "hand" : leg ? "leg" : p.part == Part::kElbow ? "elbow" : "shoulder";
  return InvalidArgument(std::string("I did not understand which ") + word + " you mean; say \"left " + word +
                         "\" or \"right " + word + "\".");
}

Status Reader::single_time(TimeExpr* t, Action fallback) const {
  When wh = when_;
  if (wh.kind == When::kNone && fallback != Action::kNone) {
    wh.kind = When::kAction;
    wh.action = fallback;
  }
  switch (wh.kind) {
    case When::kNone:
      *t = global_time("entire_motion");
      return Status();
    case When::kGlobal:
      *t = global_time(wh.moment);
      return Status();
    case When::kFrame:
      t->fn = TimeFn::kAtFrame;
      t->frame = wh.frame;
      return Status();
    case When::kCurrent:
      t->fn = TimeFn::kCurrentFrame;
      return Status();
    case When::kJoint:
      *t = joint_time(wh.fn, wh.joint, wh.moment);
      t->occurrence = wh.occurrence;
      return Status();
    case When::kAction: {
      auto am = const_cast<Reader*>(this)->action_moment(wh.action);
      if (!am.ok()) return am.status();
      *t = joint_time(wh.fn, am->first, am->second);
      t->occurrence = wh.occurrence;
      return Status();
    }
  }
  return InvalidArgument("no time");
}

Status Reader::interval(TimeExpr* start, std::optional<TimeExpr>* end, Action fallback) const {
  When wh = when_;
  if (wh.kind == When::kNone && fallback != Action::kNone) {
    wh.kind = When::kAction;
    wh.action = fallback;
    wh.fn = TimeFn::kAsJoint;
  }
  end->reset();
  std::string joint, moment;
  switch (wh.kind) {
    case When::kNone:
      *start = global_time("entire_motion");
      return Status();
    case When::kGlobal:
      if (wh.moment == "start_of_motion") {
        *start = global_time("start_of_motion");
        *end = global_time("middle_of_motion");
      } else if (wh.moment == "end_of_motion") {
        *start = global_time("middle_of_motion");
        *end = global_time("end_of_motion");
      } else {
        *start = global_time(wh.moment);
      }
      return Status();
    case When::kFrame:
      start->fn = TimeFn::kAtFrame;
      start->frame = wh.frame;
      return Status();
    case When::kCurrent:
      start->fn = TimeFn::kCurrentFrame;
      return Status();
    case When::kJoint:
      joint = wh.joint;
      moment = wh.moment;
      break;
    case When::kAction: {
      auto am = const_cast<Reader*>(this)->action_moment(wh.action);
      if (!am.ok()) return am.status();
      joint = am->first;
      moment = am->second;
      break;
    }
  }
  if (wh.occurrence == "all") {
    // An interval has one start and one end (docs/MEO_LANGUAGE.md, "Repeated moments").
    return InvalidArgument(
        "I cannot change the speed of, pin or place a part at every occurrence at once: that edit spans one "
        "interval, so say which one, for example \"the second kick\".");
  }
  if (wh.fn == TimeFn::kAfterJoint) {
    *start = joint_time(TimeFn::kAfterJoint, joint, moment);
    *end = global_time("end_of_motion");
  } else if (wh.fn == TimeFn::kBeforeJoint) {
    *start = joint_time(TimeFn::kBeforeJoint, joint, moment);
    *end = joint_time(TimeFn::kWhenJoint, joint, moment);
  } else {
    *start = joint_time(TimeFn::kBeforeJoint, joint, moment);
    *end = joint_time(TimeFn::kAfterJoint, joint, moment);
  }
  start->occurrence = wh.occurrence;
  if (*end && (*end)->fn != TimeFn::kGlobalMoment) (*end)->occurrence = wh.occurrence;
  return Status();
}

// ---- stage 4: the program --------------------------------------------------------------------

Expected<std::vector<Op>> Reader::emit(const Frame& f) {
  if (!f.copied.empty()) return f.copied;
  said_arm_ = said_leg_ = Side::kUnknown;
  for (const PartRef& p : f.parts) {
    if (p.index < 0 || (p.side != Side::kLeft && p.side != Side::kRight)) continue;
    // "the standing knee": the limb that does not do the action; the action's own times keep its side.
    const size_t at = static_cast<size_t>(p.index);
    if (at > 0 && at <= f.words.size() &&
        is_any(f.words[at - 1], {"standing", "supporting", "support", "planted", "grounded", "base", "idle"}))
      continue;
    if (arm_part(p.part) && said_arm_ == Side::kUnknown) said_arm_ = p.side;
    if (leg_part(p.part) && said_leg_ == Side::kUnknown) said_leg_ = p.side;
  }
  when_ = f.when;
  amount_ = f.amount;
  std::vector<Op> ops;
  // emit_rotation tries emit_relation after the knee ("lift your knee to your chest" is the hip flexing).
  Status failed;
  for (auto stage : {&Reader::emit_bounce, &Reader::emit_arm_swing, &Reader::emit_speed, &Reader::emit_posture,
                     &Reader::emit_rotation, &Reader::emit_translation}) {
    auto done = (this->*stage)(f, &ops);
    if (!done.ok()) {
      failed = done.status();
      break;
    }
    if (*done) return ops;
  }
  // What the grammar's emitters do not read: changes named by a phase of the motion (rule_phases.cpp).
  ops.clear();
  auto phase = emit_hold(f, &ops);
  if (!phase.ok()) return phase.status();
  if (*phase) return ops;
  if (!failed.ok()) return failed;
  const auto named =
      std::find_if(f.parts.begin(), f.parts.end(), [](const PartRef& p) { return p.part != Part::kGround; });
  if (named != f.parts.end()) {
    return InvalidArgument("I did not understand what to do with the " + named->word +
                           "; say for example higher, lower, forward, back, out or in.");
  }
  return InvalidArgument("I did not understand \"" + req_.instruction +
                         "\"; name a body part and a change, for example \"raise your left hand\".");
}

Op Reader::op(OpKind kind, const std::string& joint, const std::string& dir) const {
  Op o;
  o.kind = kind;
  o.joint = joint;
  o.direction = dir;
  o.amount = amount_;
  return o;
}

}  // namespace detail

Expected<Translation> RuleTranslator::translate(const TranslationRequest& request) {
  if (request.session == nullptr) return InvalidArgument("RuleTranslator: the request has no session");
  if (request.session->motion_count() == 0) return InvalidArgument("RuleTranslator: the session has no motion");
  if (auto bad = detail::bad_note(request.instruction)) return *bad;
  detail::Reader reader(request);
  auto t = reader.read();
  // Two changes in one note: read clause by clause when that says more (notes_clauses.hpp).
  if (t.ok()) {
    if (auto by = detail::read_by_clauses(request, *t)) t = std::move(*by);
    if (t.ok() && t->kind == Translation::Kind::kNotUnderstood) {
      if (auto foreign = detail::foreign_note(request.instruction)) return *foreign;
      if (auto limb = detail::read_with_motion_limb(request)) return *limb;
      if (auto concept_read = detail::read_with_concepts(request)) return *concept_read;
      detail::suggest_phrasing(request.instruction, &*t);
    }
  }
  if (t.ok() && t->kind == Translation::Kind::kProgram) {
    Status s = program::validate_program(t->program);
    if (!s.ok()) return Status(StatusCode::kInternal, "RuleTranslator produced an invalid program: " + s.message());
  }
  return t;
}

LanguageLibraries probe_language_libraries() {
  LanguageLibraries l;
  l.hunspell = nlp::speller_ready(detail::grammar_words());
  l.snowball = nlp::stemmer_ready();
  l.wordnet = nlp::wordnet_ready();
  return l;
}

}  // namespace meo::llm
