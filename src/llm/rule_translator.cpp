// The RuleTranslator (docs/NATURAL_LANGUAGE.md, "How an instruction is read"): the Reader's constructor, read()
// (the stages of rule_reader.hpp in order) and the small helpers they share. The stages: rule_clauses.cpp,
// rule_frames.cpp, rule_history.cpp, rule_sides.cpp, rule_emit.cpp; the vocabulary: rule_words.cpp.
#include "meo/llm/rule_translator.hpp"

#include <algorithm>

#include "meo/core/program/validator.hpp"
#include "nlp/nlp.hpp"
#include "notes_balance.hpp"
#include "notes_clauses.hpp"
#include "notes_conversation.hpp"
#include "notes_describe.hpp"
#include "notes_duration.hpp"
#include "notes_extremes.hpp"
#include "notes_fallback.hpp"
#include "notes_levels.hpp"
#include "notes_negation.hpp"
#include "notes_nominal.hpp"
#include "notes_parse.hpp"
#include "notes_path.hpp"
#include "notes_props.hpp"
#include "notes_reasons.hpp"
#include "notes_refusal.hpp"
#include "notes_spans.hpp"
#include "notes_stoop.hpp"
#include "notes_tokens.hpp"
#include "notes_windup.hpp"
#include "rule_reader.hpp"
#include "rule_text.hpp"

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
  // Before the verbs are read: the writer's reasons, the wind-up's length, a stoop's degree.
  raw_ = drop_reasons(raw_, &notes_);                             // notes_reasons.hpp
  raw_ = read_windup_length(raw_, tokenize(r.context), &notes_);  // notes_windup.hpp
  raw_ = read_levels(read_balance(read_stoop_degree(raw_, &notes_), &notes_), &notes_);
  raw_ = read_nominal_joint(raw_, &notes_);                 // notes_nominal.hpp  // notes_stoop.hpp
  const Words state = read_described_state(raw_, &notes_);  // before tokens (notes_describe.cpp)
  const Words props =
      read_path_speed(read_props(read_tokens(read_parse(state, &notes_), &notes_, tokenize(r.context)), &notes_),
                      tokenize(r.context), &notes_);
  const Words described = read_description(read_described_motion(props, &notes_, r.context), &notes_);
  raw_ = read_negation(read_speed_nouns(read_spans(described, tokenize(r.context), &notes_), &notes_), &notes_);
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
    // "waving hand is too low, ...": a verb right before a body part, in a clause that says "is", is
    // a participle describing the part, not an order's verb.
    const Words& fw = frames[i].words;
    const bool participle = fw.size() > 1 && !find_parts({fw[1]}).empty();
    const bool says_what = !fw.empty() && (!is_verb(fw[0]) || participle) &&
                           has_any(frames[i].words, {"is", "are", "looks", "seems", "feels", "was"}) &&
                           i + 1 < frames.size() && frames[i + 1].pronoun && !frames[i].parts.empty();
    auto r = resolve(std::move(frames[i]));
    if (!r.ok()) return not_understood(r.status().message());
    if (says_what) continue;
    const std::string occurrence = r->when.occurrence;
    auto o = emit(*r);
    if (!o.ok()) return not_understood(o.status().message());
    if (r->copied.empty()) place_at_phase(*r, &*o);
    if (plural_action_on_both_sides(r->words, req_.context, r->action)) own_side_times(&*o);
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
  drop_repeated_ops(&ops);  // one change asked twice is one edit (notes_clauses.hpp)
  return make(ops, latest_, explain(ops));
}

}  // namespace detail

Expected<Translation> RuleTranslator::translate(const TranslationRequest& request) {
  if (request.session == nullptr) return InvalidArgument("RuleTranslator: the request has no session");
  if (request.session->motion_count() == 0) return InvalidArgument("RuleTranslator: the session has no motion");
  if (auto bad = detail::bad_note(request.instruction)) return *bad;
  // The conversation stepping back: the speed undone, or a change asked of motion_0 (notes_conversation.hpp).
  if (auto restore = detail::restore_speed(request)) return *restore;
  std::string branch;
  if (auto from = detail::branch_from_original(request, &branch)) {
    auto t = translate(*from);
    if (t.ok()) t->assumptions.insert(t->assumptions.begin(), branch);
    if (t.ok() && t->kind == Translation::Kind::kProgram) t->message += "; " + branch;
    return t;
  }
  detail::Reader reader(request);
  auto t = reader.read();
  // Two changes in one note: read clause by clause when that says more (notes_clauses.hpp).
  if (t.ok()) {
    if (auto by = detail::read_by_clauses(request, *t)) t = std::move(*by);
    if (t.ok() && t->kind == Translation::Kind::kNotUnderstood) {
      if (auto foreign = detail::foreign_note(request.instruction)) return *foreign;
      if (auto limb = detail::read_with_motion_limb(request)) return *limb;
      if (auto concept_read = detail::read_with_concepts(request)) return *concept_read;
      if (auto bare = detail::read_bare_degree(request)) return *bare;  // notes_extremes.hpp
      if (auto best = detail::read_best_guess(request)) return *best;   // notes_fallback.hpp
      detail::suggest_phrasing(request.instruction, &*t);
    }
  }
  if (t.ok() && t->kind == Translation::Kind::kProgram) {
    // "hold it for 2 seconds": the pause's length said in seconds is its amount (notes_duration.hpp).
    if (auto said = detail::size_pause_by_seconds(request.instruction, &t->program.ops); !said.empty())
      t->assumptions.push_back(said);
    // A reading the MEO language cannot hold is no edit: the note is refused with what was wrong,
    // and the session is untouched (a translator bug still, but never an error for the user).
    Status s = program::validate_program(t->program);
    if (!s.ok()) {
      Translation refused;
      refused.kind = Translation::Kind::kNotUnderstood;
      refused.message = "I could not make a valid edit of this note (" + s.message() +
                        "); say it another way, for example \"move the right hand down\".";
      return refused;
    }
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
