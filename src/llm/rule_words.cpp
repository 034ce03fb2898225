// Word-level pieces of the RuleTranslator (rule_words.hpp; docs/NATURAL_LANGUAGE.md, "How an instruction is
// read"): tokens, the body-part words, and spelling tolerance. The phrase tables are in rule_phrase_tables.cpp;
// amounts, actions and sides in rule_actions.cpp.
#include "rule_words.hpp"

#include <algorithm>
#include <cctype>

namespace meo::llm::detail {

std::vector<std::string> rewrite_each_clause(const std::vector<std::string>& words,
                                             const std::function<void(std::vector<std::string>&)>& rewrite) {
  std::vector<std::string> out;
  size_t a = 0;
  for (size_t b = 0; b <= words.size(); ++b) {
    if (b < words.size() && !is_one_of(words[b], {",", "and", "but", "then"})) continue;
    std::vector<std::string> clause(words.begin() + static_cast<long>(a), words.begin() + static_cast<long>(b));
    rewrite(clause);
    out.insert(out.end(), clause.begin(), clause.end());
    if (b < words.size()) out.push_back(words[b]);
    a = b + 1;
  }
  return out;
}

std::vector<std::string> tokenize(const std::string& text) {
  std::vector<std::string> out;
  std::string cur;
  auto flush = [&] {
    if (!cur.empty()) out.push_back(cur);
    cur.clear();
  };
  for (size_t i = 0; i < text.size(); ++i) {
    const unsigned char c = static_cast<unsigned char>(text[i]);
    if (std::isalnum(c) || c == '_') {
      cur += static_cast<char>(std::tolower(c));
    } else if (c == '\'') {
      // don't -> dont
    } else if (c == '-') {
      flush();
    } else {
      flush();
      // "higher jump + softer plant", "knees & hips": a plus or an ampersand set apart by a space joins
      // two changes as "and" does ("ctrl+z" is a key).
      const bool apart = (i > 0 && text[i - 1] == ' ') || (i + 1 < text.size() && text[i + 1] == ' ');
      if ((c == '+' || c == '&') && apart && !out.empty() && out.back() != "and") out.push_back("and");
      if (c == ',' || c == ';' || c == '.' || c == ':') {
        if (!out.empty() && out.back() != ",") out.push_back(",");
      }
    }
  }
  flush();
  while (!out.empty() && out.back() == ",") out.pop_back();
  return out;
}

bool has(const std::vector<std::string>& w, const std::string& word) {
  return std::find(w.begin(), w.end(), word) != w.end();
}

bool has_any(const std::vector<std::string>& w, std::initializer_list<const char*> words) {
  for (const char* x : words) {
    if (has(w, x)) return true;
  }
  return false;
}

bool has_phrase(const std::vector<std::string>& w, const std::string& phrase) {
  const auto p = tokenize(phrase);
  if (p.empty() || p.size() > w.size()) return false;
  for (size_t i = 0; i + p.size() <= w.size(); ++i) {
    if (std::equal(p.begin(), p.end(), w.begin() + static_cast<long>(i))) return true;
  }
  return false;
}

int find_any(const std::vector<std::string>& w, std::initializer_list<const char*> words, size_t from) {
  for (size_t i = from; i < w.size(); ++i) {
    for (const char* x : words) {
      if (w[i] == x) return static_cast<int>(i);
    }
  }
  return -1;
}

namespace {

struct PartWord {
  const char* word;
  Part part;
  bool plural;
};

const PartWord kPartWords[] = {
    {"hand", Part::kHand, false},
    {"hands", Part::kHand, true},
    {"arm", Part::kHand, false},
    {"arms", Part::kHand, true},
    {"fist", Part::kHand, false},
    {"fists", Part::kHand, true},
    {"wrist", Part::kHand, false},
    {"wrists", Part::kHand, true},
    {"foot", Part::kFoot, false},
    {"feet", Part::kFoot, true},
    {"leg", Part::kFoot, false},
    {"legs", Part::kFoot, true},
    {"ankle", Part::kFoot, false},
    {"ankles", Part::kFoot, true},
    {"knee", Part::kKnee, false},
    {"knees", Part::kKnee, true},
    {"elbow", Part::kElbow, false},
    {"elbows", Part::kElbow, true},
    {"shoulder", Part::kShoulder, false},
    {"shoulders", Part::kShoulder, true},
    {"hip", Part::kHip, false},
    {"hips", Part::kHip, true},
    {"head", Part::kHead, false},
    {"face", Part::kHead, false},
    {"chin", Part::kHead, false},
    {"chest", Part::kChest, false},
    {"torso", Part::kChest, false},
    {"waist", Part::kWaist, false},
    {"body", Part::kWaist, false},
    {"pelvis", Part::kWaist, false},
    {"butt", Part::kWaist, false},
    {"ground", Part::kGround, false},
    {"floor", Part::kGround, false},
    {"heel", Part::kFoot, false},
    {"heels", Part::kFoot, true},
    {"toe", Part::kFoot, false},
    {"toes", Part::kFoot, true},
    // Informal and descriptive body words (docs/NATURAL_LANGUAGE.md, "The fresh table").
    {"noggin", Part::kHead, false},
    {"skull", Part::kHead, false},
    {"neck", Part::kHead, false},
    {"mouth", Part::kHead, false},
    {"jaw", Part::kHead, false},
    {"trunk", Part::kChest, false},
    {"palm", Part::kHand, false},
    {"palms", Part::kHand, true},
    {"heart", Part::kChest, false},
    {"forehead", Part::kHead, false},
    {"ear", Part::kHead, false},
    {"cheek", Part::kHead, false},
    {"belly", Part::kWaist, false},
    {"stomach", Part::kWaist, false},
    {"stance", Part::kWaist, false},
    {"posture", Part::kWaist, false},
    {"spine", Part::kWaist, false},
};

}  // namespace

void side_from_limb(std::vector<PartRef>* parts, const std::vector<std::string>& w);

std::vector<PartRef> find_parts(const std::vector<std::string>& w) {
  std::vector<PartRef> out;
  for (size_t i = 0; i < w.size(); ++i) {
    for (const PartWord& p : kPartWords) {
      if (w[i] != p.word) continue;
      PartRef r;
      r.part = p.part;
      r.plural = p.plural;
      r.index = static_cast<int>(i);
      r.word = w[i];
      // A side word just before (skipping "your", "the").
      for (size_t k = i; k > 0 && i - k < 3; --k) {
        const std::string& s = w[k - 1];
        if (s == "left") r.side = Side::kLeft;
        if (s == "right") r.side = Side::kRight;
        if (s == "both") r.side = Side::kBoth;
        if (s == "other" || s == "opposite") r.side = Side::kOther;
        // "the standing leg", "the support foot": the one not doing it.
        if (s == "standing" || s == "supporting" || s == "support" || s == "planted" || s == "grounded" ||
            s == "base" || s == "idle" || s == "free" || s == "empty" || s == "spare") {
          r.side = Side::kOther;
        }
        if (s == "kicking" || s == "punching" || s == "raised" || s == "waving" || s == "moving" || s == "lifted" ||
            s == "striking" || s == "working" || s == "ball" || s == "throwing" || s == "swinging" || s == "leading" ||
            s == "lead" || s == "active" || s == "dribbling") {
          r.side = Side::kActing;
        }
        if (r.side != Side::kUnknown || (s != "your" && s != "the" && s != "his" && s != "her" && s != "their")) break;
      }
      // "the foot on the left", "no foot sliding on the right".
      for (size_t k = i + 1; r.side == Side::kUnknown && k + 1 < w.size() && k < i + 4; ++k) {
        if (w[k] != "on") continue;
        size_t n = k + 1;
        if (n < w.size() && (w[n] == "the" || w[n] == "his" || w[n] == "her" || w[n] == "your")) ++n;
        if (n < w.size() && (w[n] == "left" || w[n] == "right") &&
            (n + 1 >= w.size() || w[n + 1] == "side" || find_parts({w[n + 1]}).empty())) {
          r.side = w[n] == "left" ? Side::kLeft : Side::kRight;
        }
      }
      if (r.side == Side::kUnknown && p.plural) r.side = Side::kBoth;
      out.push_back(r);
    }
  }
  side_from_limb(&out, w);
  return out;
}

bool support_side(const std::vector<std::string>& w, size_t i) {
  if (i + 1 >= w.size() || i == 0 || !is_one_of(w[i], {"left", "right"})) return false;
  if (!is_one_of(w[i + 1], {"leg", "foot"})) return false;
  size_t k = i - 1;
  if (k > 0 && is_one_of(w[k], {"the", "his", "her", "their", "one's"})) --k;
  if (w[k] != "on") return false;
  // "lands on the left foot", "steps on the right foot": that foot does the landing or the step.
  const Action before = k > 0 ? action_of(w[k - 1]) : Action::kNone;
  return before != Action::kLand && before != Action::kStep;
}

// "the knee of the standing leg", "the elbow of the left arm": the part takes the limb's side, and the
// limb is no part of its own.
void side_from_limb(std::vector<PartRef>* parts, const std::vector<std::string>& w) {
  for (size_t k = 0; k + 1 < parts->size(); ++k) {
    PartRef& a = (*parts)[k];
    const PartRef& b = (*parts)[k + 1];
    if (a.side != Side::kUnknown || b.side == Side::kUnknown || a.index < 0 || b.index - a.index > 5) continue;
    if (static_cast<size_t>(a.index) + 1 >= w.size() || w[static_cast<size_t>(a.index) + 1] != "of") continue;
    a.side = b.side;
    parts->erase(parts->begin() + static_cast<long>(k + 1));
  }
}

namespace {

// The words the grammar compares tokens with in its own code (the reader's stages, rule_emit.cpp,
// rule_explain.cpp and the functions below), 4+ letters: with the tables they are the vocabulary the
// spelling step reads against (docs/NATURAL_LANGUAGE.md, "Misspellings").
const char* const kGrammarWords[] = {
    "above",       "active",         "actually",   "again",       "against",   "airborne",   "aloft",       "along",
    "always",      "anchor",         "animation",  "apex",        "applied",   "arent",      "attach",      "backwards",
    "ball",        "base",           "been",       "begin",       "beginning", "below",      "bends",       "beside",
    "better",      "block",          "both",       "bottom",      "bring",     "brush",      "cancel",      "cannot",
    "catch",       "change",         "changed",    "changes",     "clap",      "closest",    "closing",     "comma",
    "completely",  "consider",       "contact",    "contacts",    "context",   "core",       "count",       "counted",
    "cover",       "crouched",       "ctrl",       "curl",        "current",   "deepest",    "delete",      "discard",
    "done",        "downward",       "downwards",  "dribbling",   "duck",      "during",     "each",        "earlier",
    "early",       "edits",          "empty",      "english",     "entire",    "erase",      "even",        "every",
    "example",     "extended",       "extremely",  "farther",     "farthest",  "fasten",     "feels",       "fifth",
    "final",       "finish",         "fixed",      "flip",        "forget",    "forwards",   "fourth",      "frame",
    "frames",      "free",           "freeze",     "fully",       "furthest",  "gentler",    "gently",      "glue",
    "good",        "grab",           "grounded",   "guard",       "halfway",   "halt",       "handed",      "hang",
    "hangs",       "hard",           "harder",     "have",        "here",      "highest",    "hits",        "hook",
    "hopped",      "hopping",        "hops",       "huge",        "hurry",     "idle",       "ignore",      "instead",
    "instruction", "interval",       "into",       "invalid",     "inwards",   "isnt",       "jabs",        "join",
    "jumped",      "jumping",        "jumps",      "kicked",      "kicking",   "kicks",      "knows",       "land",
    "landing",     "landings",       "lands",      "languages",   "late",      "later",      "latest",      "lead",
    "leading",     "leans",          "leaps",      "left",        "lets",      "letters",    "lifted",      "lighter",
    "lightly",     "liked",          "little",     "longer",      "looked",    "looks",      "lots",        "lowest",
    "lunge",       "made",           "make",       "maybe",       "mean",      "meet",       "meets",       "middle",
    "midpoint",    "midway",         "mind",       "mirror",      "mirrored",  "moments",    "most",        "movement",
    "moves",       "nail",           "name",       "names",       "near",      "nearest",    "never",       "nevermind",
    "next",        "nope",           "normal",     "nothing",     "number",    "occurrence", "occurrences", "okay",
    "once",        "ones",           "only",       "onto",        "onwards",   "oops",       "open",        "opening",
    "opposite",    "original",       "outward",    "outwards",    "parser",    "part",       "perhaps",     "pick",
    "picks",       "plant",          "plants",     "play",        "playhead",  "please",     "plie",        "point",
    "pose",        "prefer",         "preferred",  "prevent",     "previous",  "produced",   "program",     "protect",
    "proud",       "puff",           "punches",    "punching",    "query",     "raised",     "raises",      "raising",
    "rapidly",     "reaches",        "reads",      "really",      "refers",    "relaxed",    "remain",      "remove",
    "repeat",      "repeated",       "request",    "reset",       "rest",      "restart",    "restore",     "reverse",
    "revert",      "rewind",         "rise",       "rises",       "roll",      "rollback",   "round",       "routine",
    "rule",        "ruletranslator", "running",    "scoop",       "scrap",     "scratch",    "seconds",     "seem",
    "seems",       "sequence",       "session",    "settle",      "shallow",   "shallower",  "shield",      "shoot",
    "shooting",    "shoots",         "shorter",    "shot",        "sits",      "slap",       "slash",       "slashes",
    "slashing",    "soft",           "softer",     "softly",      "somewhat",  "sorry",      "spans",       "sped",
    "spread",      "spreads",        "squats",     "standing",    "start",     "stationary", "steady",      "step",
    "stepping",    "steps",          "stick",      "straightens", "strike",    "strikes",    "striking",    "stronger",
    "subtly",      "support",        "supporting", "swap",        "swing",     "swinging",   "swings",      "switch",
    "taller",      "thats",          "then",       "there",       "these",     "third",      "this",        "those",
    "three",       "thrice",         "throughout", "throw",       "throwing",  "throws",     "till",        "touches",
    "touching",    "toward",         "translator", "tucked",      "under",     "underneath", "understand",  "until",
    "upward",      "upwards",        "validator",  "version",     "video",     "wait",       "walk",        "walking",
    "wave",        "waves",          "waving",     "weaker",      "were",      "whenever",   "which",       "while",
    "wipe",        "words",          "working",    "worse",       "wrong",
};

// Common English words that are no misspelling of a vocabulary word ("than" is not "then", "tired" is
// not "tried"): never corrected, and a misspelling near one of them is ambiguous, but never read as one.
const char* const kEnglishWords[] = {
    "sword",    "tired",     "shield",   "about",      "above",    "across",    "after",     "again",      "against",
    "almost",   "along",     "already",  "also",       "although", "always",    "among",     "another",    "answer",
    "anything", "around",    "asked",    "away",       "back",     "bare",      "barely",    "because",    "become",
    "been",     "before",    "behind",   "being",      "believe",  "below",     "best",      "better",     "between",
    "beyond",   "both",      "bottom",   "brief",      "build",    "built",     "call",      "called",     "came",
    "care",     "carry",     "case",     "cause",      "certain",  "chance",    "character", "clear",      "clearly",
    "clip",     "clips",     "close",    "come",       "comes",    "coming",    "could",     "couldnt",    "cross",
    "dance",    "dancer",    "dancing",  "days",       "deal",     "didnt",     "different", "does",       "doesnt",
    "doing",    "done",      "dont",     "door",       "down",     "during",    "each",      "easy",       "either",
    "else",     "enough",    "entire",   "especially", "even",     "ever",      "every",     "everything", "exactly",
    "example",  "face",      "fact",     "fair",       "feel",     "feeling",   "feels",     "felt",       "figure",
    "fine",     "finger",    "fingers",  "first",      "five",     "fling",     "flow",      "flowing",    "focus",
    "follow",   "following", "form",     "four",       "from",     "front",     "full",      "game",       "gets",
    "getting",  "give",      "given",    "gives",      "giving",   "goes",      "going",     "gone",       "good",
    "great",    "guess",     "guys",     "half",       "happen",   "happens",   "hard",      "have",       "having",
    "head",     "hear",      "heavy",    "held",       "help",     "here",      "high",      "hold",       "holding",
    "holds",    "home",      "hope",     "how",        "idea",     "image",     "instead",   "into",       "itself",
    "just",     "keep",      "kind",     "knew",       "know",     "last",      "later",     "least",      "less",
    "lets",     "life",      "light",    "like",       "likely",   "line",      "little",    "live",       "long",
    "look",     "looking",   "looks",    "loop",       "loose",    "lose",      "lost",      "loud",       "love",
    "made",     "main",      "make",     "makes",      "making",   "many",      "maybe",     "mean",       "means",
    "might",    "mine",      "mode",     "model",      "more",     "most",      "mostly",    "motion",     "move",
    "much",     "must",      "myself",   "name",       "need",     "needs",     "never",     "next",       "nice",
    "none",     "note",      "nothing",  "once",       "only",     "open",      "other",     "others",     "ours",
    "over",     "own",       "pace",     "part",       "pass",     "past",      "people",    "person",     "place",
    "plan",     "point",     "pretty",   "probably",   "pull",     "quite",     "rather",    "read",       "ready",
    "real",     "really",    "reason",   "right",      "said",     "same",      "scene",     "second",     "seem",
    "seems",    "seen",      "self",     "sense",      "sent",     "shape",     "should",    "show",       "side",
    "sides",    "since",     "small",    "some",       "someone",  "something", "sometimes", "soon",       "sort",
    "spin",     "stand",     "start",    "state",      "stay",     "still",     "stop",      "such",       "sure",
    "take",     "takes",     "taking",   "talk",       "tell",     "than",      "thank",     "thanks",     "that",
    "thats",    "their",     "them",     "then",       "there",    "these",     "they",      "thing",      "things",
    "think",    "this",      "those",    "though",     "three",    "through",   "thumb",     "thus",       "time",
    "times",    "today",     "together", "told",       "took",     "tried",     "tries",     "true",       "turn",
    "twice",    "under",     "unless",   "upon",       "used",     "very",      "view",      "walk",       "want",
    "wants",    "watch",     "ways",     "well",       "went",     "were",      "what",      "whatever",   "when",
    "where",    "whether",   "which",    "while",      "whole",    "will",      "wind",      "with",       "within",
    "without",  "woman",     "word",     "work",       "world",    "would",     "wouldnt",   "yeah",       "year",
    "your",     "yours",     "yourself",
};

void add_words(std::vector<std::string>* out, const char* text) {
  for (auto& x : tokenize(text)) {
    if (x.size() >= 4 &&
        std::all_of(x.begin(), x.end(), [](char c) { return std::isalpha(static_cast<unsigned char>(c)); }))
      out->push_back(x);
  }
}

std::vector<std::string> sorted_unique(std::vector<std::string> v) {
  std::sort(v.begin(), v.end());
  v.erase(std::unique(v.begin(), v.end()), v.end());
  return v;
}

// The vocabulary: the words a misspelling may be read as.
const std::vector<std::string>& known_list() {
  static const std::vector<std::string> words = [] {
    std::vector<std::string> v;
    for (const PartWord& p : kPartWords) add_words(&v, p.word);
    for (const auto* table : {&phrase_rewrites(), &note_rewrites(), &state_rewrites()}) {
      for (const PhraseRewrite& r : *table) {
        add_words(&v, r.phrase);
        add_words(&v, r.canonical);
        add_words(&v, r.note);
      }
    }
    for (const LimbDirection& d : limb_directions()) {
      add_words(&v, d.limb);
      add_words(&v, d.word);
      add_words(&v, d.joint);
    }
    for (const char* x : kGrammarWords) add_words(&v, x);
    return sorted_unique(v);
  }();
  return words;
}

const std::vector<std::string>& english_list() {
  static const std::vector<std::string> words = [] {
    std::vector<std::string> v;
    for (const char* x : kEnglishWords) add_words(&v, x);
    v = sorted_unique(v);
    const auto& k = known_list();  // a vocabulary word is no English-only word
    v.erase(std::remove_if(v.begin(), v.end(),
                           [&](const std::string& x) { return std::binary_search(k.begin(), k.end(), x); }),
            v.end());
    return v;
  }();
  return words;
}

// Damerau-Levenshtein distance (optimal string alignment) at most 1.
bool within_one(const std::string& a, const std::string& b) {
  if (a == b) return true;
  const size_t n = a.size(), m = b.size();
  if (n == m) {
    size_t i = 0;
    while (i < n && a[i] == b[i]) ++i;
    if (a.compare(i + 1, std::string::npos, b, i + 1, std::string::npos) == 0) return true;  // substitution
    return i + 1 < n && a[i] == b[i + 1] && a[i + 1] == b[i] &&
           a.compare(i + 2, std::string::npos, b, i + 2, std::string::npos) == 0;  // transposition
  }
  if (n + 1 != m && m + 1 != n) return false;
  const std::string& s = n < m ? a : b;  // the shorter
  const std::string& l = n < m ? b : a;
  size_t i = 0;
  while (i < s.size() && s[i] == l[i]) ++i;
  return s.compare(i, std::string::npos, l, i + 1, std::string::npos) == 0;  // one insertion
}

// A known word, or a known word with an ending ("lifts", "raised", "pointing").
bool known_form(const std::string& x) {
  if (known_word(x)) return true;
  for (const char* end : {"s", "es", "ed", "d", "ing", "ly"}) {
    const std::string e = end;
    if (x.size() > e.size() + 2 && x.compare(x.size() - e.size(), e.size(), e) == 0 &&
        known_word(x.substr(0, x.size() - e.size())))
      return true;
  }
  return false;
}

}  // namespace

const std::vector<std::string>& grammar_words() { return known_list(); }

bool grammar_form(const std::string& x) {
  const auto& v = known_list();
  if (std::binary_search(v.begin(), v.end(), x)) return true;
  for (const char* end : {"s", "es", "ed", "d", "ing", "ly"}) {
    const std::string e = end;
    if (x.size() > e.size() + 2 && x.compare(x.size() - e.size(), e.size(), e) == 0 &&
        std::binary_search(v.begin(), v.end(), x.substr(0, x.size() - e.size())))
      return true;
  }
  return false;
}

bool known_word(const std::string& word) {
  const auto& v = known_list();
  const auto& e = english_list();
  return std::binary_search(v.begin(), v.end(), word) || std::binary_search(e.begin(), e.end(), word);
}

std::vector<std::string> correct_spelling(const std::vector<std::string>& w, std::vector<SpellingFix>* fixes) {
  std::vector<std::string> out = w;
  for (std::string& x : out) {
    const bool letters =
        std::all_of(x.begin(), x.end(), [](char c) { return std::isalpha(static_cast<unsigned char>(c)); });
    if (x.size() < 4 || !letters || known_form(x)) continue;
    const std::string* found = nullptr;
    int count = 0;
    for (const auto* list : {&known_list(), &english_list()}) {
      for (const std::string& k : *list) {
        if (k.size() + 1 < x.size() || k.size() > x.size() + 1 || !within_one(x, k)) continue;
        found = list == &known_list() ? &k : nullptr;
        ++count;
      }
    }
    if (count != 1 || !found) continue;
    if (fixes) fixes->push_back({x, *found});
    x = *found;
  }
  return out;
}

}  // namespace meo::llm::detail
