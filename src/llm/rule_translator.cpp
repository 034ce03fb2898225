#include "meo/llm/rule_translator.hpp"

#include <algorithm>
#include <cstdlib>

#include "meo/core/program/parser.hpp"
#include "meo/core/program/printer.hpp"
#include "meo/core/program/validator.hpp"
#include "meo/core/query/motion_query.hpp"
#include "meo/core/rig/canonical_body.hpp"
#include "meo/core/session/session.hpp"
#include "rule_words.hpp"

namespace meo::llm {
using namespace detail;
using program::Op;
using program::OpKind;
using program::TimeExpr;
using program::TimeFn;

namespace {

TimeExpr global_time(const std::string& moment) {
  TimeExpr t;
  t.fn = TimeFn::kGlobalMoment;
  t.moment = moment;
  return t;
}

TimeExpr joint_time(TimeFn fn, const std::string& joint, const std::string& moment) {
  TimeExpr t;
  t.fn = fn;
  t.joint = joint;
  t.moment = moment;
  return t;
}

// When the instruction says the edit happens.
struct When {
  enum Kind { kNone, kGlobal, kFrame, kCurrent, kAction } kind = kNone;
  std::string moment;  // kGlobal
  long long frame = 0;
  TimeFn fn = TimeFn::kWhenJoint;  // kAction: when / as / before / after
  Action action = Action::kNone;
};

Translation not_understood(const std::string& what) {
  Translation t;
  t.kind = Translation::Kind::kNotUnderstood;
  t.message = what;
  return t;
}

class Reader {
 public:
  explicit Reader(const TranslationRequest& r) : req_(r), s_(*r.session), w_(tokenize(r.instruction)) {}

  Expected<Translation> read() {
    if (w_.empty()) {
      // Empty only when it is: text in another script (Cyrillic, CJK, ...) or only punctuation has
      // no word the rule translator knows.
      if (req_.instruction.find_first_not_of(" \t\r\n") == std::string::npos) {
        return not_understood("The instruction is empty; say what to change, for example \"kick higher\".");
      }
      return not_understood("The instruction \"" + req_.instruction +
                            "\" has no words the rule translator knows: it reads English (letters a-z), for "
                            "example \"kick higher\"; for other languages use an LLM translator (--llm).");
    }
    latest_ = s_.motion_count() - 1;
    if (auto meta = read_meta()) return *meta;
    split_time_clause();
    when_ = read_when();
    if (when_.kind == When::kAction && when_.action == Action::kNone) {
      return not_understood("I did not understand the moment \"" + time_words_ +
                            "\"; say for example \"after you kick\".");
    }
    amount_ = amount_of(w_);
    std::vector<Op> ops;
    std::string problem;
    if (!read_main(&ops, &problem)) {
      return not_understood(problem.empty()
                                ? "I did not understand \"" + req_.instruction +
                                      "\"; name a body part and a change, for example \"raise your left hand\"."
                                : problem);
    }
    return make(ops, latest_, grounded_.empty() ? "" : "the " + action_word_ + " is done with " + grounded_);
  }

 private:
  // ---- session history ----

  // The program that made the current state: follow the latest motion back through undos (copies)
  // to the edit it shows. With `limb` set, keep going back to one with a left or right joint of it.
  std::optional<program::Program> last_program(const std::string* limb = nullptr) const {
    int i = latest_;
    while (i >= 1) {
      const SessionEntry& e = s_.entry(i);
      if (!e.program.empty()) {
        auto p = program::parse_program(e.program);
        if (p.ok() && (!limb || has_side(*p, *limb))) return *p;
      }
      i = e.loaded_from;
    }
    return std::nullopt;
  }

  static bool has_side(const program::Program& p, const std::string& limb) {
    for (const Op& op : p.ops) {
      for (const std::string* j : {&op.joint, &op.target, &op.time.joint}) {
        if ((j->rfind("left_", 0) == 0 || j->rfind("right_", 0) == 0) && of_limb(*j, limb)) return true;
      }
    }
    return false;
  }

  Translation make(std::vector<Op> ops, int load, const std::string& reading) const {
    Translation t;
    t.program.function_name = "edit";
    t.program.load = "motion_" + std::to_string(load);
    t.program.save = s_.next_name();
    t.program.ops = std::move(ops);
    t.message = reading;
    return t;
  }

