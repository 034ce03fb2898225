// Word-level pieces of the RuleTranslator: tokens, body parts, sides, amounts, actions, and what a
// context string says about which limb performs an action. Private to src/llm.
#pragma once

#include <functional>
#include <initializer_list>
#include <optional>
#include <string>
#include <vector>

namespace meo::llm::detail {

// Lower-case words; commas kept as "," tokens; other punctuation dropped; "don't" -> "dont".
std::vector<std::string> tokenize(const std::string& text);

// `words` with each clause (between ",", "and", "but", "then", which are kept) passed through
// `rewrite`, which may change it in place: the walk the stages that rewrite one clause share.
std::vector<std::string> rewrite_each_clause(const std::vector<std::string>& words,
                                             const std::function<void(std::vector<std::string>&)>& rewrite);

// Whether the word x is one of `words`.
inline bool is_one_of(const std::string& x, std::initializer_list<const char*> words) {
  for (const char* w : words)
    if (x == w) return true;
  return false;
}
bool has(const std::vector<std::string>& w, const std::string& word);
bool has_any(const std::vector<std::string>& w, std::initializer_list<const char*> words);
// A run of consecutive words ("to the side").
bool has_phrase(const std::vector<std::string>& w, const std::string& phrase);
// Index of the first word of `words` in w at or after `from`, or -1.
int find_any(const std::vector<std::string>& w, std::initializer_list<const char*> words, size_t from = 0);

enum class Part { kNone, kHand, kFoot, kKnee, kElbow, kShoulder, kHip, kHead, kChest, kWaist, kGround };
// kOther: "the other hand" (the side not doing it in the context or the last edit); kActing: "the
// kicking leg", "the raised arm" (the side the context or the motion says does it).
enum class Side { kUnknown, kLeft, kRight, kBoth, kOther, kActing };

struct PartRef {
  Part part = Part::kNone;
  Side side = Side::kUnknown;
  bool plural = false;
  int index = -1;    // word index (-1: resolved from the context or the history, not said)
  std::string word;  // the word said ("arm", "hand", ...)
};

// Body parts in order of appearance.
std::vector<PartRef> find_parts(const std::vector<std::string>& w);

// slightly / normal / a_lot from intensity words ("a bit", "way", "even", ...).
std::string amount_of(const std::vector<std::string>& w);

// Actions whose moment a time phrase or an edit refers to.
enum class Action { kNone, kKick, kPunch, kJump, kLand, kStep, kSquat, kWave };
Action action_of(const std::string& word);
Action first_action(const std::vector<std::string>& w, size_t from = 0, size_t to = std::string::npos);

// Which side performs `action` according to the context ("a person kicks with the right leg").
Side side_from_context(const std::string& context, Action action);
// Whether the context has both sides do the action ("a right then a left punch", "punches with
// both hands", "kicks with the left and the right leg").
bool context_names_both_sides(const std::string& context, Action action);
// "the punches are too high" on "a right then a left punch": the action said in the plural in `w`,
// where the context has each side do one, is both sides'.
bool plural_action_on_both_sides(const std::vector<std::string>& w, const std::string& context, Action action);

// Whether the side word at `i` names the leg the body stands on: "on the right leg", "balances on
// her left foot" (the body's weight is "on" that leg, so the movement is done with the other one).
bool support_side(const std::vector<std::string>& w, size_t i);

// The shared vocabulary (docs/NATURAL_LANGUAGE.md, "How an instruction is read"): phrases people use rewritten to
// the words the grammar reads, and how a limb word with a direction word maps to an anatomical
// rotation. The grammar reads these tables and src/llm/prompt.cpp prints them into the LLM prompt.
struct PhraseRewrite {
  const char* phrase;     // "as soon as"
  const char* canonical;  // "when" ("" drops the phrase)
  const char* note;       // for the prompt: what it means in MEO terms ("" = not shown)
};
const std::vector<PhraseRewrite>& phrase_rewrites();
// Descriptive notes ("too stiff" -> "bend"): the fix for what the sentence says is wrong. The reader
// applies them only to a sentence that asks for no change of its own.
const std::vector<PhraseRewrite>& note_rewrites();
// States said after a copula ("the kick is low" -> "higher"), applied like the notes.
const std::vector<PhraseRewrite>& state_rewrites();
struct LimbDirection {
  const char* limb;       // "arm" / "leg" (the word the user said, not hand / foot)
  const char* word;       // canonical direction word after the rewrites: forward, sideways, ...
  const char* joint;      // "shoulder" / "hip"
  const char* direction;  // flex / extend / abduct / adduct
};
const std::vector<LimbDirection>& limb_directions();
// Applies phrase_rewrites() (longest phrase first at each position); drops a leading "and" / "then" / "so".
std::vector<std::string> normalize(const std::vector<std::string>& w);

// Spelling tolerance (docs/NATURAL_LANGUAGE.md, "Misspellings"): every word the translator
// reads, from the tables above and the grammar's own word lists, plus common English words.
bool known_word(const std::string& word);
// The grammar's own vocabulary (not the common English words), sorted; and whether a word is one of
// them or one of them with an ending ("lifts", "raised").
const std::vector<std::string>& grammar_words();
bool grammar_form(const std::string& word);
struct SpellingFix {
  std::string said;  // "sholder"
  std::string read;  // "shoulder"
};
// Replaces each unknown all-letter token of 4+ letters by the one known word of 4+ letters within
// Damerau-Levenshtein distance 1; none or several: the token stays. Known words, numbers and names
// ("motion_1") never change. Each replacement is appended to `fixes`.
std::vector<std::string> correct_spelling(const std::vector<std::string>& w, std::vector<SpellingFix>* fixes);

// "left_" / "right_" + joint, for a part on one side.
std::string joint_name(Part part, Side side);
Side other(Side s);

}  // namespace meo::llm::detail
