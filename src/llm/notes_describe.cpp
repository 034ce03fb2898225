// The describe stage of the notes reader (docs/NATURAL_LANGUAGE.md, "The notes reader"): a note
// that says what the motion does wrong, or how a phase of it feels, becomes the change that fixes it.
#include "notes_describe.hpp"

#include <set>

#include "nlp/concepts.hpp"
#include "nlp/nlp.hpp"
#include "notes_negation.hpp"
#include "notes_posture.hpp"
#include "rule_reader.hpp"
#include "rule_words.hpp"

namespace meo::llm::detail {
namespace {

using Words = std::vector<std::string>;

// "bigger, but not too much": the negated excess limits the amount of the change before it.
bool hedged_amount(Words* w, std::vector<std::string>* said) {
  Words& x = *w;
  for (size_t i = 2; i + 2 < x.size(); ++i) {
    if (x[i] != "not" || !is_one_of(x[i + 1], {"too", "so"}) || !is_one_of(x[i + 2], {"much", "far", "many"})) continue;
    if (!is_one_of(x[i - 1], {"but", ","})) continue;
    size_t from = i - 1;
    if (from > 0 && x[from] == "but" && x[from - 1] == ",") --from;
    size_t to = i + 3;
    if (to < x.size() && x[to] == "though") ++to;
    if (to < x.size() && !clause_end(x[to])) continue;  // "but not too much of the arm": more to read
    const Words before(x.begin(), x.begin() + static_cast<long>(from));
    if (said) said->push_back("read \"" + join_all(x, from, to) + "\" as a limit on the change: \"slightly\"");
    x.erase(x.begin() + static_cast<long>(from), x.begin() + static_cast<long>(to));
    if (amount_of(before) != "slightly") x.insert(x.begin() + static_cast<long>(from), "slightly");
    return true;
  }
  return false;
}

// "beginning feels rushed": a phase of the clip that starts the note and is described is the time.
bool phase_subject(Words* w) {
  Words& x = *w;
  if (x.size() < 2 || !is_one_of(x[0], {"beginning", "start", "opening", "ending", "end", "middle", "finish"}))
    return false;
  if (!is_one_of(x[1], {"is", "are", "feels", "looks", "seems", "was", "gets", "goes", "drags", "rushes"}))
    return false;
  x.insert(x.begin(), "the");
  return true;
}

// "let it stay there a moment", "keep it up there a second": a state held for a short time is a
// pause where the motion is in that state ("linger there"); "once" the state is reached is then the
// moment the pause starts, not a while after it.
bool brief_stay(Words* w, std::vector<std::string>* said) {
  Words& x = *w;
  for (size_t i = 0; i < x.size(); ++i) {
    // "hold" is itself a pause ("hold it there for a second"): the grammar reads it as one.
    if (!is_one_of(x[i], {"stay", "stays", "remain", "remains", "rest", "keep", "wait", "sit", "hang"})) continue;
    for (size_t j = i + 2; j < x.size() && j <= i + 5; ++j) {
      if (clause_end(x[j - 1])) break;
      if (!is_one_of(x[j - 1], {"a", "one", "another"}) || !short_time_noun(x[j])) continue;
      bool there = false;
      for (size_t k = i + 1; k < j; ++k) there = there || x[k] == "there";
      size_t from = i;
      if (from >= 2 && x[from - 2] == "let" && is_one_of(x[from - 1], {"it", "him", "her", "them"})) from -= 2;
      if (said) said->push_back("read \"" + join_all(x, from, j + 1) + "\" as a pause there");
      x.erase(x.begin() + static_cast<long>(from), x.begin() + static_cast<long>(j + 1));
      x.insert(x.begin() + static_cast<long>(from), "linger");
      x.insert(x.begin() + static_cast<long>(from + 1), there ? "there" : "it");
      if (!x.empty() && x[0] == "once") x[0] = "when";
      return true;
    }
  }
  return false;
}

// "when the wave finishes", "once the bow is over": the movement the context says the clip is (its
// only action) ends with the clip, so its finish is the clip's end.
bool movement_finish(Words* w, std::vector<std::string>* said, const std::string& context) {
  Words& x = *w;
  std::set<std::string> ctx;
  for (const std::string& c : tokenize(context)) ctx.insert(nlp::stem(c));
  for (size_t i = 0; i + 3 < x.size(); ++i) {
    if (!is_one_of(x[i], {"when", "once", "after", "as"})) continue;
    size_t k = i + 1;
    if (is_one_of(x[k], {"the", "his", "her", "their"})) ++k;
    // The movement: an action word, or a word the context's own movement is named by ("the bow").
    const bool movement = action_of(x[k]) != Action::kNone || main_move(x[k]) != Move::kNone;
    if (k + 1 >= x.size() || !movement || !ctx.count(nlp::stem(x[k]))) continue;
    size_t e = k + 1;
    if (is_one_of(x[e], {"finishes", "ends", "stops", "completes", "finished", "ended", "stopped"})) {
      ++e;
    } else if (e + 1 < x.size() && is_one_of(x[e], {"is", "has"}) &&
               is_one_of(x[e + 1], {"over", "done", "finished", "complete", "ended"})) {
      e += 2;
    } else {
      continue;
    }
    // Only when the context names no other action and no count: a clip of kicks and punches, or of
    // two kicks, has more to finish.
    bool one = !has_any(tokenize(context), {"two", "three", "four", "five", "several", "many", "multiple", "twice",
                                            "series", "repeatedly"});
    for (const std::string& c : tokenize(context))
      one = one && (action_of(c) == Action::kNone || action_of(c) == action_of(x[k]));
    if (!one) continue;
    if (said) said->push_back("read \"" + join_all(x, i, e) + "\" as the end: the clip is that movement");
    x.erase(x.begin() + static_cast<long>(i), x.begin() + static_cast<long>(e));
    x.insert(x.begin() + static_cast<long>(i), {"at", "the", "end"});
    return true;
  }
  return false;
}

// "the arms are too much down in this dance", "higher in the arabesque": "in" the movement the
// context names is the motion itself, not the direction "in"; the phrase is taken out (an action,
// "during the jump", and "in the air" keep their times; the phases read the movement from the note
// as said).
bool movement_scope(Words* w, const std::string& context) {
  Words& x = *w;
  std::set<std::string> ctx;
  for (const std::string& c : tokenize(context)) ctx.insert(nlp::stem(c));
  for (size_t i = 0; i + 2 < x.size(); ++i) {
    if (!is_one_of(x[i], {"in", "during"}) || !is_one_of(x[i + 1], {"the", "this", "that", "his", "her", "a"}))
      continue;
    const std::string& m = x[i + 2];
    if (m.size() < 4 || m == "air" || !ctx.count(nlp::stem(m)) || action_of(m) != Action::kNone ||
        !find_parts(Words{m}).empty())
      continue;
    x.erase(x.begin() + static_cast<long>(i), x.begin() + static_cast<long>(i + 3));
    return true;
  }
  return false;
}

// "at the finish", "at the close", "at the outset": a noun that shares a WordNet sense with the end
// (end, ending, conclusion) or the beginning (beginning, start) is that phase of the clip.
bool phase_noun(Words* w, std::vector<std::string>* said) {
  Words& x = *w;
  for (size_t i = 0; i + 2 < x.size(); ++i) {
    if (!is_one_of(x[i], {"at", "by", "near", "towards", "toward"}) || x[i + 1] != "the") continue;
    const std::string& n = x[i + 2];
    if (n.size() < 4 || is_one_of(n, {"end", "ending", "start", "beginning", "middle", "top", "bottom"})) continue;
    const char* phase = nullptr;
    for (const nlp::Synset& s : nlp::synsets(n, nlp::Pos::kNoun, 4)) {
      for (const std::string& l : s.words) {
        if (is_one_of(l, {"end", "ending", "conclusion"})) phase = "end";
        if (is_one_of(l, {"beginning", "start", "commencement"})) phase = "start";
      }
      if (phase) break;
    }
    if (!phase) continue;
    if (said) said->push_back("read \"the " + n + "\" as \"the " + phase + "\" (WordNet)");
    x[i + 2] = phase;
    return true;
  }
  return false;
}

// The opposite of an adjective concept's reading ("higher" -> "lower"), or "".
std::string opposite_of(const std::string& reads) {
  for (const nlp::Concept& c : nlp::concepts())
    if (c.pos == nlp::Pos::kAdj && reads == c.reads && *c.opposite) return c.opposite;
  return "";
}

// "after the shot" on "a player ... shoots": a noun whose verb is the context's own movement names
// that movement, not the action the grammar would read in it (a shot is no punch); on a raise (a
// shot peaks with the hands up) it is the release, the raise's top (read_phase_time()).
bool own_movement_noun(Words* w, const std::string& context) {
  Words& x = *w;
  if (main_move(context) != Move::kRaise) return false;
  std::set<std::string> verbs;
  for (const std::string& c : tokenize(context))
    for (const std::string& b : nlp::base_forms(c, nlp::Pos::kVerb)) verbs.insert(b);
  for (size_t i = 1; i < x.size(); ++i) {
    if (x[i - 1] != "the" || action_of(x[i]) == Action::kNone || main_move(x[i] + " hand") == Move::kRaise) continue;
    bool own = false;
    for (const std::string& b : nlp::base_forms(x[i], nlp::Pos::kVerb)) own = own || (b != x[i] && verbs.count(b));
    if (!own) continue;
    x[i] = "release";
    return true;
  }
  return false;
}

}  // namespace

Words read_described_state(const Words& words, std::vector<std::string>* said) {
  Words x = words;
  if (!nlp::wordnet_ready() || x.empty() || says_no(x) || has_any(x, {"enough", "too"})) return x;
  // An order starts with a verb's base form ("keep the bow shallow").
  const auto vb = nlp::base_forms(x[0], nlp::Pos::kVerb);
  if (!vb.empty() && vb[0] == x[0] && !is_one_of(x[0], {"the", "his", "her"})) return x;
  for (size_t k = 1; k + 1 < x.size(); ++k) {
    if (!is_one_of(x[k], {"is", "are", "was", "were", "looks", "look", "seems", "seem", "feels", "feel"})) continue;
    size_t a = k + 1;
    while (a < x.size() && is_one_of(x[a], {"a", "bit", "little", "slightly", "quite", "rather", "very", "really",
                                            "kind", "of", "way", "much", "somewhat", "pretty"}))
      ++a;
    if (a >= x.size() || (a + 1 < x.size() && !clause_end(x[a + 1]))) continue;
    const std::string& adj = x[a];
    // The grammar's own states and notes ("low", "stiff") and the concepts' words read as they are.
    bool own = false;
    for (const PhraseRewrite& r : state_rewrites()) own = own || r.phrase == adj;
    for (const PhraseRewrite& r : note_rewrites()) own = own || r.phrase == adj;
    for (const nlp::Concept& c : nlp::concepts()) own = own || adj == c.reads;
    // The adjective itself ("highest" is a moment), in a clause that is no time ("when the hips are
    // highest").
    const auto base = nlp::base_forms(adj, nlp::Pos::kAdj);
    bool timed = false;
    for (size_t t = 0; t < k; ++t)
      timed = timed || is_one_of(x[t], {"when", "as", "while", "once", "until", "after", "before"});
    // The subject is a movement ("the bow", "his kicks"): its state is how far it goes.
    bool movement = false;
    for (size_t t = 0; t < k; ++t)
      movement = movement || action_of(x[t]) != Action::kNone || main_move(x[t]) != Move::kNone;
    if (own || timed || !movement || base.empty() || base[0] != adj) continue;
    const nlp::Meaning m = nlp::meaning_of(adj);
    const std::string fix = opposite_of(m.reads);
    if (fix.empty()) continue;
    if (said) said->push_back("read \"" + x[k] + " " + adj + "\" as a problem: \"" + fix + "\" (" + m.why + ")");
    x[a] = fix;
    return x;
  }
  return x;
}

bool short_time_noun(const std::string& word) {
  if (word.size() < 3) return false;
  for (const std::string& base : nlp::base_forms(word, nlp::Pos::kNoun)) {
    // The first sense only: "a bit" is an amount before it is a moment.
    std::vector<nlp::Synset> level = nlp::synsets(base, nlp::Pos::kNoun, 1);
    for (int depth = 0; depth < 3 && !level.empty(); ++depth) {
      std::vector<nlp::Synset> next;
      for (const nlp::Synset& s : level) {
        for (const auto& p : s.pointers) {
          if (p.symbol != "@") continue;
          nlp::Synset h = nlp::synset_at(p.pos, p.offset);
          for (const std::string& l : h.words)
            if (is_one_of(l, {"time_unit", "point_in_time", "time", "time_period"})) return true;
          next.push_back(std::move(h));
        }
      }
      level = std::move(next);
    }
  }
  return false;
}

Words read_described_motion(const Words& words, std::vector<std::string>* said, const std::string& context) {
  Words w = words;
  if (!nlp::wordnet_ready()) return w;
  w = read_described_posture(w, said, context);  // notes_posture.cpp
  phase_noun(&w, said);
  hedged_amount(&w, said);
  phase_subject(&w);
  movement_scope(&w, context);
  own_movement_noun(&w, context);
  brief_stay(&w, said);
  movement_finish(&w, said, context);
  return w;
}

}  // namespace meo::llm::detail
