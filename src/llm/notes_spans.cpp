// How long a movement takes, said of the movement (notes_spans.hpp; docs/NATURAL_LANGUAGE.md, "The
// notes reader").
#include "notes_spans.hpp"

#include <algorithm>

#include "nlp/concepts.hpp"
#include "nlp/nlp.hpp"
#include "rule_words.hpp"

namespace meo::llm::detail {
namespace {

using Words = std::vector<std::string>;

std::string joined(const Words& w, size_t a, size_t b) {
  std::string out;
  for (size_t i = a; i < b && i < w.size(); ++i) out += (out.empty() ? "" : " ") + w[i];
  return out;
}

bool ing_form(const std::string& x) { return x.size() > 4 && x.compare(x.size() - 3, 3, "ing") == 0; }

bool ends_clause(const std::string& x) { return is_one_of(x, {",", "and", "but", "then"}); }

// The action a word names ("kick", "wave"), or one the context names with the same stem ("jete").
Action named_action(const std::string& x) { return action_of(x); }

void draw_out(Words* words, std::vector<std::string>* said) {
  Words& x = *words;
  for (size_t i = 0; i + 2 < x.size(); ++i) {
    // The particle verbs of duration: drawn out is longer, tightened up shorter.
    const bool longer = is_one_of(x[i], {"draw", "draws", "drag", "drags", "stretch", "stretches"});
    if (!longer && !is_one_of(x[i], {"tighten", "tightens"})) continue;
    const std::string particle = longer ? "out" : "up";
    size_t j = i + 2;
    while (j < x.size() && j <= i + 5 && x[j] != particle && !ends_clause(x[j])) ++j;
    if (j >= x.size() || x[j] != particle) continue;
    const Words between(x.begin() + static_cast<long>(i + 1), x.begin() + static_cast<long>(j));
    if (!find_parts(between).empty()) continue;  // "stretch the arm out": a reach
    const std::string speed = longer ? "slower" : "faster";
    Words read = {speed};
    for (const std::string& b : between)
      if (named_action(b) != Action::kNone) read = {"make", "the", b, speed};
    if (said) said->push_back("read \"" + joined(x, i, j + 1) + "\" as \"" + joined(read, 0, read.size()) + "\"");
    x.erase(x.begin() + static_cast<long>(i), x.begin() + static_cast<long>(j + 1));
    x.insert(x.begin() + static_cast<long>(i), read.begin(), read.end());
  }
}

// +1 for a movement up, -1 for one down, 0 for neither, from the phrase's words.
int movement_way(const Words& phrase) {
  if (std::find(phrase.begin(), phrase.end(), "up") != phrase.end()) return 1;
  if (std::find(phrase.begin(), phrase.end(), "down") != phrase.end()) return -1;
  for (const std::string& p : phrase) {
    const auto bases = nlp::base_forms(p, nlp::Pos::kVerb);
    const std::string c = nlp::meaning_of(bases.empty() ? p : bases[0]).reads;
    if (c == "raise" || c == "higher") return 1;
    if (c == "lower" || c == "drop") return -1;
  }
  return 0;
}

void slower_movement(Words* words, std::vector<std::string>* said) {
  Words& x = *words;
  for (size_t i = 0; i + 1 < x.size(); ++i) {
    if (x[i] != "slower") continue;
    size_t k = i + 1;
    const bool to = x[k] == "to";
    if (to) ++k;
    if (k >= x.size() || (!to && !ing_form(x[k])) || nlp::base_forms(x[k], nlp::Pos::kVerb).empty()) continue;
    size_t end = k;
    while (end < x.size() && !ends_clause(x[end])) ++end;
    const Words phrase(x.begin() + static_cast<long>(k), x.begin() + static_cast<long>(end));
    const int way = movement_way(phrase);
    Words read = {"slower"};
    if (way != 0) read.insert(read.end(), {"on", "the", "way", way > 0 ? "up" : "down"});
    const size_t from = i > 0 && x[i - 1] == "take" ? i - 1 : i;
    if (said) said->push_back("read \"" + joined(x, from, end) + "\" as \"" + joined(read, 0, read.size()) + "\"");
    x.erase(x.begin() + static_cast<long>(from), x.begin() + static_cast<long>(end));
    x.insert(x.begin() + static_cast<long>(from), read.begin(), read.end());
  }
}

void finish_time(Words* words, const Words& context, std::vector<std::string>* said) {
  Words& x = *words;
  for (size_t i = 0; i + 2 < x.size(); ++i) {
    if (!is_one_of(x[i], {"when", "once", "as", "after"})) continue;
    size_t k = i + 1;
    if (is_one_of(x[k], {"the", "his", "her", "its"})) ++k;
    if (k + 1 >= x.size() || named_action(x[k]) == Action::kNone) continue;
    size_t e = k + 1;
    if (is_one_of(x[e], {"is", "has", "gets"}) && e + 1 < x.size()) ++e;
    if (!is_one_of(x[e], {"finishes", "ends", "stops", "completes", "over", "done", "finished", "ended", "complete",
                          "finish", "end", "stop"}))
      continue;
    const Action a = named_action(x[k]);
    const bool contexts_move =
        std::any_of(context.begin(), context.end(), [&](const std::string& c) { return action_of(c) == a; });
    const Words read = contexts_move ? Words{"at", "the", "end"} : Words{"after", "the", x[k]};
    if (said)
      said->push_back("read \"" + joined(x, i, e + 1) + "\" as \"" + joined(read, 0, read.size()) + "\"" +
                      (contexts_move ? " (the motion is that movement)" : ""));
    x.erase(x.begin() + static_cast<long>(i), x.begin() + static_cast<long>(e + 1));
    x.insert(x.begin() + static_cast<long>(i), read.begin(), read.end());
  }
}

// "at the peak of the jete" on "a dancer does ... a turning jete": a movement the context names that
// the grammar has no action for peaks where the body is highest, the peak the grammar reads alone.
void peak_of_movement(Words* words, const Words& context, std::vector<std::string>* said) {
  Words& x = *words;
  for (size_t i = 0; i + 3 < x.size(); ++i) {
    if (!is_one_of(x[i], {"peak", "top", "height", "apex", "highest"}) || x[i + 1] != "of") continue;
    size_t k = i + 2;
    if (is_one_of(x[k], {"the", "his", "her", "its", "that"})) ++k;
    if (k >= x.size() || named_action(x[k]) != Action::kNone || !find_parts({x[k]}).empty()) continue;
    if (std::find(context.begin(), context.end(), x[k]) == context.end()) continue;
    if (said)
      said->push_back("read \"" + joined(x, i, k + 1) + "\" as \"" + x[i] +
                      "\": the body's highest (the context's movement)");
    x.erase(x.begin() + static_cast<long>(i + 1), x.begin() + static_cast<long>(k + 1));
    if (is_one_of(x[i], {"height", "apex"})) x[i] = "peak";  // the word the grammar reads as the top
  }
}

// "make the crouch before take off slower": the time after an action noun only says which one it is
// (the crouch is before the take off); the speed change is the action's own.
void which_action(Words* words, std::vector<std::string>* said) {
  Words& x = *words;
  for (size_t i = 0; i + 3 < x.size(); ++i) {
    if (x[i] != "the" || named_action(x[i + 1]) == Action::kNone || !is_one_of(x[i + 2], {"before", "after"})) continue;
    size_t e = i + 3;
    while (e < x.size() && !is_one_of(x[e], {"slower", "faster"}) && !ends_clause(x[e]) && e < i + 7) ++e;
    if (e >= x.size() || !is_one_of(x[e], {"slower", "faster"})) continue;
    if (said) said->push_back("read \"" + joined(x, i, e) + "\" as \"the " + x[i + 1] + "\" (the time says which one)");
    x.erase(x.begin() + static_cast<long>(i + 2), x.begin() + static_cast<long>(e));
  }
}

}  // namespace

Words read_spans(const Words& w, const Words& context, std::vector<std::string>* said) {
  Words out = w;
  // "wave for longer": "for" makes "longer" a time, the movement lasting longer, so slower; a state
  // held for longer ("hold the pose for longer") is a pause, read_stay_longer()'s.
  const bool holds = std::any_of(out.begin(), out.end(), [](const std::string& x) {
    return is_one_of(x, {"hold", "holds", "stay", "stays", "remain", "remains", "keep", "keeps", "pause", "freeze",
                         "hang", "hangs", "linger", "float", "floats"});
  });
  for (size_t i = 0; i + 1 < out.size() && !holds; ++i) {
    if (out[i] != "for" || out[i + 1] != "longer") continue;
    if (said) said->push_back("read \"for longer\" as \"slower\"");
    out.erase(out.begin() + static_cast<long>(i));
    out[i] = "slower";
  }
  draw_out(&out, said);
  slower_movement(&out, said);
  finish_time(&out, context, said);
  peak_of_movement(&out, context, said);
  which_action(&out, said);
  return out;
}

}  // namespace meo::llm::detail
