#include "meo/llm/prompt.hpp"

#include <cstdio>

#include "meo/core/engine/time_resolver.hpp"
#include "meo/core/program/typed_program.hpp"
#include "meo/core/program/vocabulary.hpp"
#include "meo/core/query/motion_query.hpp"
#include "meo/core/rig/canonical_body.hpp"
#include "rule_reader.hpp"
#include "rule_words.hpp"

namespace meo::llm {
namespace {

std::string list(const std::vector<std::string>& words) {
  std::string out = "[";
  for (size_t i = 0; i < words.size(); ++i) out += (i ? ", \"" : "\"") + words[i] + "\"";
  return out + "]";
}

// Every frame of a joint moment, in time (occurrence="all" as the time resolver reads it), so the
// model can write occurrence=N for "the second kick" (docs/MEO_LANGUAGE.md, "Repeated moments").
std::vector<int> occurrence_frames(const Motion& m, const MotionAnalysis& a, double body_height,
                                   const std::string& joint, const std::string& moment) {
  program::TimeExpr e;
  e.fn = program::TimeFn::kWhenJoint;
  e.joint = joint;
  e.moment = moment;
  e.occurrence = "all";
  auto typed = program::compile_time(e);
  if (!typed.ok()) return {};
  TimeContext ctx;
  ctx.motion = &m;
  ctx.analysis = &a;
  ctx.body_height = body_height;
  TimeResolver resolver(ctx);
  auto frames = resolver.resolve_all(*typed, -1);
  return frames.ok() ? *frames : std::vector<int>{};
}

}  // namespace

std::string api_stubs() {
  using namespace program;
  std::string s;
  s += "# The motion editing API. A program is one def: load_motion first, then MEO calls, then save_motion.\n";
  s += "# No other Python is allowed: no imports, loops, conditions, arithmetic or attribute access.\n";
  s += "JOINTS = " + list(joint_names()) + "\n";
  s += "ROTATING_JOINTS = " + list(editable_joints(OpKind::kRotate)) + "\n";
  s += "ROTATION_DIRECTIONS = [\"flex\", \"extend\", \"abduct\", \"adduct\"]  # abduct/adduct: shoulders and hips "
       "only\n";
  s += "MOVING_JOINTS = " + list(editable_joints(OpKind::kTranslate)) + "\n";
  s += "TRANSLATION_DIRECTIONS = " + list(directions_for(OpKind::kTranslate, "left_hand")) +
       "  # the waist: up, down, forward, backward\n";
  s += "RELATIONS = " + list(directions_for(OpKind::kRelativeTranslate, "left_hand")) +
       "  # the other joint may also be \"ground\"\n";
  s += "FIX_LOCATIONS = [\"ground\", \"in_place\"] + JOINTS\n";
  s += "SPEEDS = " + list(speeds()) + "\n";
  s += "AMOUNTS = " + list(amounts()) + "  # optional, default \"normal\"\n";
  s += "GLOBAL_MOMENTS = " + list(global_moments()) + "\n";
  s += "JOINT_MOMENTS = " + list(joint_moments()) + "  # touches_ground / leaves_ground: feet only\n\n";
  s += "def load_motion(name): ...   # \"motion_0\" is the source; any earlier motion may be loaded\n";
  s += "def save_motion(name): ...   # always the next free motion_N\n";
  s += "def do_rotate(joint, direction, time, amount=\"normal\"): ...\n";
  s += "def do_translate(joint, direction, time, amount=\"normal\"): ...   # in the character's facing frame\n";
  s += "def do_relative_translate(joint, target, direction, start_time, end_time=None, amount=\"normal\"): ...\n";
  s += "def do_fix_joint(joint, location, start_time, end_time=None): ...\n";
  s += "def do_change_speed(speed, start_time, end_time=None, amount=\"normal\"): ...\n";
  s += "def at_frame(n, is_verb=False): ...\n";
  s += "def at_global_moment(moment, is_verb=False): ...\n";
  s += "def when_joint(joint, moment, is_verb=False, occurrence=None): ...   # also as_joint, before_joint, "
       "after_joint\n";
  s += "# occurrence= picks one of a repeated moment (docs/MEO_LANGUAGE.md, \"Repeated moments\"): absent = the most "
       "extreme one, \"all\" = every one (do_rotate / do_translate only), 2 = the second in time, \"playhead\" = "
       "the one nearest get_current_frame().\n";
  s += "def get_current_frame(): ...   # the frame the user is looking at\n";
  s += "# is_verb=True: the edit is a movement that starts at that time and ends in a pose.\n";
  s += phrase_notes();
  return s;
}

// The rule grammar's vocabulary (src/llm/rule_words.cpp), so the two translators read people's words
// the same way.
std::string phrase_notes() {
  std::string s = "# How people say it (the same table the offline rule translator reads):\n";
  for (const auto& r : detail::phrase_rewrites()) {
    if (*r.note) s += std::string("#   ") + r.note + "\n";
  }
  s += "#   a limb word with a direction rotates its root joint:";
  for (const auto& d : detail::limb_directions()) {
    s += std::string(" ") + d.limb + " " + d.word + " = " + d.joint + " " + d.direction + ";";
  }
  s += "\n#   \"the second kick\" = occurrence=2, \"every punch\" = occurrence=\"all\", \"this kick\" / \"the kick "
       "here\" = occurrence=\"playhead\"; \"the last kick\" has no occurrence (they count from the first): say "
       "so instead of guessing.\n";
  return s;
}

std::string examples() {
  return R"(# Example 1. Context: a person steps forward and waves with the left hand.
# Instruction: "wave higher"
def edit():
    # the wave is the left hand at its highest point; move it up there
    load_motion("motion_0")
    do_translate("left_hand", "up", when_joint("left_hand", "highest"))
    save_motion("motion_1")

# Example 2 (refining the previous edit). Instruction: "even higher, and do it faster"
def edit():
    # build on motion_1: the same hand a lot higher, then speed up the wave around its peak
    load_motion("motion_1")
    do_translate("left_hand", "up", when_joint("left_hand", "highest"), amount="a_lot")
    do_change_speed("fast", before_joint("left_hand", "highest"), after_joint("left_hand", "highest"))
    save_motion("motion_2")

# Example 3 (correcting a misunderstanding). History: motion_1 raised the left hand.
# Instruction: "no, I meant the right hand"
def edit():
    # the left-hand edit was wrong: start again from motion_0, which did not have it
    load_motion("motion_0")
    do_translate("right_hand", "up", when_joint("right_hand", "highest"))
    save_motion("motion_2")

# Example 4 (undo). History: motion_2 was made from motion_1. Instruction: "undo that, and lean back instead"
def edit():
    # undo = load the motion before the last edit (motion_1) and apply the new edit to it
    load_motion("motion_1")
    do_rotate("waist", "extend", at_global_moment("entire_motion"))
    save_motion("motion_3")

# Example 5 (branching and timing). Context: a person jumps. Instruction:
# "from the original: after you land, keep your feet planted and put your hands on your hips"
def edit():
    # the original is motion_0; landing is when a foot touches the ground
    load_motion("motion_0")
    do_fix_joint("left_foot", "ground", after_joint("left_foot", "touches_ground"), at_global_moment("end_of_motion"))
    do_fix_joint("right_foot", "ground", after_joint("right_foot", "touches_ground"), at_global_moment("end_of_motion"))
    do_fix_joint("left_hand", "left_hip", after_joint("left_foot", "touches_ground"), at_global_moment("end_of_motion"))
    do_fix_joint("right_hand", "right_hip", after_joint("right_foot", "touches_ground"), at_global_moment("end_of_motion"))
    save_motion("motion_1")

# Example 6. Context: a person kicks with the right leg. Instruction: "bring your knee to your chest as you kick"
def edit():
    # the knee goes up by flexing the hip; folding the knee brings the shin under it
    load_motion("motion_0")
    do_rotate("right_hip", "flex", as_joint("right_foot", "highest"), amount="a_lot")
    do_rotate("right_knee", "flex", as_joint("right_foot", "highest"))
    save_motion("motion_1")
)";
}

