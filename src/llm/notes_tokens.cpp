// The tokens stage of the notes reader (docs/NATURAL_LANGUAGE.md, "The notes reader"): Snowball
// stems, hunspell corrections and WordNet concepts, in that order, for the words the grammar does
// not read.
#include "notes_tokens.hpp"

#include <algorithm>
#include <cctype>
#include <map>
#include <mutex>

#include "nlp/concepts.hpp"
#include "nlp/nlp.hpp"
#include "notes_spelling.hpp"
#include "rule_text.hpp"
#include "rule_words.hpp"

namespace meo::llm::detail {
namespace {

// Verbs that name a posture of the whole body with a particle, which the grammar reads only with a
// body part: kept by hand because WordNet has no sense for the particle ("curl forward" is the
// spine, "tuck up" the knees). The first phrase that matches wins.
const std::pair<const char*, const char*> kBodyPhrases[] = {{"curl forward", "hunch"},
                                                            {"curl over", "hunch"},
                                                            {"curl up", "hunch"},
                                                            {"tuck the elbows", "arms in"},
                                                            {"tuck his elbows", "arms in"},
                                                            {"round forward", "hunch"},
                                                            {"tuck up", "tuck the knees"},
                                                            {"tuck in", "tuck the knees"},
                                                            {"legs tucked", "tuck the knees"},
                                                            {"tuck legs", "tuck knees"},
                                                            {"last longer", "slower"},
                                                            {"take longer", "slower"},
                                                            {"more time", "slower"},
                                                            {"draw out", "slower"},
                                                            {"drawn out", "slower"},
                                                            {"too long", "faster"},
                                                            {"tighten up", "faster"},
                                                            {"less time", "faster"},
                                                            {"nah", "no"},
                                                            {"nope", "no"},
                                                            {"hang in", "pause in"},
                                                            {"hang at", "pause at"},
                                                            {"hang there", "pause there"},
                                                            {"linger", "pause"},
                                                            {"lingers", "pause"},
                                                            {"elbows tucked", "arms in"},
                                                            {"elbows in", "arms in"},
                                                            {"elbow tucked", "arm in"},
                                                            {"elbow in", "arm in"},
                                                            {"draw it out", "slower"},
                                                            {"stretch it out", "slower"},
                                                            {"drag it out", "slower"},
                                                            {"take your time", "slower"},
                                                            {"take its time", "slower"},
                                                            {"hurry it up", "faster"},
                                                            {"knees tucked", "tuck the knees"},
                                                            {"stoop", "hunch"},
                                                            {"widen the stance", "feet wider"},
                                                            {"wider stance", "feet wider"},
                                                            {"bow the head", "drop the head"},
                                                            {"bow his head", "drop the head"},
                                                            {"impact", "landing"},
                                                            {"touchdown", "landing"},
                                                            {"takeoff", "take off"},
                                                            {"apex", "top"},
                                                            {"stay in the air", "pause in the air"},
                                                            {"heel strike", "landing"}};

// "at the end of each punch": the punch's own moment ("at each punch"). True when w[i] is the "end"
// of such a phrase.
bool end_of_action(const std::vector<std::string>& w, size_t i) {
  if (!(w[i] == "end" && i + 2 < w.size() && w[i + 1] == "of" && i > 0 && w[i - 1] == "the")) return false;
  size_t k = i + 2;
  if (k < w.size() && (w[k] == "the" || w[k] == "each" || w[k] == "every" || w[k] == "his")) ++k;
  return k < w.size() && action_of(w[k]) != Action::kNone;
}

// The first phrase of kBodyPhrases that starts at w[i]: its replacement goes to out and i moves to
// the phrase's last word. False (nothing changed) when none starts there.
bool replace_body_phrase(const std::vector<std::string>& w, size_t& i, std::vector<std::string>& out) {
  for (const auto& [from, to] : kBodyPhrases) {
    const auto f = split_words(from);
    if (f.size() != 2) {
      if (i + f.size() > w.size() || !std::equal(f.begin(), f.end(), w.begin() + static_cast<long>(i))) continue;
      for (const auto& t : split_words(to)) out.push_back(t);
      i += f.size() - 1;
      return true;
    }
    // "curl forward", "round forward": only with no body part after them ("curl forward the back").
    const bool spine = std::string(to) == "hunch";
    if (i + 1 < w.size() && w[i] == f[0] && w[i + 1] == f[1] &&
        (!spine || i + 2 >= w.size() || !(is_limb_word(w[i + 2]) || grammar_form(w[i + 2])) || keep_as_is(w[i + 2]))) {
      for (const auto& t : split_words(to)) out.push_back(t);
      ++i;
      return true;
    }
  }
  return false;
}

// The words with the phrases of kBodyPhrases replaced and "the end of" an action dropped.
std::vector<std::string> body_phrases(const std::vector<std::string>& w) {
  std::vector<std::string> out;
  for (size_t i = 0; i < w.size(); ++i) {
    if (end_of_action(w, i)) {
      out.pop_back();  // "the"
      i = i + 1;       // the words after "of" follow
      continue;
    }
    if (!replace_body_phrase(w, i, out)) out.push_back(w[i]);
  }
  return out;
}

// "more high" -> "higher", "more far" -> "further" (a non-native comparative): the comparative
// the grammar reads, when WordNet's morphy takes it back to the word said; "" otherwise.
std::string comparative_of(const std::string& y) {
  if (y.size() < 3 || y.size() > 12 || !letters_only(y)) return "";
  std::string c = y == "far"        ? "further"
                  : y.back() == 'e' ? y + "r"
                  : y.back() == 'y' ? y.substr(0, y.size() - 1) + "ier"
                                    : y + "er";
  const size_t n = y.size();
  const auto vowel = [](char v) { return v == 'a' || v == 'e' || v == 'i' || v == 'o' || v == 'u'; };
  if (y != "far" && n == 3 && !vowel(y[2]) && vowel(y[1]) && !vowel(y[0]) && y[2] != 'w') c = y + y.back() + "er";
  if (!grammar_form(c)) return "";
  const auto bases = nlp::base_forms(c, nlp::Pos::kAdj);
  if (y == "far") return c;
  return std::find(bases.begin(), bases.end(), y) != bases.end() ? c : "";
}

// "more high" -> "higher": the comparative of the next word, which it takes too (*i moves on).
bool read_more_comparative(const std::vector<std::string>& words, size_t* i, std::vector<std::string>* notes,
                           std::vector<std::string>* out) {
  if (words[*i] != "more" || *i + 1 >= words.size()) return false;
  const std::string c = comparative_of(words[*i + 1]);
  if (c.empty()) return false;
  if (notes) notes->push_back("read \"more " + words[*i + 1] + "\" as \"" + c + "\"");
  out->push_back(c);
  ++*i;
  return true;
}

// "the guard", "his guard": the hands held up before the face (a noun; "guard your face" is the verb).
bool read_guard_noun(const std::vector<std::string>& words, size_t i, std::vector<std::string>* notes,
                     std::vector<std::string>* out) {
  const bool guard_noun = (i > 0 && keep_as_is(words[i - 1]) && words[i - 1] != "to") ||
                          (i + 1 < words.size() && (words[i + 1] == "up" || words[i + 1] == "higher" ||
                                                    words[i + 1] == "down" || words[i + 1] == "lower"));
  if (words[i] != "guard" || !guard_noun) return false;
  if (notes) notes->push_back("read \"guard\" as the hands");
  out->push_back("hands");
  return true;
}

// An inflection of a grammar word (Snowball) or a misspelling (hunspell); false when it is neither.
bool read_inflection_or_spelling(const std::string& x, std::vector<std::string>* notes, std::vector<std::string>* out) {
  // Words of three letters ("arm", "low", "hip") are only spell-checked: "teh", "kik", "hed".
  // Snowball is for inflections of the grammar's words ("hunching"); a word that is itself a base
  // form in WordNet ("droop", "slump") goes to WordNet instead.
  const bool base = !nlp::base_forms(x, nlp::Pos::kVerb).empty() && nlp::base_forms(x, nlp::Pos::kVerb)[0] == x;
  const auto st =
      x.size() < 4 || known_word(x) || base ? stems_of_grammar().end() : stems_of_grammar().find(nlp::stem(x));
  if (st != stems_of_grammar().end()) {
    out->push_back(st->second);
    return true;
  }
  const std::string fix = corrected(x);
  if (fix.empty()) return false;
  if (notes) notes->push_back("read \"" + x + "\" as \"" + fix + "\"");
  for (const std::string& f : split_words(fix)) out->push_back(f);
  return true;
}

bool after_determiner(const std::vector<std::string>& words, size_t i) {
  return i > 0 && is_one_of(words[i - 1], {"the", "a", "his", "her", "your", "their"});
}

// Three-letter props after a determiner ("the bat", "his cup", not "cup the hand") are held in a
// hand; other short words stay.
void read_short_word(const std::vector<std::string>& words, size_t i, std::vector<std::string>* notes,
                     std::vector<std::string>* out) {
  const std::string& x = words[i];
  const nlp::Meaning prop = nlp::meaning_of(x, true);
  if (prop.reads == "hand" && after_determiner(words, i) && !(i + 1 < words.size() && is_limb_word(words[i + 1]))) {
    if (notes) notes->push_back("read \"" + x + "\" as \"hand\" (" + prop.why + ")");
    out->push_back("hand");
  } else {
    out->push_back(x);
  }
}

// Whether a noun's most frequent sense is a person (WordNet: a hypernym within ten steps is
// "person"): "the client", "the director" name people, not body parts or props.
bool names_person_uncached(const std::string& noun) {
  const auto bases = nlp::base_forms(noun, nlp::Pos::kNoun);
  if (bases.empty()) return false;
  const auto senses = nlp::synsets(bases[0], nlp::Pos::kNoun, 1);
  if (senses.empty()) return false;
  nlp::Synset s = senses[0];
  for (int step = 0; step < 10; ++step) {
    if (std::find(s.words.begin(), s.words.end(), "person") != s.words.end()) return true;
    const auto up = std::find_if(s.pointers.begin(), s.pointers.end(),
                                 [](const nlp::Synset::Pointer& p) { return p.symbol == "@" || p.symbol == "@i"; });
    if (up == s.pointers.end()) return false;
    s = nlp::synset_at(nlp::Pos::kNoun, up->offset);
  }
  return false;
}

// names_person_uncached(), remembered per process (a WordNet walk per word).
bool names_person(const std::string& noun) {
  static std::mutex mu;
  static std::map<std::string, bool> cache;
  {
    std::lock_guard<std::mutex> lock(mu);
    const auto it = cache.find(noun);
    if (it != cache.end()) return it->second;
  }
  const bool person = names_person_uncached(noun);
  std::lock_guard<std::mutex> lock(mu);
  if (cache.size() < 4096) cache[noun] = person;
  return person;
}

// "send it to the client", "show this to the director": the clause from `i` on hands something to a
// person, which asks nothing of the body.
bool to_a_person(const std::vector<std::string>& words, size_t i) {
  for (size_t k = i + 1; k + 2 < words.size() + 1 && k + 1 < words.size(); ++k) {
    if (is_one_of(words[k], {",", "and", "but", "then"})) return false;
    if (!is_one_of(words[k], {"to", "for"})) continue;
    size_t n = k + 1;
    if (n < words.size() && is_one_of(words[n], {"the", "a", "my", "our", "your", "his", "her"})) ++n;
    if (n < words.size() && names_person(words[n])) return true;
  }
  return false;
}

// Whether the context says its thing is held in both hands ("a two-handed sword", "a two-hand
// slash", "holds the bat in both hands").
bool held_in_both_hands(const std::vector<std::string>& context) {
  for (size_t k = 0; k + 1 < context.size(); ++k)
    if (is_one_of(context[k], {"two", "both"}) && is_one_of(context[k + 1], {"hand", "hands", "handed"})) return true;
  return false;
}

// A word outside the grammar by its WordNet meaning: a prop, a body part, an action, a speed. A
// common English word the grammar skips on purpose keeps its meaning unless it names a prop or a
// body part ("sword", "chin").
void read_by_meaning(const std::vector<std::string>& words, size_t i, const std::vector<std::string>& context,
                     std::vector<std::string>* notes, std::vector<std::string>* out) {
  const std::string& x = words[i];
  // A person ("the director") is no body part, and a verb that hands something to one no change.
  if (names_person(x) || to_a_person(words, i)) {
    out->push_back(x);
    return;
  }
  // "a split second": two words that are one WordNet noun are that noun, so the first is not a
  // prop or a body word of its own ("split": a bottle, held in the hand). "dead straight": an adverb
  // before an adjective the grammar reads is its degree, not a concept ("dead": the opposite of gradual).
  const bool compound = i + 1 < words.size() && letters_only(words[i + 1]) &&
                        !nlp::synsets(x + "_" + words[i + 1], nlp::Pos::kNoun, 1).empty() &&
                        find_parts({words[i + 1]}).empty() && !nlp::meaning_of(x, true).reads.empty();
  const bool degree = i + 1 < words.size() && reads_as_is(words[i + 1]) &&
                      !nlp::base_forms(words[i + 1], nlp::Pos::kAdj).empty() &&
                      !nlp::synsets(x, nlp::Pos::kAdv, 1).empty() && find_parts({x}).empty();
  if (compound || degree) {
    out->push_back(x);
    return;
  }
  nlp::Meaning m = nlp::meaning_of(x, known_word(x));
  if (m.reads.empty() && after_determiner(words, i)) m = nlp::meaning_in_context(x, context);
  // "lean into the dash more" on "a person dashes forward": the context's own movement is the
  // motion, not a speed ("dash" is "rush" in WordNet).
  const auto contexts_move = [&] {
    const std::string st = nlp::stem(x);
    return std::any_of(context.begin(), context.end(), [&](const std::string& c) { return nlp::stem(c) == st; });
  };
  // "dribble lower" on "a player dribbles": nor is it a change of place ("dribble" is "drip" in WordNet).
  const bool change = is_one_of(m.reads, {"speed up", "slow down", "faster", "slower", "raise", "lower", "drop"});
  // "chop lower" on "a person chops down with a sword": the context's movement said as the order's
  // verb (no determiner before it) is that movement, whatever noun WordNet finds ("chop": a jaw).
  if ((change || !after_determiner(words, i)) && contexts_move()) m.reads.clear();
  // "before the chop" on "a person ... chops down": the context's movement said as a noun is that
  // movement, not a body part WordNet finds for the noun ("chop": a jaw); a prop (read as the hand
  // that holds it) stays, as the context names its props too ("lifts a sword").
  if (contexts_move() && m.reads != "hand" && !find_parts({m.reads}).empty()) m.reads.clear();
  if (m.reads.empty()) {
    out->push_back(x);
    return;
  }
  // "the sword arm", "the ball hand": the prop only says which limb; the limb word is said.
  if (m.reads == "hand" && i + 1 < words.size() && is_limb_word(words[i + 1])) return;
  std::string reads = m.reads;
  // "the sword" on "a two-handed sword", "holds an axe in both hands": a thing held in both hands
  // moves both hands.
  if (reads == "hand" && held_in_both_hands(context)) reads = "hands";
  // "the thrusts" -> "the punches": an action noun keeps its plural.
  const bool action = reads == "punch" || reads == "squat" || reads == "jump" || reads == "kick" || reads == "step";
  if (action && x.size() > 3 && x.back() == 's' && !nlp::base_forms(x, nlp::Pos::kNoun).empty() &&
      nlp::base_forms(x, nlp::Pos::kNoun)[0] != x)
    reads += reads.back() == 'h' ? "es" : "s";
  if (notes) notes->push_back("read \"" + x + "\" as \"" + reads + "\" (" + m.why + ")");
  for (const std::string& r : split_words(reads)) out->push_back(r);
}

}  // namespace

namespace {

// "stand up straighter", "walk straight": straight said of the whole body's posture is the back
// straightened ("straighten up"), not the hips raised as "stand taller" is. "Stand tall" (no
// comparison of heights) is the upright posture too: at full height is with no stoop.
void straight_posture(std::vector<std::string>* words, std::vector<std::string>* notes) {
  std::vector<std::string>& x = *words;
  for (size_t i = 0; i + 1 < x.size(); ++i) {
    if (!is_one_of(x[i], {"stand", "stands", "walk", "walks", "sit", "sits"})) continue;
    size_t k = i + 1;
    if (x[k] == "up" && k + 1 < x.size()) ++k;
    const bool straight =
        is_one_of(x[k], {"straight", "straighter", "upright", "tall"}) || nlp::meaning_of(x[k]).reads == "straight";
    if (!straight || (k + 1 < x.size() && !find_parts({x[k + 1]}).empty())) continue;
    if (notes)
      notes->push_back("read \"" + x[i] + (k > i + 1 ? " up " : " ") + x[k] + "\" as \"straighten up\" (the back)");
    x.erase(x.begin() + static_cast<long>(i), x.begin() + static_cast<long>(k + 1));
    x.insert(x.begin() + static_cast<long>(i), {"straighten", "up"});
  }
}

// "a head kick", "the body punch": a body word before an action noun, that is no limb of the
// action (a kick is done with a leg, a punch with an arm), names where the action lands, not the
// part to change, and is left out; "a knee strike", "a left foot kick" keep their limb.
bool action_target(const std::vector<std::string>& words, size_t i) {
  if (i == 0 || i + 1 >= words.size() || !is_one_of(words[i - 1], {"a", "an", "the", "his", "her", "no"})) return false;
  const auto parts = find_parts({words[i]});
  if (parts.empty()) return false;
  const Action a = action_of(words[i + 1]);
  if (a == Action::kKick) return !leg_part(parts[0].part) && parts[0].part != Part::kGround;
  if (a == Action::kPunch) return !arm_part(parts[0].part) && parts[0].part != Part::kGround;
  return false;
}

// Chat spellings of one letter, which no English word is: "l" / "r" before a body part are the
// sides' initials ("l hand", "the r knee"), "n" between two words is "and", "u" is "you"; the
// reading, or "" when the letter is none of these there.
std::string read_letter(const std::vector<std::string>& words, size_t i) {
  const std::string& x = words[i];
  const bool part_follows = i + 1 < words.size() && !find_parts({words[i + 1]}).empty();
  if (x == "l" && part_follows) return "left";
  if (x == "r" && part_follows) return "right";
  if (x == "n" && i > 0 && i + 1 < words.size() && letters_only(words[i - 1]) && letters_only(words[i + 1]))
    return "and";
  if (x == "u") return "you";
  if (x == "ur") return "your";
  return "";
}

}  // namespace

// "a slow dolly in", "a quick dolly out at the end": a speed said of a made thing (WordNet: the
// noun's first sense is an artifact) that is no prop of the body and no word the grammar reads is
// that thing's speed, not the motion's; it is left out with the rest of its clause.
std::vector<std::string> without_things_speed(const std::vector<std::string>& w, std::vector<std::string>* notes) {
  std::vector<std::string> out;
  for (size_t i = 0; i < w.size(); ++i) {
    const bool thing =
        i + 2 < w.size() && is_one_of(w[i], {"a", "an"}) &&
        is_one_of(w[i + 1], {"slow", "fast", "quick", "slower", "faster", "quicker", "rapid"}) && w[i + 2].size() > 3 &&
        letters_only(w[i + 2]) && !reads_as_is(w[i + 2]) && find_parts({w[i + 2]}).empty() &&
        nlp::meaning_of(w[i + 2], true).reads.empty() && !nlp::base_forms(w[i + 2], nlp::Pos::kNoun).empty() &&
        nlp::reaches_hypernym(nlp::base_forms(w[i + 2], nlp::Pos::kNoun)[0], nlp::Pos::kNoun, "artifact", 1, 8, 8);
    if (!thing) {
      out.push_back(w[i]);
      continue;
    }
    size_t b = i;
    while (b < w.size() && !is_one_of(w[b], {",", ".", ";", "and", "then", "but"})) ++b;
    if (notes)
      notes->push_back("left out \"" + w[i + 1] + " " + w[i + 2] + "\": the speed of a " + w[i + 2] +
                       ", not of the motion");
    i = b - 1;
  }
  return out;
}

std::vector<std::string> read_tokens(const std::vector<std::string>& words_in, std::vector<std::string>* notes,
                                     const std::vector<std::string>& context) {
  nlp::set_speller_vocabulary(grammar_words());  // meo's vocabulary is hunspell's second dictionary
  const std::vector<std::string> words = without_things_speed(body_phrases(words_in), notes);
  std::vector<std::string> out;
  int looked_up = 0;
  for (size_t i = 0; i < words.size(); ++i) {
    const std::string& x = words[i];
    if (read_more_comparative(words, &i, notes, &out) || read_guard_noun(words, i, notes, &out)) continue;
    if (action_target(words, i)) {
      if (notes) notes->push_back("left out \"" + x + "\": it says where the " + words[i + 1] + " lands");
      continue;
    }
    if (const std::string y = x.size() <= 2 ? read_letter(words, i) : ""; !y.empty()) {
      if (notes) notes->push_back("read \"" + x + "\" as \"" + y + "\"");
      out.push_back(y);
      continue;
    }
    if (!letters_only(x) || x.size() < 3 || reads_as_is(x) || ++looked_up > 64) {
      out.push_back(x);
      continue;
    }
    // "a turning jete": a word the context uses names what the motion does, no misspelling.
    const bool contexts_word = std::find(context.begin(), context.end(), x) != context.end();
    // "lft the arm higher": a misspelled word that starts a clause before a determiner starts an
    // order, so it is read as the verb it is closest to.
    const bool opens_order = (i == 0 || is_one_of(words[i - 1], {",", "and", "then"})) && i + 1 < words.size() &&
                             is_one_of(words[i + 1], {"the", "his", "her", "your", "their", "both", "that"});
    if (const std::string v = opens_order && !contexts_word ? corrected_as_verb(x) : ""; !v.empty()) {
      if (notes) notes->push_back("read \"" + x + "\" as \"" + v + "\" (a verb starts the order)");
      out.push_back(v);
      continue;
    }
    if (!contexts_word && read_inflection_or_spelling(x, notes, &out)) continue;
    if (x.size() < 4) {
      read_short_word(words, i, notes, &out);
      continue;
    }
    read_by_meaning(words, i, context, notes, &out);
  }
  straight_posture(&out, notes);
  return out;
}

bool keeps_its_word(const std::string& x) { return keep_as_is(x); }

}  // namespace meo::llm::detail
