// Bad input and refusals with a suggested phrasing (docs/NATURAL_LANGUAGE.md, "Bad input and refusals").
#include "notes_refusal.hpp"

#include <algorithm>
#include <cctype>

#include "nlp/concepts.hpp"
#include "nlp/nlp.hpp"
#include "notes_tokens.hpp"
#include "rule_reader.hpp"
#include "rule_words.hpp"

namespace meo::llm::detail {
namespace {

constexpr size_t kMaxNote = 2000;

Translation refuse(const std::string& why) {
  Translation t;
  t.kind = Translation::Kind::kNotUnderstood;
  t.message = why;
  return t;
}

// The change a word asks for, as the grammar says it ("higher", "bend", ...), or "".
std::string change_word(const std::string& x) {
  static const char* const kChanges[] = {"higher", "lower",  "faster",     "slower", "further", "forward", "back",
                                         "wider",  "closer", "straighter", "up",     "down",    "out",     "in",
                                         "high",   "low",    "far",        "deep",   "deeper"};
  for (const char* c : kChanges)
    if (x == c) return x;
  const nlp::Meaning m = nlp::meaning_of(x);
  if (m.reads == "higher" || m.reads == "lower" || m.reads == "faster" || m.reads == "slower" || m.reads == "wider")
    return m.reads;
  if (m.reads == "raise") return "higher";
  if (m.reads == "bend" || m.reads == "straighten") return m.reads;
  // A description the reader rewrites into a bend ("stiff", "rigid" -> bend).
  for (const PhraseRewrite& r : note_rewrites())
    if (x == r.phrase && (r.canonical == std::string("bend") || r.canonical == std::string("straighten")))
      return r.canonical;
  return "";
}

}  // namespace

std::optional<Translation> bad_note(const std::string& note) {
  if (note.size() > kMaxNote) {
    return refuse("The note is " + std::to_string(note.size()) +
                  " characters long; the rule translator reads notes of up to 2000 characters: say the change in "
                  "a sentence or two, for example \"kick higher\".");
  }
  for (char c0 : note) {
    const unsigned char c = static_cast<unsigned char>(c0);
    if ((c < 0x20 && c != '\t' && c != '\n' && c != '\r') || c == 0x7f)
      return refuse("The note holds control characters; write it as plain text, for example \"kick higher\".");
  }
  return std::nullopt;
}

std::optional<Translation> foreign_note(const std::string& note) {
  if (!nlp::speller_ready(grammar_words())) return std::nullopt;
  int words = 0, english = 0;
  for (const std::string& w : tokenize(note)) {
    if (w.size() < 2 || !std::isalpha(static_cast<unsigned char>(w[0]))) continue;
    ++words;
    english += nlp::spelled_right(w) || known_word(w) ? 1 : 0;
  }
  // Letters outside a-z ("más", "öfter") with few English words, or very few English words at all.
  bool accented = false;
  for (char c : note) accented = accented || static_cast<unsigned char>(c) >= 0x80;
  if (words >= 3 && (3 * english < words || (accented && 2 * english < words))) {
    return refuse("The note does not look like English (hunspell knows " + std::to_string(english) + " of its " +
                  std::to_string(words) +
                  " words); the rule translator reads English, for example \"kick higher\"; for other languages use "
                  "an LLM translator (--llm).");
  }
  return std::nullopt;
}

void suggest_phrasing(const std::string& note, Translation* refusal) {
  const std::string generic = "; name a body part and a change, for example \"raise your left hand\".";
  const size_t at = refusal->message.find(generic);
  if (at == std::string::npos || note.size() > kMaxNote) return;
  const Words w = tokenize(note);
  const auto parts = find_parts(w);
  std::string change;
  for (const std::string& x : w) {
    if (change.empty() && x.size() >= 2) change = change_word(x);
  }
  std::string part = parts.empty() ? "" : parts.front().word;
  const Action a = first_action(w);
  std::string example;
  if (!part.empty() && !change.empty())
    example =
        (change == "bend" || change == "straighten" ? change + " the " + part : "move the " + part + " " + change);
  else if (!part.empty())
    example = "raise the " + part + " higher";
  else if (change == "bend" || change == "straighten")
    example = change + " the knees";
  else if (!change.empty())
    example = (a != Action::kNone ? "make the movement " : "move the arms ") + change;
  if (example.empty()) return;
  refusal->message = refusal->message.substr(0, at) + "; name a body part and a change, for example \"" + example +
                     "\" or \"raise your left hand\".";
}

std::optional<Translation> read_with_motion_limb(const TranslationRequest& req) {
  std::string limb = main_limb(req.context);
  const Words w = tokenize(req.instruction);
  if (!find_parts(w).empty() || req.instruction.size() > 200) return std::nullopt;
  bool change = false, joint_change = false;
  for (const std::string& x : w) {
    const std::string c = change_word(x);
    change = change || !c.empty();
    joint_change = joint_change || c == "bend" || c == "straighten";
  }
  // "dribble lower" on "a player dribbles a basketball": a prop of the context (WordNet: held in the
  // hand) is moved by the hand.
  for (const std::string& c : tokenize(req.context))
    if (limb.empty() && c.size() > 3 && nlp::meaning_of(c, true).reads == "hand") limb = "hand";
  // A gait is carried by the legs: "too stiff", "bend more" with no part there are the knees.
  if (limb.empty() && joint_change && gait_context(req.context)) limb = "knees";
  // A bow bends at the back: "don't bend so far" there straightens the back, not the bow.
  if (limb == "bow" && joint_change) limb = "back";
  if (limb.empty() || !change) return std::nullopt;
  TranslationRequest r = req;
  r.instruction += limb == "back" ? std::string(" the back") : " with the " + limb;
  Reader reader(r);
  auto t = reader.read();
  if (!t.ok() || t->kind != Translation::Kind::kProgram) return std::nullopt;
  const std::string note =
      "the note names no body part: the " + limb + " of what the motion does (\"" + req.context + "\")";
  t->assumptions.push_back(note);
  t->message += "; " + note;
  return *t;
}

std::optional<Translation> read_with_concepts(const TranslationRequest& req) {
  Words w = tokenize(req.instruction);
  if (find_parts(w).empty() || w.size() > 24) return std::nullopt;
  std::vector<std::string> said;
  for (std::string& x : w) {
    // The grammar's general verbs ("move", "fix") have their own readings; they are not changes.
    if (x.size() < 4 || !find_parts({x}).empty() || keeps_its_word(x) || action_of(x) != Action::kNone ||
        is_one_of(x, {"move", "fix", "bring", "place", "keep", "hold", "push", "pull"}))
      continue;
    // Nor are the descriptions the reader reads on its own ("sliding": keep the foot planted).
    const auto described = [&](const std::vector<PhraseRewrite>& table) {
      return std::any_of(table.begin(), table.end(), [&](const PhraseRewrite& p) { return x == p.phrase; });
    };
    if (described(note_rewrites()) || described(state_rewrites())) continue;
    const nlp::Meaning m = nlp::meaning_of(x);
    if (m.reads == x || !is_one_of(m.reads, {"bend", "straighten", "raise", "lower", "higher", "hunch"})) continue;
    said.push_back("read \"" + x + "\" as \"" + m.reads + "\" (" + m.why + ")");
    x = m.reads;
  }
  if (said.empty()) return std::nullopt;
  TranslationRequest r = req;
  r.instruction.clear();
  for (const std::string& x : w) r.instruction += (r.instruction.empty() ? "" : " ") + x;
  Reader reader(r);
  auto t = reader.read();
  if (!t.ok() || t->kind != Translation::Kind::kProgram) return std::nullopt;
  t->assumptions.insert(t->assumptions.begin(), said.begin(), said.end());
  for (const std::string& n : said) t->message += "; " + n;
  return *t;
}

}  // namespace meo::llm::detail
