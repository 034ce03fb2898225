// A description rewritten as the change it asks (rule_text.hpp; docs/NATURAL_LANGUAGE.md, "How an
// instruction is read"): states after a copula and descriptive notes, and the opposite of an overdone move.
#include <algorithm>

#include "rule_text.hpp"

namespace meo::llm::detail {

namespace {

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

}  // namespace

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

}  // namespace meo::llm::detail