std::string motion_summary(const Motion& m, double body_height) {
  const MotionAnalysis a(m, body_height);
  const double fps = a.fps();
  char buf[160];
  std::string out;
  struct Limb {
    const char* name;
    int joint;
  };
  const Limb limbs[] = {{"left_hand", canonical::kLeftWrist},
                        {"right_hand", canonical::kRightWrist},
                        {"left_foot", canonical::kLeftAnkle},
                        {"right_foot", canonical::kRightAnkle},
                        {"waist", canonical::kPelvis}};
  for (const Limb& l : limbs) {
    const int hi = *a.moment_frame(l.joint, "highest");
    const int lo = *a.moment_frame(l.joint, "lowest");
    std::snprintf(buf, sizeof buf, "#   %s: highest %.2f m at frame %d (%.2f s), lowest %.2f m at frame %d (%.2f s)\n",
                  l.name, a.height_of(hi, l.joint), hi, hi / fps, a.height_of(lo, l.joint), lo, lo / fps);
    out += buf;
    const bool hand = l.joint == canonical::kLeftWrist || l.joint == canonical::kRightWrist;
    std::vector<std::string> moments = {"highest", "lowest"};
    if (hand) moments.insert(moments.end(), {"furthest_from_body", "closest_to_body"});
    for (const std::string& moment : moments) {
      const std::vector<int> frames = occurrence_frames(m, a, body_height, l.name, moment);
      // One line per moment seen more than once, and the hands' distance moments always.
      if (frames.size() < 2 && !(hand && frames.size() == 1 && moment.find("_body") != std::string::npos)) continue;
      out += std::string("#   ") + l.name + " " + moment + " " + std::to_string(frames.size()) +
             (frames.size() == 1 ? " time (frame" : " times (frames");
      for (size_t i = 0; i < frames.size(); ++i) out += (i ? ", " : " ") + std::to_string(frames[i]);
      out += ")\n";
    }
  }
  for (int ankle : {canonical::kLeftAnkle, canonical::kRightAnkle}) {
    out += std::string("#   ") + (ankle == canonical::kLeftAnkle ? "left_foot" : "right_foot") + " on the ground:";
    const auto runs = a.contact_runs(ankle);
    if (runs.empty()) out += " never";
    for (const auto& r : runs) {
      std::snprintf(buf, sizeof buf, " frames %d-%d", r.first, r.last);
      out += buf;
    }
    out += "\n";
  }
  return out;
}

