// The shared vocabulary's phrase tables (rule_words.hpp; docs/NATURAL_LANGUAGE.md, "How an instruction is
// read"): phrases people use rewritten to the grammar's words, descriptive notes, states after a copula, and
// limb directions; normalize() applies the rewrites.
#include <algorithm>

#include "rule_words.hpp"

namespace meo::llm::detail {

namespace {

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

}  // namespace meo::llm::detail