  std::optional<Translation> read_meta() {
    const std::string all = join(w_);
    static const char* undo[] = {"undo",   "undo that",   "undo it",        "go back",
                                 "revert", "revert that", "take that back", "undo the last edit",
                                 "back",   "never mind",  "nevermind"};
    for (const char* u : undo) {
      if (all == u) {
        if (latest_ == 0) return not_understood("There is nothing to undo: no edit has been made yet.");
        Translation t;
        t.kind = Translation::Kind::kRestore;
        t.restore = std::max(0, s_.entry(latest_).loaded_from);
        t.message = "undo: back to motion_" + std::to_string(t.restore);
        return t;
      }
    }
    auto last = last_program();
    const bool correction =
        has_any(w_, {"other", "opposite"}) && (has_any(w_, {"no", "not", "wrong", "instead"}) || w_.size() <= 5);
    if (correction) {
      // "the other leg" switches the legs only; "the other side" everything.
      std::string limb;
      for (const PartRef& part : find_parts(w_)) {
        if (part.part == Part::kFoot || part.part == Part::kKnee || part.part == Part::kHip) limb = "leg";
        if (part.part == Part::kHand || part.part == Part::kElbow || part.part == Part::kShoulder) limb = "arm";
      }
      auto sided = last_program(&limb);
      if (!sided) {
        return not_understood(last ? "No earlier edit has a left or right " +
                                         (limb.empty() ? std::string("side") : limb) + " to switch."
                                   : "There is no earlier edit to switch to the other side.");
      }
      program::Program p = *sided;
      bool changed = false;
      for (Op& op : p.ops) changed = mirror(&op, limb) || changed;
      if (!changed) return not_understood("The last edit has no left or right side to switch.");
      // The correction replaces the last edit: start again from the motion it was applied to.
      const int load = *program::motion_index(p.load);
      return make(p.ops, load, "the other side of the last edit, applied to " + p.load);
    }
    const bool again = all == "again" || has_phrase(w_, "do it again") || has_phrase(w_, "do that again") ||
                       has_phrase(w_, "once more") || all == "repeat" || all == "more" || all == "even more";
    // "higher", "even higher", "a bit more": only comparatives and intensity words.
    static const char* kComparative[] = {"higher", "lower",    "further", "farther", "more", "wider",
                                         "even",   "a",        "bit",     "little",  "lot",  "much",
                                         "way",    "slightly", "still",   "again",   ","};
    bool comparative_only = !w_.empty() && has_any(w_, {"higher", "lower", "further", "farther", "more", "wider"});
    for (const auto& x : w_) {
      bool ok = false;
      for (const char* c : kComparative) ok = ok || x == c;
      comparative_only = comparative_only && ok;
    }
    if ((again || comparative_only) && !has_any(w_, {"faster", "slower", "quicker"})) {
      if (!last) return not_understood("There is no earlier edit to repeat.");
      program::Program p = *last;
      const std::string amount = amount_of(w_);
      for (Op& op : p.ops) {
        if (amount != "normal") op.amount = amount;
        if (has(w_, "even")) op.amount = "a_lot";
      }
      return make(p.ops, latest_, "the last edit again, on motion_" + std::to_string(latest_));
    }
    return std::nullopt;
  }

  static bool of_limb(const std::string& joint, const std::string& limb) {
    if (limb.empty()) return true;
    const bool leg = joint.find("foot") != std::string::npos || joint.find("knee") != std::string::npos ||
                     joint.find("hip") != std::string::npos;
    return limb == "leg" ? leg : !leg;
  }

  static bool mirror(Op* op, const std::string& limb) {
    bool changed = false;
    auto flip = [&](std::string* name) {
      if (!of_limb(*name, limb)) return;
      if (name->rfind("left_", 0) == 0) {
        *name = "right_" + name->substr(5);
        changed = true;
      } else if (name->rfind("right_", 0) == 0) {
        *name = "left_" + name->substr(6);
        changed = true;
      }
    };
    flip(&op->joint);
    flip(&op->target);
    flip(&op->time.joint);
    if (op->end) flip(&op->end->joint);
    return changed;
  }

  static std::string join(const std::vector<std::string>& v) {
    std::string s;
    for (const auto& x : v) {
      if (x == ",") continue;
      s += (s.empty() ? "" : " ") + x;
    }
    return s;
  }

  // ---- time ----