namespace {

// `text` on one line, at most 300 characters (a reading in the history).
std::string one_line(const std::string& text) {
  std::string out;
  for (char c : text) out += (c == '\n' || c == '\r') ? ' ' : c;
  return out.size() > 300 ? out.substr(0, 300) + "..." : out;
}

}  // namespace

std::vector<ChatMessage> build_prompt(const Session& s, const std::string& instruction, const std::string& context) {
  std::vector<ChatMessage> out;
  out.push_back({"system",
                 "You edit character animation by writing short programs in a motion editing API. Complete the "
                 "code: reply with one Python function in a ```python block, with short comments explaining your "
                 "choice of joints, directions and times. Use only the functions and words listed. To undo, or go back "
                 "to an earlier motion, load it and save it with no do_ calls. If the instruction cannot be written "
                 "with these functions, reply NOT_UNDERSTOOD: and the reason, instead of guessing; to ask the user "
                 "something first, reply QUESTION: and the question."});
  std::string u = api_stubs() + "\n" + examples() + "\n";
  char seconds[32];
  std::snprintf(seconds, sizeof seconds, "%.2f", s.motion(0).frame_count() / s.motion(0).fps());
  u += "# The session so far. motion_0 is the source motion (" + std::to_string(s.motion(0).frame_count()) +
       " frames at " + std::to_string(static_cast<int>(s.motion(0).fps() + 0.5)) + " fps, " + seconds + " s).\n";
  for (int i = 1; i < s.motion_count(); ++i) {
    const SessionEntry& e = s.entry(i);
    u += "# motion_" + std::to_string(i) + " was made from motion_" + std::to_string(e.loaded_from) + " by \"" +
         e.instruction + "\"" + (e.program.empty() ? " (a copy: undo)" : "") + ":\n";
    // How the instruction was read (the model's own comments or reasoning, for LLM edits), so the
    // next request sees why each program was written, not only what it does.
    if (!e.reading.empty()) u += "#   read as: " + one_line(e.reading) + "\n";
    if (!e.program.empty()) u += e.program;
  }
  u += "\n# Motion context: " + (context.empty() ? std::string("(none given)") : context) + "\n";
  u += detail::phase_notes(context);  // the motion's phases, as the rule translator reads them
  const int latest = s.motion_count() - 1;
  u += "# What motion_" + std::to_string(latest) + " does (" + std::to_string(s.motion(latest).frame_count()) +
       " frames; heights in metres above the floor):\n" + motion_summary(s.motion(latest), s.body_height());
  u += "# The playhead (get_current_frame(), \"here\", \"this kick\" = occurrence=\"playhead\") is at frame " +
       std::to_string(s.playhead()) + ".\n";
  u += "# Instruction: \"" + instruction + "\"\n";
  u += "# Load any of motion_0 to motion_" + std::to_string(s.motion_count() - 1) + " and save the result as \"" +
       s.next_name() + "\".\n";
  u += "def edit():\n";
  out.push_back({"user", u});
  return out;
}

}  // namespace meo::llm
