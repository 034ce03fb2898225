#include "meo/llm/prompt.hpp"

#include <algorithm>
#include <cstdio>

#include "meo/core/engine/time_resolver.hpp"
#include "meo/core/program/typed_program.hpp"
#include "meo/core/program/vocabulary.hpp"
#include "meo/core/query/motion_query.hpp"
#include "meo/core/rig/canonical_body.hpp"
#include "notes_extremes.hpp"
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
       "extreme one, \"all\" = every one (on an interval op: on its start and its end, or no end), 2 = the second "
       "in time, \"playhead\" = "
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

// Each example's comments follow one template (the paper's reasoning, docs/NATURAL_LANGUAGE.md):
// restate the motion and the edit, list the joints, note the timing, say whether it is a verb.
// Together they use every operator and time function.

namespace {

// Examples 1-5: the conversation: an edit, refining it, correcting it, undo, branching.
std::string conversation_examples() {
  return R"(# Example 1. Context: a person steps forward and waves with the left hand. Instruction: "wave higher"
def edit():
    # motion and edit: a step and a left-hand wave; the wave reaches higher
    # joints: left_hand (the wave is that hand at its highest)
    # timing: the top of the wave; verb: no, a pose at that moment
    load_motion("motion_0")
    do_translate("left_hand", "up", when_joint("left_hand", "highest"))
    save_motion("motion_1")

# Example 2 (refining the previous edit). Instruction: "even higher, and do it faster"
def edit():
    # motion and edit: motion_1's higher wave; a lot higher again, and the wave sped up
    # joints: left_hand; the whole body's timing for the speed
    # timing: the peak, and from just before it to just after; verb: no
    load_motion("motion_1")
    do_translate("left_hand", "up", when_joint("left_hand", "highest"), amount="a_lot")
    do_change_speed("fast", before_joint("left_hand", "highest"), after_joint("left_hand", "highest"))
    save_motion("motion_2")

# Example 3 (correcting a misunderstanding). History: motion_1 raised the left hand.
# Instruction: "no, I meant the right hand"
def edit():
    # motion and edit: the left-hand edit was wrong; raise the right hand instead, from motion_0
    # joints: right_hand; timing: its highest point; verb: no
    load_motion("motion_0")
    do_translate("right_hand", "up", when_joint("right_hand", "highest"))
    save_motion("motion_2")

# Example 4 (undo). History: motion_2 was made from motion_1. Instruction: "undo that, and lean back instead"
def edit():
    # motion and edit: undo = motion_1, the motion before the last edit; then lean the trunk back
    # joints: waist (extend bends the trunk backward); timing: the entire motion; verb: no
    load_motion("motion_1")
    do_rotate("waist", "extend", at_global_moment("entire_motion"))
    save_motion("motion_3")

# Example 5 (branching). Context: a person jumps. Instruction:
# "from the original: after you land, keep your feet planted and put your left hand on your hip"
def edit():
    # motion and edit: a jump, from motion_0; after landing the feet stay down, the left hand on the hip
    # joints: left_foot, right_foot (fixed to the ground), left_hand (fixed to left_hip)
    # timing: landing (a foot touches the ground) to the end; verb: no, held poses
    load_motion("motion_0")
    do_fix_joint("left_foot", "ground", after_joint("left_foot", "touches_ground"), at_global_moment("end_of_motion"))
    do_fix_joint("right_foot", "ground", after_joint("right_foot", "touches_ground"), at_global_moment("end_of_motion"))
    do_fix_joint("left_hand", "left_hip", after_joint("left_foot", "touches_ground"), at_global_moment("end_of_motion"))
    save_motion("motion_1")

)";
}

// Examples 6-10: the body and time: joints together, a verb, repeated moments and the playhead.
std::string body_and_time_examples() {
  return R"(# Example 6. Context: a person kicks with the right leg. Instruction: "bring your knee to your chest as you kick"
def edit():
    # motion and edit: a right-leg kick; the knee comes up to the chest
    # joints: right_hip (flex lifts the knee), right_knee (flex folds the shin under it)
    # timing: as the kicking foot is highest; verb: no
    load_motion("motion_0")
    do_rotate("right_hip", "flex", as_joint("right_foot", "highest"), amount="a_lot")
    do_rotate("right_knee", "flex", as_joint("right_foot", "highest"))
    save_motion("motion_1")

# Example 7. Context: a person stands. Instruction: "start by raising your arms out to the side"
def edit():
    # motion and edit: standing; the arms rise sideways at the start
    # joints: left_shoulder, right_shoulder (abduct lifts an arm out to the side)
    # timing: frame 0; verb: yes, a movement that begins there and ends in the raised pose
    load_motion("motion_0")
    do_rotate("left_shoulder", "abduct", at_frame(0, is_verb=True))
    do_rotate("right_shoulder", "abduct", at_frame(0, is_verb=True))
    save_motion("motion_1")

# Example 8. Context: a person kicks twice with the right leg. Instruction:
# "in the second kick keep your right hand above your head, and slow down from here"
def edit():
    # motion and edit: two right kicks; the hand held over the head in the second, then slower
    # joints: right_hand (relative to head); the whole body's timing
    # timing: the second kick, occurrence=2, its start to its end; the playhead, get_current_frame(); verb: no
    load_motion("motion_0")
    do_relative_translate("right_hand", "head", "above", before_joint("right_foot", "highest", occurrence=2), after_joint("right_foot", "highest", occurrence=2))
    do_change_speed("slow", get_current_frame())
    save_motion("motion_1")

# Example 9. Context: a person punches several times. Instruction: "every punch further"
def edit():
    # motion and edit: repeated right-hand punches; each one reaches further
    # joints: right_hand; timing: each punch's furthest point, occurrence="all"; verb: no
    load_motion("motion_0")
    do_translate("right_hand", "forward", when_joint("right_hand", "furthest_from_body", occurrence="all"))
    save_motion("motion_1")

# Example 10. Context: a person kicks three times. Instruction: "make this kick higher"
def edit():
    # motion and edit: three right kicks; the one the user is looking at goes higher
    # joints: right_foot; timing: the kick nearest the playhead, occurrence="playhead"; verb: no
    load_motion("motion_0")
    do_translate("right_foot", "up", when_joint("right_foot", "highest", occurrence="playhead"))
    save_motion("motion_1")
)";
}

}  // namespace