  void split_time_clause() {
    main_ = w_;
    for (size_t i = 0; i < w_.size(); ++i) {
      static const char* conj[] = {"when", "as", "while", "after", "before", "once", "until"};
      bool is_conj = false;
      for (const char* c : conj) is_conj = is_conj || w_[i] == c;
      if (!is_conj) continue;
      // The clause names an action within the next few words ("after you kick", "before the punch").
      size_t end = i + 1;
      while (end < w_.size() && end < i + 5 && w_[end] != ",") ++end;
      if (first_action(w_, i + 1, end) == Action::kNone && !has_phrase(w_, "as you land")) continue;
      size_t stop = end;
      if (i == 0) {
        // Leading clause: it runs to the comma, or to just after the action word.
        stop = i + 1;
        while (stop < w_.size() && w_[stop] != "," && action_of(w_[stop]) == Action::kNone) ++stop;
        if (stop < w_.size() && w_[stop] != ",") ++stop;
      }
      time_clause_.assign(w_.begin() + static_cast<long>(i), w_.begin() + static_cast<long>(stop));
      main_.assign(w_.begin(), w_.begin() + static_cast<long>(i));
      main_.insert(main_.end(), w_.begin() + static_cast<long>(stop), w_.end());
      time_words_ = join(time_clause_);
      break;
    }
    main_.erase(std::remove(main_.begin(), main_.end(), ","), main_.end());
  }

  When read_when() {
    When wh;
    if (!time_clause_.empty()) {
      const std::string& c = time_clause_[0];
      wh.kind = When::kAction;
      wh.fn = c == "after" || c == "once"     ? TimeFn::kAfterJoint
              : c == "before" || c == "until" ? TimeFn::kBeforeJoint
              : c == "as" || c == "while"     ? TimeFn::kAsJoint
                                              : TimeFn::kWhenJoint;
      wh.action = first_action(time_clause_, 1);
      return wh;
    }
    const auto& m = main_;
    if (has_phrase(m, "the whole time") || has_phrase(m, "all the time") || has_any(m, {"throughout", "always"}) ||
        has_phrase(m, "the entire") || has_phrase(m, "all along") || has_phrase(m, "whole motion") ||
        has_phrase(m, "whole clip")) {
      wh.kind = When::kGlobal;
      wh.moment = "entire_motion";
    } else if (has_phrase(m, "at the start") || has_phrase(m, "at the beginning") || has_phrase(m, "to start") ||
               has_phrase(m, "at first") || has_phrase(m, "start of") || has_phrase(m, "beginning of")) {
      wh.kind = When::kGlobal;
      wh.moment = "start_of_motion";
    } else if (has_phrase(m, "at the end") || has_phrase(m, "end of") || has_phrase(m, "to finish") ||
               has_phrase(m, "at the finish") || has_phrase(m, "in the end")) {
      wh.kind = When::kGlobal;
      wh.moment = "end_of_motion";
    } else if (has_phrase(m, "in the middle") || has_any(m, {"halfway", "midway"}) || has_phrase(m, "middle of")) {
      wh.kind = When::kGlobal;
      wh.moment = "middle_of_motion";
    } else if (has_phrase(m, "right here") || has_phrase(m, "right now") || has_phrase(m, "this frame") ||
               has_phrase(m, "at this point") || has_any(m, {"here", "now"})) {
      wh.kind = When::kCurrent;
    } else if (int i = find_any(m, {"frame"});
               i >= 0 && i + 1 < static_cast<int>(m.size()) && !m[static_cast<size_t>(i + 1)].empty() &&
               std::all_of(m[static_cast<size_t>(i + 1)].begin(), m[static_cast<size_t>(i + 1)].end(), ::isdigit)) {
      wh.kind = When::kFrame;
      wh.frame = std::atoll(m[static_cast<size_t>(i + 1)].c_str());
    } else if (has_phrase(m, "top of the jump") || has_phrase(m, "top of your jump") ||
               has_phrase(m, "peak of the jump")) {
      wh.kind = When::kAction;
      wh.action = Action::kJump;
    } else if (has_phrase(m, "top of the kick") || has_phrase(m, "peak of the kick")) {
      wh.kind = When::kAction;
      wh.action = Action::kKick;
    }
    return wh;
  }

  // The joint and moment an action happens at.
  bool action_moment(Action a, std::string* joint, std::string* moment, std::string* problem) {
    switch (a) {
      case Action::kJump:
        *joint = "waist";
        *moment = "highest";
        return true;
      case Action::kSquat:
        *joint = "waist";
        *moment = "lowest";
        return true;
      case Action::kKick:
      case Action::kStep:
      case Action::kLand: {
        const Side s = action_side(a);
        *joint = joint_name(Part::kFoot, s);
        *moment = a == Action::kKick ? "highest" : "touches_ground";
        return true;
      }
      case Action::kPunch:
      case Action::kWave: {
        const Side s = action_side(a);
        *joint = joint_name(Part::kHand, s);
        *moment = a == Action::kPunch ? "furthest_from_body" : "highest";
        return true;
      }
      case Action::kNone:
        break;
    }
    *problem = "I did not understand which movement the instruction refers to.";
    return false;
  }

