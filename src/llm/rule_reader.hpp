// The RuleTranslator's reader (docs/NATURAL_LANGUAGE.md, "How an
// instruction is read"): a small semantic parser in named stages, each a function returning Expected:
//   words   -> clauses  (split_clauses: "X and Y", "X, then Y"; the time clause "when the X is highest";
//                        rule_clauses.cpp)
//   clauses -> frames   (read_frame: action, body parts, sides, direction words, intensity, timing, scope;
//                        rule_frames.cpp)
//   frames  -> resolved (resolve: pronouns and "too" / "the other hand" from the context string and the
//                        session's history, the side from the motion when the context names none;
//                        rule_frames.cpp, rule_history.cpp, rule_sides.cpp)
//   resolved -> ops     (emit_*: speed, posture, relation, rotation, translation; rule_emit.cpp,
//                        rule_relations.cpp)
// read() runs them in order (rule_translator.cpp); the word tests they share: rule_text.hpp.
// An error Status from a stage is "not understood": its message is the one sentence the user sees.
// Private to src/llm.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "meo/core/session/session.hpp"
#include "meo/core/session/translator.hpp"
#include "rule_words.hpp"

namespace meo {
class MotionAnalysis;
}

namespace meo::llm::detail {

using Words = std::vector<std::string>;

// When the instruction says an edit happens.
struct When {
  enum Kind { kNone, kGlobal, kFrame, kCurrent, kAction, kJoint } kind = kNone;
  std::string moment;  // kGlobal: start_of_motion ...; kJoint: highest ...
  long long frame = 0;
  program::TimeFn fn = program::TimeFn::kWhenJoint;  // kAction / kJoint: when / as / before / after
  Action action = Action::kNone;                     // kAction
  std::string joint;                                 // kJoint
  // kAction / kJoint: which occurrence of a repeated moment ("the second kick"): "" the most extreme,
  // "all", "playhead" or a number (docs/MEO_LANGUAGE.md, "Repeated moments").
  std::string occurrence;
};

struct Clause {
  Words words;
  bool after_then = false;  // "..., then Y": Y does not share the time of X
};

struct Frame {
  Words words;  // the clause without its time phrase
  std::vector<PartRef> parts;
  Action action = Action::kNone;
  When when;
  bool own_time = false;  // the clause said its own time
  std::string amount = "normal";
  bool also = false;     // too / also / both: the other limb does what the first does
  bool pronoun = false;  // it / one / them
  bool after_then = false;
  std::vector<program::Op> copied;  // an elliptic "the right hand too": the last edit on the named side
};

class Reader {
 public:
  explicit Reader(const TranslationRequest& r);
  Expected<Translation> read();