std::string examples() { return conversation_examples() + body_and_time_examples(); }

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

// The first `bytes` bytes of `text`, or fewer, never ending inside a UTF-8 character (the request
// is JSON, which must stay valid UTF-8).
std::string utf8_prefix(const std::string& text, size_t bytes) {
  if (text.size() <= bytes) return text;
  size_t end = bytes;
  while (end > 0 && (static_cast<unsigned char>(text[end]) & 0xC0) == 0x80) --end;
  return text.substr(0, end);
}

// `text` on one line, at most 300 bytes (a reading in the history).
std::string one_line(const std::string& text) {
  std::string out;
  for (char c : text) out += (c == '\n' || c == '\r') ? ' ' : c;
  return out.size() > 300 ? utf8_prefix(out, 300) + "..." : out;
}

// "motion_N was made from motion_M by "...":" and its reading, one entry of the history.
std::string history_line(const Session& s, int i) {
  const SessionEntry& e = s.entry(i);
  std::string u = "# motion_" + std::to_string(i) + " was made from motion_" + std::to_string(e.loaded_from) +
                  " by \"" + one_line(e.instruction) + "\"" + (e.program.empty() ? " (a copy: undo)" : "") + ":\n";
  // How the instruction was read (the model's own comments or reasoning, for LLM edits), so the
  // next request sees why each program was written, not only what it does.
  if (!e.reading.empty()) u += "#   read as: " + one_line(e.reading) + "\n";
  return u;
}

}  // namespace

std::string session_history(const Session& s, const HistoryLimits& limits) {
  const int last = s.motion_count() - 1;
  const int full_from = std::max(1, last - limits.full_programs + 1);  // these keep their programs
  const int lines_from = std::max(1, full_from - limits.summary_lines);
  std::string u;
  if (lines_from > 1) {
    // The oldest edits in one line: their instructions, each cut short, within a fixed length.
    std::string said;
    for (int i = 1; i < lines_from; ++i)
      said += (said.empty() ? "\"" : ", \"") + one_line(s.entry(i).instruction) + "\"";
    if (said.size() > 400) said = utf8_prefix(said, 400) + "...";
    u += "# motion_1 to motion_" + std::to_string(lines_from - 1) + ": " + std::to_string(lines_from - 1) +
         " earlier edits, summarised (" + said + ")\n";
  }
  for (int i = lines_from; i <= last; ++i) {
    u += history_line(s, i);
    if (i >= full_from && !s.entry(i).program.empty()) u += s.entry(i).program;
  }
  return u;
}

std::vector<ChatMessage> build_prompt(const Session& s, const std::string& instruction, const std::string& context,
                                      int from) {
  std::vector<ChatMessage> out;
  out.push_back({"system",
                 "You edit character animation by writing short programs in a motion editing API. Complete the "
                 "code: reply with one Python function in a ```python block, its comments reasoning as the "
                 "examples do (the motion and the edit, the joints, the timing, whether it is a verb). Use only the "
                 "functions and words listed. To undo, or go back "
                 "to an earlier motion, load it and save it with no do_ calls. If the instruction cannot be written "
                 "with these functions, reply NOT_UNDERSTOOD: and the reason, instead of guessing; to ask the user "
                 "something first, reply QUESTION: and the question."});
  std::string u = api_stubs() + "\n" + examples() + "\n";
  char seconds[32];
  std::snprintf(seconds, sizeof seconds, "%.2f", s.motion(0).frame_count() / s.motion(0).fps());
  u += "# The session so far. motion_0 is the source motion (" + std::to_string(s.motion(0).frame_count()) +
       " frames at " + std::to_string(static_cast<int>(s.motion(0).fps() + 0.5)) + " fps, " + seconds + " s).\n";
  u += session_history(s);
  u += "\n# Motion context: " + (context.empty() ? std::string("(none given)") : context) + "\n";
  const int latest = from >= 0 ? from : s.motion_count() - 1;
  // The motion's phases, as the rule translator reads them: the context's movement, else the clip's own.
  const std::string phases = detail::phase_notes(context);
  u += phases.empty() ? detail::clip_phase_notes(s.motion(latest), s.body_height()) : phases;
  u += "# What motion_" + std::to_string(latest) + " does (" + std::to_string(s.motion(latest).frame_count()) +
       " frames; heights in metres above the floor):\n" + motion_summary(s.motion(latest), s.body_height());
  u += "# The playhead (get_current_frame(), \"here\", \"this kick\" = occurrence=\"playhead\") is at frame " +
       std::to_string(s.playhead()) + ".\n";
  u += "# Instruction: \"" + instruction + "\"\n";
  if (from >= 0) {
    u += "# Edit motion_" + std::to_string(from) + ": load it and save the result as \"" + s.next_name() + "\".\n";
  } else {
    u += "# Load any of motion_0 to motion_" + std::to_string(s.motion_count() - 1) + " and save the result as \"" +
         s.next_name() + "\".\n";
  }
  u += "def edit():\n";
  out.push_back({"user", u});
  return out;
}

}  // namespace meo::llm
