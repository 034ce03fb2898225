// Conversation notes that step back in the session's history (notes_conversation.hpp;
// docs/NATURAL_LANGUAGE.md, "Two changes, negation, descriptions, follow-ups").
#include "notes_conversation.hpp"

#include <algorithm>

#include "meo/core/session/session.hpp"
#include "nlp/nlp.hpp"
#include "rule_words.hpp"

namespace meo::llm::detail {
namespace {

using Words = std::vector<std::string>;

int latest(const TranslationRequest& req) { return req.from >= 0 ? req.from : req.session->motion_count() - 1; }

bool speed_only(const program::Program& p) {
  return !p.ops.empty() && std::all_of(p.ops.begin(), p.ops.end(),
                                       [](const program::Op& o) { return o.kind == program::OpKind::kChangeSpeed; });
}

}  // namespace

std::optional<Translation> restore_speed(const TranslationRequest& req) {
  const Words w = tokenize(req.instruction);
  // Only the words of such a request: an aspect (the speed), where to go (back, original) and filler.
  const bool only = std::all_of(w.begin(), w.end(), [](const std::string& x) {
    return is_one_of(x, {"nah",    "no",   "nope",  "go",     "back",   "to", "the",  "original", "normal", "usual",
                         "speed",  "pace", "tempo", "timing", "please", "it", "its",  "put",      "reset",  "restore",
                         "return", "how",  "was",   "as",     "before", "ok", "okay", "actually", "i",      "think",
                         "lets",   "let",  "s",     "just",   ",",      "um", "hmm",  "set",      "old"});
  });
  const bool aspect = has_any(w, {"speed", "pace", "tempo", "timing"});
  const bool back = has_any(w, {"back", "reset", "restore", "return"}) &&
                    has_any(w, {"original", "normal", "usual", "before", "was", "old", "reset"});
  if (!only || !aspect || !back || req.session == nullptr) return std::nullopt;
  const Session& s = *req.session;
  int target = -1;
  for (int i = latest(req); i >= 1; i = s.entry(i).loaded_from) {
    const SessionEntry& e = s.entry(i);
    if (!e.ir || !speed_only(*e.ir)) break;
    target = e.loaded_from;
  }
  if (target < 0) return std::nullopt;
  Translation t;
  t.kind = Translation::Kind::kRestore;
  t.restore = target;
  t.undo = true;
  t.message = "undo the speed changes: back to motion_" + std::to_string(target);
  t.assumptions.push_back("\"the original speed\": the edits since motion_" + std::to_string(target) +
                          " only changed the speed, so they are undone");
  return t;
}

std::optional<TranslationRequest> branch_from_original(const TranslationRequest& req, std::string* note) {
  if (req.session == nullptr || latest(req) < 1) return std::nullopt;
  const Words w = tokenize(req.instruction);
  size_t i = 0;
  while (i < w.size() && is_one_of(w[i], {"no", "nah", "ok", "okay", "actually", ",", "lets", "let", "s", "hmm"})) ++i;
  // "go back to" / "start from" / "start over from" / "from", then "the original" or "the first one".
  if (i + 1 < w.size() && is_one_of(w[i], {"go", "get", "start", "come"})) ++i;
  if (i < w.size() && is_one_of(w[i], {"back", "over"})) ++i;
  if (i >= w.size() || !is_one_of(w[i], {"to", "from", "with"})) return std::nullopt;
  ++i;
  if (i < w.size() && w[i] == "the") ++i;
  if (i >= w.size()) return std::nullopt;
  const bool first = w[i] == "first" && i + 1 < w.size() && is_one_of(w[i + 1], {"one", "version", "take", "motion"});
  if (!first && w[i] != "original") return std::nullopt;
  i += first ? 2 : 1;
  if (i < w.size() && is_one_of(w[i], {"one", "version", "take", "motion", "clip"})) ++i;
  while (i < w.size() && is_one_of(w[i], {",", "and", "then", "but"})) ++i;
  if (i >= w.size()) return std::nullopt;
  TranslationRequest r = req;
  Words rest(w.begin() + static_cast<long>(i), w.end());
  r.instruction.clear();
  for (const auto& x : rest) r.instruction += (r.instruction.empty() ? "" : " ") + x;
  r.from = 0;
  *note = "\"" + std::string(first ? "the first one" : "the original") +
          "\" is motion_0, the motion before any edit: the change is made from it";
  return r;
}

bool orders_own_change(const std::vector<std::string>& words) {
  size_t i = 0;
  while (i < words.size() && is_one_of(words[i], {"ok", "okay", "and", "now", "also", "then", "please", ","})) ++i;
  if (i + 1 >= words.size() || !is_one_of(words[i + 1], {"the", "his", "her", "their", "your", "its", "that"}))
    return false;
  const std::string& verb = words[i];
  // A side or a part said first ("right hand too", "hand it over") names, it orders nothing.
  // "do the left hand too", "try the other arm": a verb that stands for the last change orders none.
  if (is_one_of(verb, {"left", "right", "both", "other", "do", "try", "repeat", "same", "use"}) ||
      !find_parts({verb}).empty())
    return false;
  return !nlp::base_forms(verb, nlp::Pos::kVerb).empty();
}

}  // namespace meo::llm::detail