 private:
  // Stages: clauses (rule_clauses.cpp), frames and their resolution (rule_frames.cpp), times shared between
  // clauses (rule_translator.cpp), the program (rule_emit.cpp).
  Expected<When> take_time_clause(Words* w);
  Expected<std::vector<Clause>> split_clauses(const Words& w) const;
  Expected<Frame> read_frame(const Clause& c, const When& shared);
  Expected<Frame> resolve(Frame f);
  void share_times(std::vector<Frame>* frames) const;
  Expected<std::vector<program::Op>> emit(const Frame& f);
  // Pieces of the stages: time phrases (rule_clauses.cpp); scope, pronouns, "too", sides (rule_frames.cpp); the
  // session's history (rule_history.cpp); make() (rule_translator.cpp).
  When read_global_time(Words* w) const;
  bool read_extreme_time(Words* w, When* wh) const;
  bool limb_in_the_air(Words* w, When* wh) const;
  Expected<When> read_clause_time(const Words& clause);
  std::string read_time_count(Words* w) const;
  Expected<When> read_clause_moment(const Words& clause);
  bool sided_action_time(const Words& clause, Action a, When* wh);
  Expected<std::string> read_scope(Words* w) const;
  Status resolve_also(Frame* f);
  void resolve_pronoun(Frame* f);
  void resolve_sides(Frame* f);
  std::optional<PartRef> context_part(Part like) const;
  std::optional<Translation> read_meta();
  std::optional<Translation> read_side_swap(const std::optional<program::Program>& last);
  std::optional<Translation> read_repeat(const std::optional<program::Program>& last, const std::string& all);
  std::optional<Translation> read_undo();
  std::optional<Translation> read_followup(const std::optional<program::Program>& last);  // rule_followups.cpp
  std::optional<Translation> read_rotation_back(const std::optional<program::Program>& last);
  std::optional<Translation> read_part_instead(const std::optional<program::Program>& last);
  std::optional<Translation> read_part_too(const std::optional<program::Program>& last);
  std::optional<Translation> read_both_sides(const std::optional<program::Program>& last);  // rule_followups.cpp
  std::optional<Translation> read_less(const std::optional<program::Program>& last);
  std::optional<program::Program> last_program(const std::string* limb = nullptr) const;
  program::Program last_moving_program(const program::Program& last) const;  // rule_followups.cpp
  Translation make(std::vector<program::Op> ops, int load, const std::string& reading) const;
  // Side and moment resolution (rule_sides.cpp; interval() too).
  Expected<std::pair<std::string, std::string>> action_moment(Action a);
  Side action_side(Action a);
  Side motion_side(Part part, const std::string& why, bool clear_only = false);
  Status sides(const PartRef& p, Action action, std::vector<Side>* out);
  Status single_time(program::TimeExpr* t, Action fallback) const;
  // The motion's phases (rule_phases.cpp).
  std::optional<When> motion_phase(bool top);
  bool read_phase_time(Words* w, When* wh);
  bool named_movement_top(Words* w, When* wh);
  void place_at_phase(const Frame& f, std::vector<program::Op>* ops);
  void place_at_motion_phase(const Frame& f, std::vector<program::Op>* ops);
  bool place_in_named_movement(std::vector<program::Op>* ops);
  void every_named_occurrence(std::vector<program::Op>* ops);
  bool place_at_action(int move, std::vector<program::Op>* ops);
  bool place_by_context_move(int move, std::vector<program::Op>* ops);
  // The clip's own extremes (notes_extremes.cpp).
  const MotionAnalysis& analysis();  // the latest motion's, built once per reading
  bool short_take() const;           // at most 8 s: one movement, whose extremes the note can mean
  bool place_at_motion_extreme(std::vector<program::Op>* ops, bool less);
  bool place_ground_reach(std::vector<program::Op>* ops);
  bool read_landing_phrase(Words* w, When* wh);
  std::optional<When> clip_phase(bool top);
  Expected<bool> emit_bounce(const Frame& f, std::vector<program::Op>* ops);
  Expected<bool> emit_hold(const Frame& f, std::vector<program::Op>* ops);
  std::optional<When> held_phase();
  Expected<bool> emit_arm_swing(const Frame& f, std::vector<program::Op>* ops);
  Side raise_side();
  // Times named by what the motion does (rule_motion_times.cpp).
  std::optional<When> motion_clause_time(const Words& clause, program::TimeFn fn);
  std::optional<When> take_off_time(bool before);
  std::optional<When> landing_time();
  bool place_in_gait(const Frame& f, std::vector<program::Op>* ops);
  bool place_in_jump(const Frame& f, std::vector<program::Op>* ops);
  Status interval(program::TimeExpr* start, std::optional<program::TimeExpr>* end, Action fallback) const;
  // Emitters (rule_emit.cpp; emit_relation: rule_relations.cpp): each returns true when the frame was its kind
  // of edit.
  Expected<bool> emit_speed(const Frame& f, std::vector<program::Op>* ops);
  Expected<bool> emit_posture(const Frame& f, std::vector<program::Op>* ops);
  Expected<bool> emit_relation(const Frame& f, std::vector<program::Op>* ops);
  Expected<bool> emit_rotation(const Frame& f, std::vector<program::Op>* ops);
  std::optional<Expected<bool>> emit_knee(const Frame& f, std::vector<program::Op>* ops);
  Expected<bool> emit_torso_head(const Frame& f, std::vector<program::Op>* ops);
  Expected<bool> emit_translation(const Frame& f, std::vector<program::Op>* ops);
  Expected<bool> emit_action_translation(const Words& m, Action action, std::string dir, std::vector<program::Op>* ops);
  Expected<bool> rotate_parts(const Frame& f, Part part, const std::string& dir, std::vector<program::Op>* ops);
  program::Op op(program::OpKind kind, const std::string& joint, const std::string& dir) const;

  const TranslationRequest& req_;
  const Session& s_;
  Words raw_, w_;
  int latest_ = 0;
  // The frame being emitted (single_time / interval read its time and amount).
  When when_;
  std::string amount_ = "normal";
  std::vector<std::string> notes_;  // assumptions, for the explanation
  std::string time_words_;
  std::optional<PartRef> previous_part_;
  bool through_motion_ = false;                     // "as he runs": the time clause is the whole motion, every cycle
  std::optional<program::TimeExpr> placed_;         // the phase an earlier clause's change was placed at
  std::shared_ptr<const MotionAnalysis> analysis_;  // analysis(): FK of the latest motion, once
  Side said_arm_ = Side::kUnknown, said_leg_ = Side::kUnknown;  // the sides the frame being emitted names  // the first
                                                                // part of the previous clause ("... and lower it")
};

// What the context says the motion does, as the kind of its main movement (rule_phases.cpp); a
// walk, run or jog is a gait (rule_motion_times.cpp).
enum class Move { kNone, kRaise, kBow, kKick, kPunch, kJump, kSquat, kReach };
Move main_move(const std::string& context);
bool gait_context(const std::string& context);

// The limb of what the context says the motion does ("a person raises the right hand": "hand"; a
// kick: "foot"; a jump or squat: "hips"), or "" (rule_phases.cpp).
std::string main_limb(const std::string& context);
// The same phases as lines for the LLM prompt (prompt.cpp), or "" when the context names none.
std::string phase_notes(const std::string& context);

// The operations in words: "move the right foot up when the right foot is highest" (rule_explain.cpp).
std::string explain(const std::vector<program::Op>& ops);

bool of_limb(const std::string& joint, const std::string& limb);
bool mirror(program::Op* op, const std::string& limb);
// Both limbs doing plural actions ("the punches are too high" on "a right then a left punch"): each
// op is timed at its own limb's moment, not the other's (rule_sides.cpp).
void own_side_times(std::vector<program::Op>* ops);
std::string join(const Words& v);
program::TimeExpr global_time(const std::string& moment);
program::TimeExpr joint_time(program::TimeFn fn, const std::string& joint, const std::string& moment);

}  // namespace meo::llm::detail
