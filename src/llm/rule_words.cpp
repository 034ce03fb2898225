#include "rule_words.hpp"

#include <algorithm>
#include <cctype>

namespace meo::llm::detail {

std::vector<std::string> tokenize(const std::string& text) {
  std::vector<std::string> out;
  std::string cur;
  auto flush = [&] {
    if (!cur.empty()) out.push_back(cur);
    cur.clear();
  };
  for (char c0 : text) {
    const unsigned char c = static_cast<unsigned char>(c0);
    if (std::isalnum(c) || c == '_') {
      cur += static_cast<char>(std::tolower(c));
    } else if (c == '\'') {
      // don't -> dont
    } else if (c == '-') {
      flush();
    } else {
      flush();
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

// Time and intensity.
std::vector<PhraseRewrite> time_rewrites() {
  return {
      // Time.
      {"as soon as", "when", "\"as soon as X\" = when_joint(X)"},
      {"just before", "before", ""},
      {"right before", "before", ""},
      {"just after", "after", ""},
      {"right after", "after", ""},
      {"the ending", "the end", ""},
      {"pushes off", "leaves", "\"pushes off\", \"takes off\" = the foot leaves the ground (\"leaves_ground\")"},
      {"push off", "leave", ""},
      {"pushing off", "leaves", ""},
      {"takes off", "leaves", ""},
      {"take off", "leave", ""},
      {"taking off", "leaves", ""},
      {"lifts off", "leaves", ""},
      {"toes off", "leaves", ""},
      // Intensity.
      {"a touch", "slightly", "\"a touch\", \"a notch\", \"a tad\" = amount=\"slightly\""},
      {"a notch", "slightly", ""},
      {"a hair", "slightly", ""},
      {"a tad", "slightly", ""},
      {"a tiny bit", "slightly", ""},
      {"a smidge", "slightly", ""},
  };
}

// Speed and looking.
std::vector<PhraseRewrite> speed_rewrites() {
  return {
      // Speed.
      {"snappier", "faster", "\"snappier\", \"quicker\" = do_change_speed(\"fast\", ...)"},
      {"snappy", "faster", ""},
      {"quicker", "faster", ""},
      {"quick", "faster", ""},
      {"slow motion", "slower", ""},
      {"slo mo", "slower", ""},
      {"slow mo", "slower", ""},
      {"slomo", "slower", ""},
      {"speed it up", "faster", "\"speed it up\", \"slow it down\" = the whole clip faster / slower"},
      {"speed that up", "faster", ""},
      {"speed things up", "faster", ""},
      {"speed everything up", "faster", ""},
      {"slow it down", "slower", ""},
      {"slow things down", "slower", ""},
      {"slow everything down", "slower", ""},
      {"not enough", "more", ""},
      {"more hunched", "hunch more", ""},
      {"more slouched", "slouch more", ""},
      {"more stooped", "hunch more", ""},
      {"root", "pin", ""},
      {"quicken", "faster", ""},
      {"half speed", "slower", "\"half speed\", \"drag out\", \"more leisurely\" = slower; \"double speed\" = faster"},
      {"double speed", "faster", ""},
      {"twice as fast", "much faster", ""},
      {"drag out", "slower", ""},
      {"draw out", "slower", ""},
      {"more leisurely", "slower", ""},
      {"leisurely", "slower", ""},
      {"linger", "pause", "\"linger\", \"dwell\", \"hold for a beat\" = do_change_speed(\"pause\", ...)"},
      {"lingers", "pause", ""},
      {"dwell", "pause", ""},
      {"for a beat", "", ""},
      {"for a moment", "", ""},
      {"for a second", "", ""},
      {"quicken up", "faster", ""},
      {"accelerate", "faster", ""},
      {"hasten", "faster", ""},
      {"rush through", "faster", ""},
      {"rush", "faster", ""},
      {"decelerate", "slower", ""},
      // Looking: "glances down", "eyes up" = look down / up.
      {"glance", "look",
       "\"glance\", \"gaze\", \"peer\", \"eyes\" down / up = do_rotate(\"head\", \"flex\" / \"extend\")"},
      {"glances", "look", ""},
      {"glancing", "look", ""},
      {"gaze", "look", ""},
      {"gazes", "look", ""},
      {"peer", "look", ""},
      {"peers", "look", ""},
      {"stare", "look", ""},
      {"stares", "look", ""},
      {"eyes", "look", ""},
      {"looking", "look", ""},
      // Looking at a place below or above: the head down or up.
      {"look at the floor", "look down", "\"look at the floor\" / \"the ground\" / \"his feet\" = look down"},
      {"look at the ground", "look down", ""},
      {"look at his feet", "look down", ""},
      {"look at her feet", "look down", ""},
      {"look at the sky", "look up", ""},
      {"look at the ceiling", "look up", ""},
  };
}

// -ing forms read as the verb.
std::vector<PhraseRewrite> ing_rewrites() {
  return {
      // -ing forms read as the verb ("try leaning back" = lean back); "he leans" describes, it is not read.
      {"leaning", "lean", ""},
      {"bending", "bend", ""},
      {"lifting", "lift", ""},
      {"lowering", "lower", ""},
      {"dropping", "drop", ""},
      {"straightening", "straighten", ""},
      {"tilting", "tilt", ""},
      {"tucking", "tuck", ""},
      {"pulling", "pull", ""},
      {"pushing", "push", ""},
      {"nodding", "nod", ""},
      {"arching", "arch", ""},
      {"crouching", "crouch", ""},
      {"squatting", "squat", ""},
      {"sinking", "sink", ""},
      {"upper body", "torso", ""},
      {"more oomph", "bigger", "\"bigger\", \"more oomph\" on an action = higher (kick, jump) or further (punch)"},
      {"more power", "bigger", ""},
      {"more energy", "bigger", ""},
      {"more force", "bigger", ""},
      {"more punch", "bigger", ""},
      {"more pop", "bigger", ""},
      {"more snap", "bigger", ""},
      {"larger", "bigger", ""},
      {"crank up", "bigger", ""},
      {"amp up", "bigger", ""},
      {"beef up", "bigger", ""},
      {"pump up", "bigger", ""},
      {"tone down", "smaller", "\"tone it down\", \"dial it back\", \"not so much\" = the last edit, a smaller amount"},
      {"tone it down", "smaller", ""},
      {"tone that down", "smaller", ""},
      {"dial it back", "smaller", ""},
      {"dial that back", "smaller", ""},
      {"dial back", "smaller", ""},
      {"dial it down", "smaller", ""},
      {"ease off", "smaller", ""},
      {"ease up", "smaller", ""},
      {"not so much", "less", ""},
      {"not as much", "less", ""},
  };
}

// Directions and heights.
std::vector<PhraseRewrite> direction_rewrites() {
  return {
      // Directions.
      {"more height", "higher", "\"more height\", \"more air\" = up"},
      {"more air", "higher", ""},
      {"more reach", "further", ""},
      {"closer to the body", "inward", ""},
      {"in closer", "inward", ""},
      {"in closer to the body", "inward", ""},
      {"straight up", "up", ""},
      {"straight out", "out", ""},
      {"straight ahead", "forward", ""},
      {"up in front", "forward", "\"raise your arm forward\" / \"up in front\" = do_rotate(shoulder, \"flex\")"},
      {"out in front", "forward", ""},
      {"out to the sides", "sideways", "\"out to the side\" = do_rotate(shoulder or hip, \"abduct\")"},
      {"out to the side", "sideways", ""},
      {"to the sides", "sideways", ""},
      {"to the side", "sideways", ""},
      {"out sideways", "sideways", ""},
      {"across the body", "across", "\"across the body\" = \"adduct\"; \"behind you\" = \"extend\""},
      {"across your body", "across", ""},
      {"behind you", "back", ""},
      {"behind the back", "behind the waist", ""},
      {"behind your back", "behind your waist", ""},
      {"lock out", "straighten", ""},
      {"unbend", "straighten", ""},
      {"unfold", "straighten", ""},
      {"crook", "bend", ""},
      {"not so straight", "bend", ""},
      {"less straight", "bend", ""},
      {"not be so straight", "bend", ""},
      {"not be as straight", "bend", ""},
      {"not as straight", "bend", ""},
      {"not be so bent", "straighter", ""},
      {"not be as bent", "straighter", ""},
      {"not as bent", "straighter", ""},
      {"less bend", "straighten", "\"less bend in the knees\" = straighten them"},
      {"less of a bend", "straighten", ""},
      {"less bent", "straighter", ""},
      {"not so bent", "straighter", ""},
      {"bend at the hips", "bend forward", ""},
      {"bend at the waist", "bend forward", ""},
      {"hinge at the hips", "bend forward", ""},
      {"hinge forward", "bend forward", ""},
      {"where it is", "still", ""},
      {"where they are", "still", ""},
      {"in position", "in place", ""},
      {"twice as slow", "much slower", ""},
      {"half as fast", "much slower", ""},
      // A height named as a level is the direction only ("lift the arm up to shoulder height").
      {"to shoulder height", "", ""},
      {"to shoulder level", "", ""},
      {"at shoulder height", "", ""},
      {"to head height", "", ""},
      {"to chest height", "", ""},
      {"to waist height", "", ""},
      {"to hip height", "", ""},
      {"to eye level", "", ""},
      {"straighter", "straight", ""},
      {"soften", "bend", "\"soften the knees\", \"fold the arm\" = bend (\"flex\")"},
      {"fold", "bend", ""},
      {"the very", "the", ""},
  };
}

// Body parts named otherwise, and keeping a part from moving.
std::vector<PhraseRewrite> part_rewrites() {
  return {
      // "straighten the back": the back as a body part is the spine ("the back of the head" is not).
      {"the back", "the spine", ""},
      {"his back", "his spine", ""},
      {"her back", "her spine", ""},
      {"your back", "your spine", ""},
      {"their back", "their spine", ""},
      {"the back of", "the back of", ""},
      {"back straight", "spine straight", ""},
      {"straight back", "straight spine", ""},
      {"the back leg", "the back leg", ""},
      {"the back foot", "the back foot", ""},
      {"the back knee", "the back knee", ""},
      {"the back arm", "the back arm", ""},
      {"the back hand", "the back hand", ""},
      {"unlock", "bend", ""},
      {"less hunch", "lean back", ""},
      {"less hunched", "lean back", ""},
      {"less slouch", "lean back", ""},
      {"less slouched", "lean back", ""},
      {"less slouching", "lean back", ""},
      {"tip forward", "lean forward", ""},
      {"pitch forward", "lean forward", ""},
      {"tip back", "lean back", ""},
      {"fwd", "forward", ""},
      {"stand up tall", "stand tall", ""},
      {"clear the ground", "higher", ""},
      {"clear the floor", "higher", ""},
      {"full extension", "the peak", ""},
      {"the full extension", "the peak", ""},
      {"maximum extension", "the peak", ""},
      {"full reach", "the peak", ""},
      {"mid air", "in the air", ""},
      {"midair", "in the air", ""},
      {"in midair", "in the air", ""},
      {"dont slouch", "lean back", "\"don't slouch\" = lean back"},
      {"dont hunch", "lean back", ""},
      {"stop slouching", "lean back", ""},
      {"no slouching", "lean back", ""},
      {"stop hunching", "lean back", ""},
      // Keeping a part from moving: "stop the foot from sliding", "the foot should not move".
      {"from sliding", "still", "\"from sliding\", \"should not move\" = keep it in place (do_fix_joint)"},
      {"from slipping", "still", ""},
      {"from skating", "still", ""},
      {"from moving", "still", ""},
      {"from drifting", "still", ""},
      {"should not move", "stay still", ""},
      {"shouldnt move", "stay still", ""},
      {"must not move", "stay still", ""},
      {"doesnt move", "stays still", ""},
      {"dont move", "keep still", ""},
      {"stays put", "stays still", ""},
      {"stay put", "stay still", ""},
      {"get rid of", "undo", ""},
      {"keep going", "more", ""},
      {"not that much", "less", ""},
  };
}

// Also / too, and jumps.
std::vector<PhraseRewrite> also_rewrites() {
  return {
      // Also / too.
      {"as well", "too", "\"too\", \"as well\", \"also\": the other limb does what the first does"},
      {"as well as", "and", ""},
      {"plus", "and", ""},
      {"do the same with", "too", ""},
      {"do the same for", "too", ""},
      {"same for", "too", ""},
      {"same with", "too", ""},
      {"same on", "too", ""},
      {"same thing on", "too", ""},
      {"same thing with", "too", ""},
      {"same thing for", "too", ""},
      {"the same on", "too", ""},
      // Jumps.
      {"spring up", "jump", "\"hop\", \"leap\", \"jump\" as the action = do_translate(\"waist\", \"up\", time)"},
  };
}

// Every rewrite, in the order they are tried.
const std::vector<PhraseRewrite>& rewrite_table() {
  static const std::vector<PhraseRewrite> table = [] {
    std::vector<PhraseRewrite> t;
    for (auto part : {time_rewrites, speed_rewrites, ing_rewrites, direction_rewrites, part_rewrites, also_rewrites}) {
      std::vector<PhraseRewrite> p = part();
      t.insert(t.end(), p.begin(), p.end());
    }
    return t;
  }();
  return table;
}

// Descriptive notes ("his knees look too stiff", "the hips sit too low"): what is wrong, rewritten to
// the change that fixes it. Applied only when the sentence says no change of its own ("too high,
// bring it down" keeps "bring it down"), where the note is dropped. These are the notes of the pose,
// the size or the timing of a move ("too stiff", "not high enough", "sluggish", "too much").
std::vector<PhraseRewrite> pose_notes() {
  return {
      {"too stiff", "bend", "\"too stiff\" / \"too straight\" (a knee, an elbow) = bend it (\"flex\")"},
      {"too rigid", "bend", ""},
      {"too straight", "bend", ""},
      {"too locked", "bend", ""},
      {"too bent", "straighten", "\"too bent\" = straighten (\"extend\")"},
      {"too upright", "lean forward", "\"too upright\" = lean forward; \"too hunched\" = lean back"},
      {"too erect", "lean forward", ""},
      {"too hunched", "lean back", ""},
      {"too hunched over", "lean back", ""},
      {"too bent over", "lean back", ""},
      {"too stooped", "lean back", ""},
      {"too slouched", "lean back", ""},
      {"too slumped", "lean back", ""},
      {"too low", "higher", "\"too low\" = higher, \"too high\" = lower"},
      {"too high", "lower", ""},
      {"too far", "closer", ""},
      {"too wide", "narrower", ""},
      {"too narrow", "wider", ""},
      {"too fast", "slower", ""},
      {"too quick", "slower", ""},
      {"too quickly", "slower", ""},
      {"too rushed", "slower", ""},
      {"too slow", "faster", ""},
      {"too slowly", "faster", ""},
      {"too small", "bigger", ""},
      {"too big", "smaller", ""},
      {"stiff", "bend", ""},
      {"rigid", "bend", ""},
      {"hunched", "lean back", ""},
      {"hunched over", "lean back", ""},
      {"hunching", "lean back", ""},
      {"slouching", "lean back", ""},
      {"slouched", "lean back", ""},
      {"stooped", "lean back", ""},
      {"stooping", "lean back", ""},
      {"slumped", "lean back", ""},
      {"slumping", "lean back", ""},
      {"weak", "bigger", ""},
      {"drooping", "higher", "\"drooping\", \"sagging\" = higher"},
      {"droops", "higher", ""},
      {"sagging", "higher", ""},
      {"sags", "higher", ""},
      {"too close together", "wider apart", ""},
      {"too close to", "away from", ""},
      {"too far from", "towards", ""},
      {"high enough", "higher", "\"not high enough\" = higher; \"not bent enough\" = bend"},
      {"low enough", "lower", ""},
      {"far enough", "further", ""},
      {"wide enough", "wider", ""},
      {"bent enough", "bend", ""},
      {"straight enough", "straighten", ""},
      {"fast enough", "faster", ""},
      {"big enough", "bigger", ""},
      {"drags", "higher", "\"the foot drags\" = lift it higher"},
      {"dragging", "higher", ""},
      {"scuffs", "higher", ""},
      {"scuffing", "higher", ""},
      {"too close", "wider", ""},
      {"too far apart", "closer together", ""},
      {"feeble", "bigger", ""},
      {"timid", "bigger", ""},
      {"rushed", "slower", ""},
      {"hurried", "slower", ""},
      {"sluggish", "faster", ""},
      {"too much", "less", ""},
  };
}

// Notes of feet that slide on the ground ("the foot is sliding", "no skating"): keep them planted.
std::vector<PhraseRewrite> sliding_notes() {
  return {
      {"sliding", "keep planted", "\"the foot is sliding\" = keep it planted"},
      {"no sliding", "keep the feet planted", ""},
      {"no foot sliding", "keep the foot planted", ""},
      {"no skating", "keep the feet planted", ""},
      {"no foot skating", "keep the foot planted", ""},
      {"sliding around", "keep planted", ""},
      {"slides", "keep planted", ""},
      {"skating", "keep planted", ""},
      {"skates", "keep planted", ""},
      {"slipping", "keep planted", ""},
      {"slips", "keep planted", ""},
      {"drifting", "keep planted", ""},
      {"drifts", "keep planted", ""},
  };
}

// All the descriptive notes: the pose's, then the sliding feet's (apply_notes() takes the longest
// phrase that matches, so the order of the two does not matter).
const std::vector<PhraseRewrite>& note_table() {
  static const std::vector<PhraseRewrite> table = [] {
    std::vector<PhraseRewrite> v = pose_notes();
    const std::vector<PhraseRewrite> sliding = sliding_notes();
    v.insert(v.end(), sliding.begin(), sliding.end());
    return v;
  }();
  return table;
}

// States said of a part after a copula ("the kick is a little low", "his arms are straight"): the
// fix, as for note_rewrites().
const std::vector<PhraseRewrite>& state_table() {
  static const std::vector<PhraseRewrite> table = {
      {"low", "higher", "\"the kick is low\" = higher; \"his arms are straight\" = bend them"},
      {"high", "lower", ""},
      {"bent", "straighten", ""},
      {"straight", "bend", ""},
      {"slow", "faster", ""},
      {"fast", "slower", ""},
      {"narrow", "wider", ""},
      {"wide", "narrower", ""},
      {"small", "bigger", ""},
  };
  return table;
}

const std::vector<LimbDirection>& limb_direction_table() {
  static const std::vector<LimbDirection> table = {
      {"arm", "sideways", "shoulder", "abduct"}, {"arm", "across", "shoulder", "adduct"},
      {"arm", "forward", "shoulder", "flex"},    {"arm", "back", "shoulder", "extend"},
      {"arm", "behind", "shoulder", "extend"},   {"arm", "backward", "shoulder", "extend"},
      {"leg", "sideways", "hip", "abduct"},      {"leg", "across", "hip", "adduct"},
      {"leg", "cross", "hip", "adduct"},         {"leg", "over", "hip", "adduct"},
      {"leg", "forward", "hip", "flex"},         {"leg", "back", "hip", "extend"},
      {"leg", "behind", "hip", "extend"},        {"leg", "backward", "hip", "extend"},
  };
  return table;
}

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
            s == "base" || s == "idle" || s == "free") {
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

const std::vector<PhraseRewrite>& phrase_rewrites() { return rewrite_table(); }
const std::vector<PhraseRewrite>& note_rewrites() { return note_table(); }
const std::vector<PhraseRewrite>& state_rewrites() { return state_table(); }
const std::vector<LimbDirection>& limb_directions() { return limb_direction_table(); }

std::vector<std::string> normalize(const std::vector<std::string>& w) {
  std::vector<std::vector<std::string>> phrases;
  for (const PhraseRewrite& r : phrase_rewrites()) phrases.push_back(tokenize(r.phrase));
  std::vector<std::string> out;
  for (size_t i = 0; i < w.size();) {
    size_t best = phrase_rewrites().size(), len = 0;
    for (size_t k = 0; k < phrases.size(); ++k) {
      const auto& p = phrases[k];
      if (p.size() > len && i + p.size() <= w.size() &&
          std::equal(p.begin(), p.end(), w.begin() + static_cast<long>(i))) {
        best = k;
        len = p.size();
      }
    }
    if (best == phrase_rewrites().size()) {
      // "in front" without "of" is a direction, not the relation "in front of".
      if (w[i] == "in" && i + 1 < w.size() && w[i + 1] == "front" && (i + 2 >= w.size() || w[i + 2] != "of")) {
        out.push_back("forward");
        i += 2;
        continue;
      }
      out.push_back(w[i++]);
      continue;
    }
    for (const auto& x : tokenize(phrase_rewrites()[best].canonical)) out.push_back(x);
    i += len;
  }
  while (!out.empty() && (out[0] == "and" || out[0] == "then" || out[0] == "so" || out[0] == "ok" || out[0] == "okay" ||
                          out[0] == ",")) {
    out.erase(out.begin());
  }
  return out;
}

std::string amount_of(const std::vector<std::string>& w) {
  if (has_phrase(w, "a bit") || has_phrase(w, "a little") ||
      has_any(w, {"slightly", "somewhat", "little", "bit", "tad", "small", "tiny", "subtly", "gently", "lightly"})) {
    return "slightly";
  }
  if (has_phrase(w, "a lot") ||
      has_any(w, {"much", "way", "really", "very", "lots", "even", "far", "extremely", "hard", "harder", "more", "big",
                  "huge", "fully", "completely"}) ||
      has_phrase(w, "all the way")) {
    return "a_lot";
  }
  return "normal";
}

Action action_of(const std::string& x) {
  if (x == "kick" || x == "kicks" || x == "kicking" || x == "kicked") return Action::kKick;
  if (x == "punch" || x == "punches" || x == "punching" || x == "swing" || x == "swings" || x == "strike" ||
      x == "strikes" || x == "jab" || x == "hit" || x == "throw" || x == "slash" || x == "slashes" || x == "slashing" ||
      x == "shot" || x == "shoot" || x == "shoots" || x == "shooting" || x == "throws" || x == "jabs") {
    return Action::kPunch;
  }
  if (x == "jump" || x == "jumps" || x == "jumping" || x == "hop" || x == "hops" || x == "hopping" || x == "leap" ||
      x == "leaps" || x == "jumped" || x == "hopped") {
    return Action::kJump;
  }
  if (x == "land" || x == "lands" || x == "landing") return Action::kLand;
  if (x == "step" || x == "steps" || x == "stepping") return Action::kStep;
  if (x == "squat" || x == "squats" || x == "crouch" || x == "duck") return Action::kSquat;
  if (x == "wave" || x == "waves" || x == "waving") return Action::kWave;
  return Action::kNone;
}

Action first_action(const std::vector<std::string>& w, size_t from, size_t to) {
  for (size_t i = from; i < w.size() && i < to; ++i) {
    const Action a = action_of(w[i]);
    if (a != Action::kNone) return a;
  }
  return Action::kNone;
}

Side side_from_context(const std::string& context, Action action) {
  const auto w = tokenize(context);
  const bool legs = action == Action::kKick || action == Action::kStep || action == Action::kLand;
  for (size_t i = 0; i + 1 < w.size(); ++i) {
    if (w[i] != "left" && w[i] != "right") continue;
    const std::string& next = w[i + 1];
    const bool limb_leg = next == "leg" || next == "foot" || next == "kick" || next == "knee";
    const bool limb_arm = next == "hand" || next == "arm" || next == "fist" || next == "handed" || next == "punch" ||
                          next == "hook" || next == "jab";
    if ((legs && limb_leg) || (!legs && limb_arm)) return w[i] == "left" ? Side::kLeft : Side::kRight;
  }
  return Side::kUnknown;
}

namespace {

// The words the grammar compares tokens with in its own code (rule_translator.cpp, rule_emit.cpp,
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

std::string joint_name(Part part, Side side) {
  const std::string s = side == Side::kLeft ? "left_" : "right_";
  switch (part) {
    case Part::kHand:
      return s + "hand";
    case Part::kFoot:
      return s + "foot";
    case Part::kKnee:
      return s + "knee";
    case Part::kElbow:
      return s + "elbow";
    case Part::kShoulder:
      return s + "shoulder";
    case Part::kHip:
      return s + "hip";
    case Part::kHead:
      return "head";
    case Part::kChest:
      return "chest";
    case Part::kWaist:
      return "waist";
    case Part::kGround:
      return "ground";
    case Part::kNone:
      return "";
  }
  return "";
}

Side other(Side s) {
  if (s == Side::kLeft) return Side::kRight;
  if (s == Side::kRight) return Side::kLeft;
  return s;
}

}  // namespace meo::llm::detail