  // The side an action is done with: the context says, else the limb that does it most in the motion.
  Side action_side(Action a) {
    Side s = side_from_context(req_.context, a);
    if (s != Side::kUnknown) return s;
    const Motion& m = s_.motion(latest_);
    const MotionAnalysis an(m, s_.body_height());
    const bool legs = a == Action::kKick || a == Action::kStep || a == Action::kLand;
    const int l = legs ? canonical::kLeftAnkle : canonical::kLeftWrist;
    const int r = legs ? canonical::kRightAnkle : canonical::kRightWrist;
    auto peak = [&](int j) {
      const int f = *an.moment_frame(j, legs ? "highest" : "furthest_from_body");
      return legs ? an.height_of(f, j) - an.lowest(j) : an.distance_from_body(f, j);
    };
    s = peak(l) > peak(r) ? Side::kLeft : Side::kRight;
    if (grounded_.empty()) {
      action_word_ = legs ? (a == Action::kKick ? "kick" : "step") : (a == Action::kPunch ? "punch" : "wave");
      grounded_ = std::string(s == Side::kLeft ? "the left" : "the right") + (legs ? " leg" : " hand") +
                  " (it reaches furthest in motion_" + std::to_string(latest_) + "; the context did not say)";
    }
    return s;
  }

  bool single_time(TimeExpr* t, std::string* problem, Action fallback) {
    When wh = when_;
    if (wh.kind == When::kNone && fallback != Action::kNone) {
      wh.kind = When::kAction;
      wh.action = fallback;
    }
    switch (wh.kind) {
      case When::kNone:
        *t = global_time("entire_motion");
        return true;
      case When::kGlobal:
        *t = global_time(wh.moment);
        return true;
      case When::kFrame:
        t->fn = TimeFn::kAtFrame;
        t->frame = wh.frame;
        return true;
      case When::kCurrent:
        t->fn = TimeFn::kCurrentFrame;
        return true;
      case When::kAction: {
        std::string joint, moment;
        if (!action_moment(wh.action, &joint, &moment, problem)) return false;
        *t = joint_time(wh.fn, joint, moment);
        return true;
      }
    }
    return false;
  }

  bool interval(TimeExpr* start, std::optional<TimeExpr>* end, std::string* problem, Action fallback) {
    When wh = when_;
    if (wh.kind == When::kNone && fallback != Action::kNone) {
      wh.kind = When::kAction;
      wh.action = fallback;
      wh.fn = TimeFn::kAsJoint;
    }
    end->reset();
    switch (wh.kind) {
      case When::kNone:
        *start = global_time("entire_motion");
        return true;
      case When::kGlobal:
        if (wh.moment == "start_of_motion") {
          *start = global_time("start_of_motion");
          *end = global_time("middle_of_motion");
        } else if (wh.moment == "end_of_motion") {
          *start = global_time("middle_of_motion");
          *end = global_time("end_of_motion");
        } else {
          *start = global_time(wh.moment);
        }
        return true;
      case When::kFrame:
        start->fn = TimeFn::kAtFrame;
        start->frame = wh.frame;
        return true;
      case When::kCurrent:
        start->fn = TimeFn::kCurrentFrame;
        return true;
      case When::kAction: {
        std::string joint, moment;
        if (!action_moment(wh.action, &joint, &moment, problem)) return false;
        if (wh.fn == TimeFn::kAfterJoint) {
          *start = joint_time(TimeFn::kAfterJoint, joint, moment);
          *end = global_time("end_of_motion");
        } else if (wh.fn == TimeFn::kBeforeJoint) {
          *start = joint_time(TimeFn::kBeforeJoint, joint, moment);
          *end = joint_time(TimeFn::kWhenJoint, joint, moment);
        } else {
          *start = joint_time(TimeFn::kBeforeJoint, joint, moment);
          *end = joint_time(TimeFn::kAfterJoint, joint, moment);
        }
        return true;
      }
    }
    return false;
  }

  // ---- the edit itself ----

