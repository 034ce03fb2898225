// The notes reader's best reading of a refused note (docs/NATURAL_LANGUAGE.md, "The notes reader",
// the fallback stage). Each reading builds the note the evidence says, reads it with the grammar and
// names what it assumed; a reading that still refuses is dropped.
#include "notes_fallback.hpp"

#include <algorithm>

#include "nlp/concepts.hpp"
#include "nlp/nlp.hpp"
#include "notes_tempo.hpp"
#include "notes_tokens.hpp"
#include "rule_reader.hpp"
#include "rule_text.hpp"
#include "rule_words.hpp"

namespace meo::llm::detail {
namespace {

constexpr size_t kMaxWords = 24;

std::optional<Translation> read_as(const TranslationRequest& req, const std::string& note, const std::string& why) {
  TranslationRequest r = req;
  r.instruction = note;
  Reader reader(r);
  auto t = reader.read();
  if (!t.ok() || t->kind != Translation::Kind::kProgram) return std::nullopt;
  const std::string said = "read \"" + req.instruction + "\" as \"" + note + "\" (" + why + ")";
  t->assumptions.insert(t->assumptions.begin(), said);
  t->message += "; " + said;
  return *t;
}

// +1 when the note asks for more, -1 for less, 0 when it says no degree. Degree words are a closed
// class of English (more, less, too much, not enough), so they are listed, not looked up.
int degree_sign(const Words& w) {
  for (size_t i = 0; i < w.size(); ++i) {
    const std::string& x = w[i];
    const std::string next = i + 1 < w.size() ? w[i + 1] : "";
    // "too much", "too big": the motion overdoes it; "too little", "not enough": it falls short.
    if (x == "too" && is_any(next, {"much", "big", "large", "far", "many"})) return -1;
    if ((x == "too" && is_any(next, {"little", "small", "tiny", "few"})) || (x == "not" && next == "enough")) return 1;
    // "more than it should", "more than needed": more than is right is too much.
    if (x == "more" && next == "than") {
      for (size_t k = i + 2; k < w.size() && k < i + 5; ++k)
        if (is_any(w[k], {"should", "needed", "necessary", "needs", "ought"})) return -1;
    }
    if (is_any(x, {"less", "fewer", "smaller", "reduce", "tone"})) return -1;
    if (is_any(x, {"more", "bigger", "larger", "extra", "hardly", "barely", "scarcely"})) return 1;
    // A verb with the prefix over- ("overreaches", "overdoes") says it goes too far; under- too little.
    if (x.size() >= 8 && x.compare(0, 4, "over") == 0) return -1;
    if (x.size() >= 9 && x.compare(0, 5, "under") == 0) return 1;
  }
  return 0;
}

// " a bit" / " a lot" for the amount the note says, "" for a normal one.
std::string amount_words(const Words& w) {
  // The degree words say which way, not how much ("more hand" is no "a lot").
  Words said;
  for (const std::string& x : w)
    if (!is_any(x, {"more", "less", "hardly", "barely", "scarcely", "fewer"})) said.push_back(x);
  const std::string a = amount_of(said);
  return a == "slightly" ? " a bit" : a == "a_lot" ? " a lot" : "";
}

// " on every hop" when the note says something of the action in the plural ("the hops are tiny"): what
// is said of all of them is said of each; "" otherwise.
std::string every_action(const Words& w) {
  for (size_t i = 1; i + 1 < w.size(); ++i) {
    const std::string& x = w[i];
    if (x.size() < 4 || x.back() != 's' || action_of(x) == Action::kNone || w[i - 1] != "the" ||
        !is_any(w[i + 1], {"are", "look", "seem", "feel"}))
      continue;
    const std::string one = x.substr(0, x.size() - (x.size() > 4 && x.compare(x.size() - 3, 3, "hes") == 0 ? 2 : 1));
    return " on every " + one;
  }
  return "";
}

// Whether a named part is the limb that does the motion's main movement (main_limb()).
bool of_motion_limb(Part p, const std::string& limb) {
  if (limb == "hand") return p == Part::kHand || p == Part::kElbow || p == Part::kShoulder;
  if (limb == "foot") return p == Part::kFoot || p == Part::kKnee || p == Part::kHip;
  if (limb == "hips") return p == Part::kWaist || p == Part::kHip;
  if (limb == "bow") return p == Part::kWaist || p == Part::kChest;
  return false;
}

// The motion's own movement, more (sign > 0) or less of it, as the grammar says it.
std::string more_of_move(Move m, int sign, const std::string& part) {
  switch (m) {
    case Move::kRaise:
      return sign > 0 ? "raise the " + part + " higher" : "don't raise the " + part + " so high";
    case Move::kKick:
      return sign > 0 ? "kick higher" : "don't kick so high";
    case Move::kPunch:
      return sign > 0 ? "punch further" : "move the " + part + " back at the punch";
    case Move::kReach:
      return sign > 0 ? "reach further" : "don't reach so far";
    case Move::kJump:
      return sign > 0 ? "jump higher" : "don't jump so high";
    case Move::kSquat:
      return sign > 0 ? "squat deeper" : "don't squat so deep";
    case Move::kBow:
      return sign > 0 ? "bow deeper" : "don't bow so deep";
    case Move::kNone:
      break;
  }
  return "";
}

// "more hand", "a bit less arm on the punches, he overreaches": a part of the limb that does the
// motion with only a degree asks for more or less of that movement at its extreme.
std::optional<Translation> read_degree_of_move(const TranslationRequest& req, const Words& w,
                                               const std::vector<PartRef>& parts) {
  const int sign = degree_sign(w);
  const Move m = main_move(req.context);
  const std::string limb = main_limb(req.context);
  if (sign == 0 || m == Move::kNone || has_direction(w)) return std::nullopt;
  for (const PartRef& p : parts)
    if (!of_motion_limb(p.part, limb)) return std::nullopt;
  const std::string part = parts.front().plural ? "hands" : "hand";
  const std::string note =
      more_of_move(m, sign, m == Move::kRaise ? parts.front().word : part) + amount_words(w) + every_action(w);
  return read_as(req, note,
                 std::string(sign > 0 ? "more" : "less") + " of what the motion does with the " + parts.front().word +
                     ", at its extreme");
}

// The note's time phrase from its first word of time or repetition ("on each step"), or "".
std::string time_phrase(const Words& w) {
  for (size_t i = 0; i < w.size(); ++i) {
    const bool each = i + 1 < w.size() && is_any(w[i + 1], {"each", "every"});  // "with each step"
    const bool air = i + 2 < w.size() && w[i] == "in" && w[i + 2] == "air";     // "in the air": a phase
    if (!is_any(w[i], {"on", "at", "during", "when", "after", "before", "every", "each"}) &&
        !(each && w[i] == "with") && !air)
      continue;
    Words t;
    for (size_t k = i; k < w.size() && w[k] != ","; ++k) t.push_back(w[k]);
    return " " + join(t);
  }
  return "";
}

// "the pelvis bounces too much on each step": a verb said of a part with only a degree asks for more
// or less of that movement there ("less bounce in the pelvis on each step"); its base form is
// WordNet's.
std::optional<Translation> read_degree_of_verb(const TranslationRequest& req, const Words& w,
                                               const std::vector<PartRef>& parts) {
  const int sign = degree_sign(w);
  if (sign == 0 || has_direction(w) || parts.size() != 1 || parts.front().index < 0) return std::nullopt;
  for (size_t i = static_cast<size_t>(parts.front().index) + 1; i < w.size() && w[i] != ","; ++i) {
    if (w[i].size() < 4 || !find_parts({w[i]}).empty()) continue;
    const std::vector<std::string> base = nlp::base_forms(w[i], nlp::Pos::kVerb);
    if (base.empty() || base.front() == w[i]) continue;
    const std::string note =
        std::string(sign > 0 ? "more " : "less ") + base.front() + " in the " + parts.front().word + time_phrase(w);
    if (auto t = read_as(req, note,
                         std::string(sign > 0 ? "more" : "less") + " of what "
                                                                   " + w[i] + "
                                                                   " says"))
      return t;
  }
  return std::nullopt;
}

// "the arm needs to ascend": a part with a word whose less frequent WordNet sense is a change (ascend:
// "go up", a sense of rise) is that change; the words the grammar or the other stages read keep theirs.
std::optional<Translation> read_rarer_senses(const TranslationRequest& req, Words w) {
  std::vector<std::string> said;
  std::string fix;  // the change that undoes a state the note describes
  for (size_t i = 0; i < w.size(); ++i) {
    std::string& x = w[i];
    if (x.size() < 4 || !find_parts({x}).empty() || keeps_its_word(x) || known_word(x) || action_of(x) != Action::kNone)
      continue;
    const nlp::Meaning m = nlp::meaning_in_senses(x, 6);
    if (!is_one_of(m.reads, {"bend", "straighten", "raise", "lower", "higher"})) continue;
    said.push_back("\"" + x + "\" as \"" + m.reads + "\" (" + m.why + ")");
    // "his head is hanging": a state said of a part is the problem, the fix its opposite (as the
    // descriptions the reader rewrites: "the kick is a little low" is higher).
    if (i > 0 && is_any(w[i - 1], {"is", "are", "looks", "look", "seems", "seem", "keeps", "keep"}))
      fix = is_one_of(m.reads, {"raise", "higher"}) ? "down"
            : m.reads == "lower"                    ? "up"
            : m.reads == "bend"                     ? "straighten"
                                                    : "bend";
    x = m.reads;
  }
  if (said.empty()) return std::nullopt;
  const std::vector<PartRef> parts = find_parts(w);
  if (!fix.empty() && !parts.empty()) {
    const std::string part = parts.front().word;
    const std::string note = fix == "up" || fix == "down" ? "move the " + part + " " + fix : fix + " the " + part;
    return read_as(req, note + time_phrase(w), said.front() + ", a state to undo");
  }
  std::string why;
  for (const std::string& n : said) why += (why.empty() ? "" : ", ") + n;
  return read_as(req, join(w), why);
}

// "the whole clip is dragging", "drag the feet": a word whose WordNet sense is a speed (drag: a sense
// of slow down) said of the motion, an action or a part is that speed; said as a state ("is
// dragging") it is the problem and the fix is the opposite. Only the motion's own words carry it, so
// a camera or a render that is slow is no speed of the motion.
std::optional<Translation> read_speed_sense(const TranslationRequest& req, const Words& w) {
  const bool of_motion = !find_parts(w).empty() || first_action(w) != Action::kNone ||
                         has_any(w, {"clip", "motion", "animation", "movement", "move", "moves", "he", "she", "they",
                                     "everything", "it", "whole"});
  if (!of_motion) return std::nullopt;
  for (size_t i = 0; i < w.size(); ++i) {
    const std::string& x = w[i];
    // The grammar's own words too: the note was refused, so none of them was read as a change.
    // Light verbs ("keep", "make", "hold") have senses of every kind; they name no speed.
    if (x.size() < 3 || !find_parts({x}).empty() ||
        is_any(x, {"keep", "keeps", "hold", "holds", "make", "makes", "get", "gets", "let", "put",  "stay",  "stays",
                   "have", "has",   "take", "takes", "give", "gives", "go",  "goes", "do",  "does", "bring", "brings"}))
      continue;
    const nlp::Meaning m = nlp::meaning_in_senses(x, 6);
    int faster = is_one_of(m.reads, {"faster", "speed up"}) ? 1 : is_one_of(m.reads, {"slower", "slow down"}) ? -1 : 0;
    if (faster == 0) continue;
    const bool state = i > 0 && is_any(w[i - 1], {"is", "are", "looks", "look", "seems", "seem", "keeps", "feels"});
    // The speed word must be said of the motion: as its state, as the order that starts the note
    // ("drag the feet"), or right after the motion's own word ("the whole thing drags"), not of a part.
    const bool said_of =
        state || (i == 0 && !find_parts(w).empty()) ||
        (i > 0 && (is_any(w[i - 1], {"thing", "clip", "motion", "animation", "movement", "he", "she"}) ||
                   action_of(w[i - 1]) != Action::kNone));
    if (!said_of) continue;
    if (state) faster = -faster;
    return read_as(req, std::string(faster > 0 ? "faster" : "slower") + time_phrase(w),
                   "\"" + x + "\" as \"" + m.reads + "\" (" + m.why + ")" + (state ? ", a state to undo" : ""));
  }
  return std::nullopt;
}

// Whether WordNet says `word` (a verb or its participle) holds a thing fast to another: one of its
// first senses, or what they are kinds of, is to attach, stick, fasten or adhere ("glued", "pinned").
bool holds_fast(const std::string& word) {
  if (word.size() < 4 || !nlp::wordnet_ready()) return false;
  const auto fast = [](const nlp::Synset& s) {
    return std::any_of(s.words.begin(), s.words.end(), [](const std::string& l) {
      return is_one_of(l, {"attach", "stick", "fasten", "adhere", "cling", "glue"});
    });
  };
  for (const std::string& base : nlp::base_forms(word, nlp::Pos::kVerb)) {
    for (const nlp::Synset& s : nlp::synsets(base, nlp::Pos::kVerb, 3)) {
      if (fast(s)) return true;
      for (const auto& ptr : s.pointers)
        if (ptr.symbol == "@" && fast(nlp::synset_at(ptr.pos, ptr.offset))) return true;
    }
  }
  return false;
}

// "his hands are glued to his sides", "his eyes are stuck to the floor": a part said to be held fast
// to the body or the floor is the problem; the fix takes it away (the arms out from the sides, the
// gaze up from the floor, a limb up off the floor).
std::optional<Translation> read_held_fast(const TranslationRequest& req, const Words& w) {
  for (size_t i = 1; i + 1 < w.size(); ++i) {
    if (!is_any(w[i - 1], {"is", "are", "look", "looks", "seem", "seems", "stay", "stays", "remain", "remains"}) ||
        w[i + 1] != "to" || !holds_fast(w[i]))
      continue;
    // The part held: a body word before it, or a noun WordNet puts in a body part ("eyes": the head).
    std::string part;
    for (size_t k = 0; k + 1 < i && part.empty(); ++k) {
      if (!find_parts({w[k]}).empty())
        part = w[k];
      else if (nlp::meaning_of(w[k], true).reads == "head")
        part = "head";
    }
    if (part.empty()) return std::nullopt;
    const Words after(w.begin() + static_cast<long>(i) + 2, w.end());
    const auto target = find_parts(after);
    const bool floor = !target.empty() && target.front().part == Part::kGround;
    const bool head = !find_parts({part}).empty() && find_parts({part}).front().part == Part::kHead;
    std::string note;
    if (floor)
      note = head ? "look up" : "move the " + part + " up";
    else if (!head)
      note = "move the " + part + " out";  // held to the body: away from it
    else
      return std::nullopt;
    return read_as(req, note + time_phrase(w), "\"" + w[i] + "\" holds it fast: the fix takes it away");
  }
  return std::nullopt;
}

// Which way a note takes a limb with respect to the floor: +1 away ("off", "leave", "clear"), -1
// towards it ("touch", "reach", "down to"), 0 when it says neither.
int floor_way(const Words& w) {
  for (const std::string& x : w) {
    if (is_any(x, {"off", "leave", "leaves", "leaving", "clear", "clears", "away", "above"})) return 1;
    if (is_any(x, {"touch", "touches", "touching", "reach", "reaches", "onto", "down"})) return -1;
  }
  return 0;
}

// "he hardly leaves the floor", "the foot needs to be further off the ground": the floor said with a
// limb (or the person) and a word of leaving or touching it is the limb's height, not a pin.
std::optional<Translation> read_floor_height(const TranslationRequest& req, const Words& w,
                                             const std::vector<PartRef>& parts) {
  const bool floor = std::any_of(parts.begin(), parts.end(), [](const PartRef& p) { return p.part == Part::kGround; });
  int way = floor_way(w);
  if (!floor || way == 0) return std::nullopt;
  // "too far off the ground": the limb is too high already.
  if (degree_sign(w) < 0) way = -way;
  const auto limb = std::find_if(parts.begin(), parts.end(), [](const PartRef& p) {
    return p.part != Part::kGround && p.part != Part::kHead;  // a gaze at the floor is another reading
  });
  std::string note;
  if (limb != parts.end()) {
    note = "move the " + limb->word + (way > 0 ? " up" : " down");
  } else if (parts.size() == 1 && has_any(w, {"he", "she", "they", "him", "her", "person"})) {
    // The person leaving the floor is the body going up; on a jump that is the jump's height.
    note = main_move(req.context) == Move::kJump ? (way > 0 ? "jump higher" : "don't jump so high")
                                                 : (way > 0 ? "move the body up" : "move the body down");
  } else {
    return std::nullopt;
  }
  return read_as(
      req, note + amount_words(w) + every_action(w),
      std::string("the floor with a word of ") + (way > 0 ? "leaving" : "reaching") + " it is the height, not a pin");
}

// "only the arm that waves, make it go more up": a part said first and taken up by a pronoun after a
// comma (a left-dislocated topic) is what the pronoun names.
std::optional<Translation> read_topic(const TranslationRequest& req, const Words& w) {
  const auto comma = std::find(w.begin(), w.end(), ",");
  if (comma == w.end() || comma == w.begin()) return std::nullopt;
  const Words topic(w.begin(), comma), rest(comma + 1, w.end());
  if (find_parts(topic).empty() || is_verb(topic.front()) || has_direction(topic)) return std::nullopt;
  const auto it = std::find_if(rest.begin(), rest.end(), [](const std::string& x) {
    return is_any(x, {"it", "them"});
  });
  if (it == rest.end()) return std::nullopt;
  std::string note;
  for (auto x = rest.begin(); x != rest.end(); ++x) note += (note.empty() ? "" : " ") + (x == it ? join(topic) : *x);
  return read_as(req, note, "\"" + *it + "\" is \"" + join(topic) + "\", said before it");
}

}  // namespace

std::optional<Translation> read_best_guess(const TranslationRequest& req) {
  const Words w = tokenize(req.instruction);
  if (w.empty() || w.size() > kMaxWords) return std::nullopt;
  std::vector<PartRef> parts = find_parts(w);
  if (parts.empty()) {  // nothing of the body, perhaps a time or a tempo
    if (auto t = read_speed_sense(req, w)) return t;
    return read_tempo_adjective(req);  // notes_tempo.hpp
  }
  if (auto t = read_topic(req, w)) return t;
  if (auto t = read_held_fast(req, w)) return t;
  if (auto t = read_floor_height(req, w, parts)) return t;
  parts.erase(std::remove_if(parts.begin(), parts.end(), [](const PartRef& p) { return p.part == Part::kGround; }),
              parts.end());
  if (parts.empty()) return std::nullopt;
  if (auto t = read_degree_of_move(req, w, parts)) return t;
  if (auto t = read_degree_of_verb(req, w, parts)) return t;
  if (auto t = read_rarer_senses(req, w)) return t;
  return read_speed_sense(req, w);
}

}  // namespace meo::llm::detail