  // The sides a part refers to: explicit, plural, the action's limb, or unknown.
  bool sides(const PartRef& p, Action action, std::vector<Side>* out, std::string* problem) {
    out->clear();
    if (p.side == Side::kBoth) {
      *out = {Side::kLeft, Side::kRight};
      return true;
    }
    if (p.side != Side::kUnknown) {
      *out = {p.side};
      return true;
    }
    const bool leg = p.part == Part::kFoot || p.part == Part::kKnee || p.part == Part::kHip;
    Action a = action;
    if (a == Action::kNone) a = leg ? Action::kKick : Action::kPunch;
    const Side ctx = side_from_context(req_.context, a);
    if (ctx != Side::kUnknown && (action != Action::kNone || !req_.context.empty())) {
      *out = {ctx};
      return true;
    }
    if (action != Action::kNone) {
      *out = {action_side(action)};
      return true;
    }
    const char* word = p.part == Part::kHand ? "hand" : leg ? "leg" : p.part == Part::kElbow ? "elbow" : "shoulder";
    *problem = std::string("I did not understand which ") + word + " you mean; say \"left " + word + "\" or \"right " +
               word + "\".";
    return false;
  }

  Op op(OpKind kind, const std::string& joint, const std::string& dir) const {
    Op o;
    o.kind = kind;
    o.joint = joint;
    o.direction = dir;
    o.amount = amount_;
    return o;
  }

  bool read_main(std::vector<Op>* ops, std::string* problem) {
    const auto& m = main_;
    const auto parts = find_parts(m);
    Action action = first_action(m);
    // "swing your arms" is a movement of the arms, not the strike called a swing.
    if (action == Action::kPunch && has(m, "swing") && !parts.empty()) action = Action::kNone;
    reading_ = join(w_);

    // Speed.
    const bool fast =
        has_any(m, {"faster", "quicker", "quickly", "fast", "hurry", "sped", "rapidly"}) || has_phrase(m, "speed up");
    const bool slow = has_any(m, {"slower", "slowly", "slow"}) || has_phrase(m, "slow down");
    const bool pause = has_any(m, {"pause", "freeze", "stop", "halt", "wait"}) || has_phrase(m, "hold still");
    if ((fast || slow || pause) && (parts.empty() || action != Action::kNone)) {
      Op o;
      o.kind = OpKind::kChangeSpeed;
      o.speed = pause ? "pause" : fast ? "fast" : "slow";
      o.amount = amount_;
      if (pause) {
        if (!single_time(&o.time, problem, action)) return false;
        if (when_.kind == When::kNone && action == Action::kNone) {
          o.time = TimeExpr();
          o.time.fn = TimeFn::kCurrentFrame;
        }
      } else if (!interval(&o.time, &o.end, problem, action)) {
        return false;
      }
      ops->push_back(o);
      return true;
    }

    // Guard / cover / block the face (with the hands).
    if (has_any(m, {"guard", "cover", "protect", "block", "shield"}) &&
        std::any_of(parts.begin(), parts.end(), [](const PartRef& p) { return p.part == Part::kHead; })) {
      std::vector<Side> hands = {Side::kLeft, Side::kRight};
      for (const PartRef& p : parts) {
        if (p.part == Part::kHand && !sides(p, Action::kNone, &hands, problem)) return false;
      }
      for (Side s : hands) {
        Op o = op(OpKind::kRelativeTranslate, joint_name(Part::kHand, s), "in_front");
        o.target = "head";
        if (!interval(&o.time, &o.end, problem, Action::kNone)) return false;
        ops->push_back(o);
      }
      return true;
    }

    // Hands together / clap.
    if (has(m, "clap") || (has(m, "together") && !parts.empty() && parts[0].part == Part::kHand)) {
      Op o = op(OpKind::kRelativeTranslate, "left_hand", "contact");
      o.target = "right_hand";
      if (!interval(&o.time, &o.end, problem, Action::kNone)) return false;
      ops->push_back(o);
      return true;
    }

    // Keep a foot planted / a part still.
    if ((has_any(m, {"keep", "plant", "pin", "hold", "stay", "leave"}) || has(m, "planted")) &&
        (has_any(m, {"planted", "still", "place", "ground", "floor", "down", "fixed"}) || has(m, "plant"))) {
      if (parts.empty() || parts[0].part == Part::kWaist || has_phrase(m, "stay in place")) {
        Op o = op(OpKind::kFixJoint, "waist", "");
        o.target = "in_place";
        if (!interval(&o.time, &o.end, problem, Action::kNone)) return false;
        ops->push_back(o);
        return true;
      }
      const PartRef& p = parts[0];
      if (p.part != Part::kHand && p.part != Part::kFoot) {
        *problem =
            "I can keep a hand, a foot or the whole body in place, not the " + m[static_cast<size_t>(p.index)] + ".";
        return false;
      }
      std::vector<Side> ss;
      if (!sides(p, Action::kNone, &ss, problem)) return false;
      const bool ground = has_any(m, {"planted", "ground", "floor", "down", "plant"}) && p.part == Part::kFoot;
      for (Side s : ss) {
        Op o = op(OpKind::kFixJoint, joint_name(p.part, s), "");
        o.target = ground ? "ground" : "in_place";
        if (!interval(&o.time, &o.end, problem, Action::kNone)) return false;
        ops->push_back(o);
      }
      return true;
    }

    // Rotations by name.
    auto rotate_parts = [&](Part part, const std::string& dir, Action fallback) -> bool {
      const bool sided = part != Part::kWaist && part != Part::kHead && part != Part::kChest;
      std::vector<Side> ss = sided ? std::vector<Side>{Side::kLeft, Side::kRight} : std::vector<Side>{Side::kLeft};
      for (const PartRef& p : parts) {
        if (!sided) break;
        if (p.part == part || (part == Part::kShoulder && p.part == Part::kHand) ||
            (part == Part::kHip && (p.part == Part::kFoot || p.part == Part::kKnee)) ||
            (part == Part::kKnee && p.part == Part::kFoot) || (part == Part::kElbow && p.part == Part::kHand)) {
          if (!sides(p, fallback, &ss, problem)) return false;
          break;
        }
      }
      for (Side s : ss) {
        Op o = op(OpKind::kRotate, joint_name(part, s), dir);
        if (!single_time(&o.time, problem, fallback)) return false;
        ops->push_back(o);
      }
      return true;
    };
    auto named = [&](Part q) {
      return std::any_of(parts.begin(), parts.end(), [q](const PartRef& p) { return p.part == q; });
    };
    // A knee up (to the chest) is the hip flexing (and the knee folding).
    if (named(Part::kKnee) && has_any(m, {"up", "higher", "raise", "lift", "chest"})) {
      if (!rotate_parts(Part::kHip, "flex", action)) return false;
      if (has(m, "chest") && !rotate_parts(Part::kKnee, "flex", action)) return false;
      return true;
    }

    // Relative placement: "<part> above / on / in front of / next to / towards <target>".
    struct Rel {
      const char* phrase;
      const char* direction;
    };
    static const Rel rels[] = {{"above", "above"},      {"over", "above"},       {"below", "below"},
                               {"under", "below"},      {"underneath", "below"}, {"in front of", "in_front"},
                               {"behind", "behind"},    {"next to", "next_to"},  {"beside", "next_to"},
                               {"towards", "towards"},  {"toward", "towards"},   {"away from", "away"},
                               {"on", "contact"},       {"onto", "contact"},     {"touch", "contact"},
                               {"touching", "contact"}, {"against", "contact"},  {"to", "contact"}};
    if (parts.size() >= 2) {
      for (const Rel& r : rels) {
        if (!has_phrase(m, r.phrase)) continue;
        // The mover is the first hand/foot/waist named; the target is the part after the phrase.
        const auto pw = tokenize(r.phrase);
        int at = -1;
        for (size_t i = 0; i + pw.size() <= m.size() && at < 0; ++i) {
          if (std::equal(pw.begin(), pw.end(), m.begin() + static_cast<long>(i))) at = static_cast<int>(i);
        }
        const PartRef* mover = nullptr;
        const PartRef* target = nullptr;
        for (const PartRef& p : parts) {
          if (p.index > at && !target) target = &p;
        }
        for (const PartRef& p : parts) {
          if (&p == target) continue;
          if (!mover &&
              (p.part == Part::kHand || p.part == Part::kFoot || p.part == Part::kWaist || p.part == Part::kKnee)) {
            mover = &p;
          }
        }
        // "touch your knee" names only the target: the hand does it.
        if (!mover || !target) continue;
        Part mover_part = mover->part == Part::kKnee ? Part::kFoot : mover->part;
        std::vector<Side> ms;
        if (mover_part == Part::kWaist) {
          ms = {Side::kLeft};
        } else if (!sides(*mover, Action::kNone, &ms, problem)) {
          return false;
        }
        const bool fix = std::string(r.direction) == "contact" &&
                         (has_any(m, {"keep", "hold", "rest", "leave"}) || when_.moment == "entire_motion");
        for (Side s : ms) {
          std::string tj;
          if (target->part == Part::kHead || target->part == Part::kChest || target->part == Part::kWaist ||
              target->part == Part::kGround) {
            tj = joint_name(target->part, s);
          } else {
            // A target on the body: the same side as the mover unless the target names its side.
            Side ts = target->side == Side::kUnknown || target->side == Side::kBoth ? s : target->side;
            tj = joint_name(target->part, ts);
          }
          const std::string mj = joint_name(mover_part, s);
          if (tj == mj) continue;
          Op o = fix ? op(OpKind::kFixJoint, mj, "") : op(OpKind::kRelativeTranslate, mj, r.direction);
          o.target = tj;
          if (fix) o.amount = "normal";
          if (!interval(&o.time, &o.end, problem, Action::kNone)) return false;
          ops->push_back(o);
        }
        if (!ops->empty()) return true;
      }
    }

    if (has_any(m, {"bend", "bent", "flex"}) && named(Part::kKnee)) return rotate_parts(Part::kKnee, "flex", action);
    if (has_any(m, {"straighten", "straight", "lock", "extend"}) && (named(Part::kKnee) || named(Part::kFoot))) {
      return rotate_parts(Part::kKnee, "extend", action);
    }
    if (has_any(m, {"bend", "bent", "flex"}) && (named(Part::kElbow) || named(Part::kHand))) {
      return rotate_parts(Part::kElbow, "flex", action);
    }
    if (has_any(m, {"straighten", "straight", "extend"}) && (named(Part::kElbow) || named(Part::kHand))) {
      return rotate_parts(Part::kElbow, "extend", action);
    }
    if (has_phrase(m, "lean forward") || has_phrase(m, "bend forward") || has_phrase(m, "bend over") ||
        has_any(m, {"bow", "hunch", "slouch"}) || has_phrase(m, "lean in")) {
      return rotate_parts(Part::kWaist, "flex", action);
    }
    if (has_phrase(m, "lean back") || has_any(m, {"arch"}) || has_phrase(m, "bend back")) {
      return rotate_parts(Part::kWaist, "extend", action);
    }
    if (has_phrase(m, "look down") || has_any(m, {"nod"}) || has_phrase(m, "head down") || has_phrase(m, "chin down")) {
      return rotate_parts(Part::kHead, "flex", action);
    }
    if (has_phrase(m, "look up") || has_phrase(m, "head up") || has_phrase(m, "chin up")) {
      return rotate_parts(Part::kHead, "extend", action);
    }
    const bool arms = named(Part::kHand) && std::any_of(parts.begin(), parts.end(), [&](const PartRef& p) {
                        return p.part == Part::kHand &&
                               (m[static_cast<size_t>(p.index)] == "arm" || m[static_cast<size_t>(p.index)] == "arms");
                      });
    const bool sideways = has_phrase(m, "to the side") || has_phrase(m, "to the sides") ||
                          has_any(m, {"out", "wide", "wider", "spread", "open", "outward", "sideways"});
    if (arms && sideways) return rotate_parts(Part::kShoulder, "abduct", action);
    if (arms && has_any(m, {"in", "down", "lower", "inward", "by", "close"}))
      return rotate_parts(Part::kShoulder, "adduct", action);
    if (arms && has_any(m, {"raise", "lift", "up", "higher", "forward"}))
      return rotate_parts(Part::kShoulder, "flex", action);
    if (arms && has_any(m, {"back", "backward", "behind"})) return rotate_parts(Part::kShoulder, "extend", action);
    // The whole body up or down.
    if (has_any(m, {"squat", "crouch", "crouched", "duck", "sit"}) || has_phrase(m, "get low") ||
        has_phrase(m, "get lower") || has_phrase(m, "go low") || has_phrase(m, "go lower") ||
        has_phrase(m, "stay low") || has_phrase(m, "stay lower") || has_phrase(m, "lower your body") ||
        has_phrase(m, "lower your hips") || has_phrase(m, "hips down") || has_phrase(m, "bend down")) {
      Op o = op(OpKind::kTranslate, "waist", "down");
      if (!single_time(&o.time, problem, Action::kNone)) return false;
      ops->push_back(o);
      return true;
    }
    if (has_phrase(m, "stand taller") || has_phrase(m, "stand tall") || has_phrase(m, "stand up straight") ||
        has_phrase(m, "hips up") || has_phrase(m, "rise up")) {
      Op o = op(OpKind::kTranslate, "waist", "up");
      if (!single_time(&o.time, problem, Action::kNone)) return false;
      ops->push_back(o);
      return true;
    }

    // Directions for translations.
    std::string dir;
    if (has_any(m, {"higher", "up", "upward", "upwards", "raise", "lift", "high", "taller"})) dir = "up";
    if (has_any(m, {"lower", "down", "downward", "downwards", "drop", "low"})) dir = dir.empty() ? "down" : dir;
    if (has_any(m, {"forward", "forwards", "further", "farther", "longer", "harder", "extend", "reach"}) ||
        has_phrase(m, "in front")) {
      dir = dir.empty() ? "forward" : dir;
    }
    if (has_any(m, {"back", "backward", "backwards", "behind"})) dir = dir.empty() ? "backward" : dir;
    if (sideways || has_any(m, {"outward", "outwards", "apart"})) dir = dir.empty() ? "outward" : dir;
    if (has_any(m, {"in", "inward", "inwards", "closer", "narrower"})) dir = dir.empty() ? "inward" : dir;

    // Actions: "kick higher", "punch further", "jump higher", "step wider".
    if (action != Action::kNone && parts.empty()) {
      if (dir.empty()) {
        *problem = "I did not understand how to change the " +
                   std::string(action == Action::kKick    ? "kick"
                               : action == Action::kPunch ? "punch"
                               : action == Action::kJump  ? "jump"
                                                          : "movement") +
                   "; say for example higher, lower, further or faster.";
        return false;
      }
      std::string joint, moment;
      if (!action_moment(action, &joint, &moment, problem)) return false;
      if (action == Action::kJump || action == Action::kSquat) joint = "waist";
      if (joint == "waist" && (dir == "outward" || dir == "inward")) {
        *problem = "I did not understand which way to move the body; say higher, lower, forward or back.";
        return false;
      }
      Op o = op(OpKind::kTranslate, joint, dir);
      if (!single_time(&o.time, problem, action)) return false;
      ops->push_back(o);
      return true;
    }

    // "<part> <direction>": raise your left hand, move your feet apart, head forward.
    if (!parts.empty() && !dir.empty()) {
      const PartRef& p = parts[0];
      Part part = p.part;
      if (part == Part::kHip) part = Part::kWaist;
      if (part == Part::kHead || part == Part::kChest) {
        *problem =
            "I can move hands, feet and the whole body, or bend the head; I did not understand how to move the " +
            m[static_cast<size_t>(p.index)] + " " + dir + ".";
        return false;
      }
      if (part == Part::kWaist) {
        if (dir == "outward" || dir == "inward") {
          *problem = "I did not understand which way to move the body; say higher, lower, forward or back.";
          return false;
        }
        Op o = op(OpKind::kTranslate, "waist", dir);
        if (!single_time(&o.time, problem, action)) return false;
        ops->push_back(o);
        return true;
      }
      if (part != Part::kHand && part != Part::kFoot) {
        *problem =
            "I did not understand how to move the " + m[static_cast<size_t>(p.index)] + "; name a hand or a foot.";
        return false;
      }
      std::vector<Side> ss;
      if (!sides(p, action, &ss, problem)) return false;
      for (Side s : ss) {
        Op o = op(OpKind::kTranslate, joint_name(part, s), dir);
        if (!single_time(&o.time, problem, action)) return false;
        ops->push_back(o);
      }
      return true;
    }
    if (!parts.empty() && dir.empty()) {
      *problem = "I did not understand what to do with the " + m[static_cast<size_t>(parts[0].index)] +
                 "; say for example higher, lower, forward, back, out or in.";
    }
    return false;
  }

  const TranslationRequest& req_;
  const Session& s_;
  std::vector<std::string> w_, main_, time_clause_;
  std::string time_words_;
  When when_;
  std::string amount_ = "normal";
  std::string reading_, grounded_, action_word_;
  int latest_ = 0;
};

}  // namespace

Expected<Translation> RuleTranslator::translate(const TranslationRequest& request) {
  if (request.session == nullptr) return InvalidArgument("RuleTranslator: the request has no session");
  if (request.session->motion_count() == 0) return InvalidArgument("RuleTranslator: the session has no motion");
  Reader reader(request);
  auto t = reader.read();
  if (t.ok() && t->kind == Translation::Kind::kProgram) {
    Status s = program::validate_program(t->program);
    if (!s.ok()) return Status(StatusCode::kInternal, "RuleTranslator produced an invalid program: " + s.message());
  }
  return t;
}

}  // namespace meo::llm
