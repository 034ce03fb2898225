#include "meo/core/session/session.hpp"

#include <algorithm>
#include <cmath>
#include <unordered_set>

#include "meo/core/engine/time_warp.hpp"
#include "meo/core/limits.hpp"
#include "meo/core/metrics/metrics.hpp"
#include "meo/core/program/program_json.hpp"
#include "meo/core/query/motion_query.hpp"
#include "meo/core/rig/canonical_body.hpp"
#include "session_memory.hpp"

namespace meo {

namespace {

// "motion_1 to motion_4, motion_7": the indices (ascending) as names, runs joined.
std::string names(const std::vector<int>& indices) {
  std::string out;
  for (size_t i = 0; i < indices.size();) {
    size_t j = i;
    while (j + 1 < indices.size() && indices[j + 1] == indices[j] + 1) ++j;
    out += (out.empty() ? "" : ", ") + std::string("motion_") + std::to_string(indices[i]);
    if (j > i) out += (j == i + 1 ? ", motion_" : " to motion_") + std::to_string(indices[j]);
    i = j + 1;
  }
  return out;
}

std::vector<double> identity_times(const Motion& m) {
  std::vector<double> t(static_cast<size_t>(m.frame_count()));
  for (int f = 0; f < m.frame_count(); ++f) t[static_cast<size_t>(f)] = f / m.fps();
  return t;
}

}  // namespace

Expected<Session> Session::from_source(const Motion& source, const RetargetOptions& options) {
  auto r = retarget_to_canonical(source, options);
  if (!r.ok()) return r.status();
  Session s;
  s.source_ = source;
  s.binding_ = r->binding;
  s.body_height_ = r->binding.body_height;
  s.floor_ = MotionAnalysis(r->motion, s.body_height_).body().floor;
  SessionEntry e;
  e.source_times = identity_times(r->motion);
  e.motion = std::move(r->motion);
  s.entries_.push_back(std::move(e));
  return s;
}

Expected<Session> Session::from_canonical(const Motion& canonical_motion, double body_height) {
  if (canonical_motion.joint_count() != canonical::kJointCount) {
    return InvalidArgument("session: the motion must be on the canonical body (22 joints)");
  }
  if (canonical_motion.frame_count() < 2) return InvalidArgument("session: the motion needs at least 2 frames");
  Session s;
  s.body_height_ = body_height > 0 ? body_height : estimate_body_height(canonical_motion.skeleton());
  s.floor_ = MotionAnalysis(canonical_motion, s.body_height_).body().floor;
  SessionEntry e;
  e.motion = canonical_motion;
  e.source_times = identity_times(canonical_motion);
  s.entries_.push_back(std::move(e));
  return s;
}

Expected<Motion> Session::motion_on_source_rig(int index) const {
  if (index < 0 || index >= motion_count()) {
    return OutOfRange("session: motion_" + std::to_string(index) +
                      " does not exist (the session has motion_0 to motion_" + std::to_string(motion_count() - 1) +
                      ")");
  }
  if (const std::string why = dropped_reason(index, "session"); !why.empty()) return OutOfRange(why);
  const SessionEntry& e = entry(index);
  if (!binding_) return e.motion;
  const Motion& canon0 = entries_.front().motion;
  bool identity = e.motion.frame_count() == canon0.frame_count();
  for (int f = 0; identity && f < e.motion.frame_count(); ++f) {
    identity = e.source_times[static_cast<size_t>(f)] == f / canon0.fps();
  }
  if (identity) return transfer_to_source(source_, *binding_, canon0, e.motion);
  Motion warped_source = sample_at_times(source_, e.source_times);
  warped_source.set_source_unit_scale(source_.source_unit_scale());
  warped_source.set_source_name(source_.source_name());
  return transfer_to_source(warped_source, *binding_, sample_at_times(canon0, e.source_times), e.motion);
}

Status Session::check_names(const program::Program& p) const {
  const auto load = program::motion_index(p.load);
  const std::string have = "the session has motion_0 to motion_" + std::to_string(motion_count() - 1);
  if (!load || *load >= motion_count()) {
    return OutOfRange((p.load_line ? "line " + std::to_string(p.load_line) + ": " : std::string()) + "load_motion(\"" +
                      p.load + "\"): " + have);
  }
  if (const std::string why = dropped_reason(*load, "load_motion(\"" + p.load + "\")"); !why.empty()) {
    return OutOfRange((p.load_line ? "line " + std::to_string(p.load_line) + ": " : std::string()) + why);
  }
  if (p.save != next_name()) {
    return InvalidArgument((p.save_line ? "line " + std::to_string(p.save_line) + ": " : std::string()) +
                           "save_motion(\"" + p.save + "\"): the result is always saved as the next motion, \"" +
                           next_name() + "\"");
  }
  return Status::Ok();
}

int64_t Session::memory_budget() const { return memory_budget_ >= 0 ? memory_budget_ : limits().session_bytes; }

int Session::dropped_count() const {
  return static_cast<int>(
      std::count_if(entries_.begin(), entries_.end(), [](const SessionEntry& e) { return e.dropped; }));
}

std::string Session::dropped_reason(int index, const std::string& what) const {
  if (!entry(index).dropped) return "";
  return what + ": motion_" + std::to_string(index) +
         "'s frames were dropped to keep the session within its memory budget of " +
         std::to_string(entry(index).dropped_budget) +
         " bytes (its instruction, program and report are kept; docs/LIMITS.md, \"Session memory budget\"). "
         "Use a later motion, or raise the budget with Session::set_memory_budget or "
         "meo_limit_set(\"session_bytes\", ...) before the edits you want to keep";
}

Status Session::check_kept(int index, const std::string& what) const {
  if (index < 0 || index >= motion_count()) {
    return OutOfRange(what + ": motion_" + std::to_string(index) +
                      " does not exist (the session has motion_0 to motion_" + std::to_string(motion_count() - 1) +
                      ")");
  }
  const std::string why = dropped_reason(index, what);
  return why.empty() ? Status::Ok() : OutOfRange(why);
}

namespace {

// What the session holds besides its entries: the user's rig motion (its blocks go into `seen`) and
// the binding.
int64_t fixed_bytes(const Motion& source, const std::optional<RigBinding>& binding,
                    std::unordered_set<const void*>* seen) {
  int64_t bytes = session_memory::motion_bytes(source, seen);
  if (binding) {
    bytes += static_cast<int64_t>(sizeof(RigBinding)) + session_memory::skeleton_bytes(binding->canonical_skeleton) +
             session_memory::string_bytes(binding->map.name);
  }
  return bytes;
}

}  // namespace

int64_t Session::kept_bytes() const {
  std::unordered_set<const void*> seen;
  int64_t bytes = fixed_bytes(source_, binding_, &seen);
  for (const SessionEntry& e : entries_) {
    bytes += session_memory::record_bytes(e) + session_memory::frames_bytes(e, &seen);
  }
  return bytes;
}

Expected<std::vector<int>> Session::plan_budget(const SessionEntry& e) const {
  const int64_t budget = memory_budget();
  if (budget <= 0) return std::vector<int>();
  // Records stay whatever is dropped; motion_0, the motion `e` was made from and `e` itself are kept.
  std::unordered_set<const void*> seen;
  int64_t fixed = fixed_bytes(source_, binding_, &seen) + session_memory::record_bytes(e);
  for (const SessionEntry& k : entries_) fixed += session_memory::record_bytes(k);
  const int from = e.loaded_from;
  fixed += session_memory::frames_bytes(entries_.front(), &seen) + session_memory::frames_bytes(e, &seen);
  if (from > 0) fixed += session_memory::frames_bytes(entries_[static_cast<size_t>(from)], &seen);
  // The others, oldest first: newer[i] is what keeping candidates i.. adds (counted newest first, so a
  // block shared with a newer motion is charged to the newer one and stays when the older is dropped).
  std::vector<int> candidates;
  for (int i = 1; i < motion_count(); ++i) {
    if (i != from && !entries_[static_cast<size_t>(i)].dropped) candidates.push_back(i);
  }
  std::vector<int64_t> newer(candidates.size() + 1, 0);
  for (size_t i = candidates.size(); i-- > 0;) {
    newer[i] = newer[i + 1] + session_memory::frames_bytes(entries_[static_cast<size_t>(candidates[i])], &seen);
  }
  for (size_t n = 0; n <= candidates.size(); ++n) {
    if (fixed + newer[n] <= budget)
      return std::vector<int>(candidates.begin(), candidates.begin() + static_cast<std::ptrdiff_t>(n));
  }
  return OutOfRange("session: keeping " + next_name() + " needs " + std::to_string(fixed) +
                    " bytes even with the frames of every other motion dropped (motion_0" +
                    (from > 0 ? ", motion_" + std::to_string(from) + " that it was made from" : std::string()) +
                    " and the result stay), past the session's memory budget of " + std::to_string(budget) +
                    " bytes (it keeps " + std::to_string(kept_bytes()) + " bytes in " + std::to_string(motion_count()) +
                    " motions); the session is unchanged. Raise the budget with "
                    "Session::set_memory_budget or meo_limit_set(\"session_bytes\", ...), or start a new session "
                    "from the motion you want to keep (docs/LIMITS.md)");
}

EditReport Session::keep(SessionEntry e, const std::vector<int>& drop) {
  for (int i : drop) {
    SessionEntry& d = entries_[static_cast<size_t>(i)];
    d.motion = Motion();
    std::vector<double>().swap(d.source_times);
    std::vector<int>().swap(d.edited_frames);
    d.dropped = true;
    d.dropped_budget = memory_budget();
  }
  if (!drop.empty() && e.report) {
    e.report->warnings.push_back("to keep the session within its memory budget of " + std::to_string(memory_budget()) +
                                 " bytes, the frames of " + names(drop) +
                                 " were dropped (oldest first; their instructions, programs and reports are kept, "
                                 "but they can no longer be loaded or undone to; docs/LIMITS.md)");
  }
  EditReport report = *e.report;
  entries_.push_back(std::move(e));
  return report;
}

Expected<EditReport> Session::run(const std::string& text, const std::string& instruction) {
  auto p = program::parse_any(text);
  if (!p.ok()) return p.status();
  return run(*p, instruction);
}

Expected<SessionEntry> Session::compute(const program::Program& p, const std::string& instruction) const {
  Status s = check_names(p);
  if (!s.ok()) return s;
  const int from = *program::motion_index(p.load);
  const SessionEntry& loaded = entries_[static_cast<size_t>(from)];
  EditInput in;
  in.loaded = &loaded.motion;
  in.loaded_name = p.load;
  in.body_height = body_height_;
  in.floor = floor_;
  in.playhead = playhead_;
  in.earlier_edits = loaded.edited_frames;
  auto r = run_program(p, in, engine_);
  if (!r.ok()) return r.status();
  SessionEntry e;
  e.loaded_from = from;
  e.instruction = instruction;
  e.program = r->report.program;
  e.ir = p;
  r->report.instruction = instruction;
  e.report = r->report;
  e.edited_frames = r->edited_frames;
  e.source_times.resize(r->time_map.size());
  for (size_t i = 0; i < r->time_map.size(); ++i) {
    e.source_times[i] = interpolate_time_map(loaded.source_times, r->time_map[i] * loaded.motion.fps());
  }
  e.motion = std::move(r->motion);
  return e;
}

namespace {

// A stored program written for an earlier state of the stack (see Session::run): rebased onto the
// current one. Returns the warning for the report, "" when the program's names were current.
std::string rebase_stale(program::Program* p, int motion_count) {
  const auto load = program::motion_index(p->load);
  const auto save = program::motion_index(p->save);
  if (!load || !save || *save >= motion_count || *load >= *save) return "";
  const std::string was = "load_motion(\"" + p->load + "\") ... save_motion(\"" + p->save + "\")";
  if (*load == *save - 1) p->load = "motion_" + std::to_string(motion_count - 1);
  p->save = "motion_" + std::to_string(motion_count);
  return "the program's motion names were stale (" + was + ", but the session is at motion_" +
         std::to_string(motion_count - 1) + "): it ran on " + p->load + " and was saved as " + p->save;
}

}  // namespace

Expected<EditReport> Session::run(const program::Program& program, const std::string& instruction) {
  program::Program p = program;
  const std::string rebased = rebase_stale(&p, motion_count());
  auto e = compute(p, instruction);
  if (!e.ok()) return e.status();
  if (!rebased.empty()) e->report->warnings.push_back(rebased);
  auto drop = plan_budget(*e);
  if (!drop.ok()) return drop.status();
  return keep(std::move(e).value(), *drop);
}

Expected<EditReport> Session::restore(int index, const std::string& instruction) {
  if (index < 0 || index >= motion_count()) {
    return OutOfRange("restore: motion_" + std::to_string(index) +
                      " does not exist (the session has motion_0 to motion_" + std::to_string(motion_count() - 1) +
                      ")");
  }
  if (const std::string why = dropped_reason(index, instruction.empty() ? "restore" : instruction); !why.empty()) {
    return OutOfRange(why);
  }
  const SessionEntry& from = entries_[static_cast<size_t>(index)];
  SessionEntry e;
  e.motion = from.motion;  // storage is shared, nothing is copied
  e.loaded_from = index;
  e.instruction = instruction;
  e.edited_frames = from.edited_frames;
  e.source_times = from.source_times;
  EditReport r;
  r.instruction = instruction;
  r.load = "motion_" + std::to_string(index);
  r.save = next_name();
  r.infiller = "none";
  r.fps = from.motion.fps();
  r.frames_in = r.frames_out = from.motion.frame_count();
  r.edited_to = r.frames_in - 1;
  e.report = r;
  e.reading = "back to motion_" + std::to_string(index);
  auto drop = plan_budget(e);
  if (!drop.ok()) return drop.status();
  return keep(std::move(e), *drop);
}

int Session::undo_target(int from) const {
  int i = from >= 0 && from < motion_count() ? from : motion_count() - 1;
  while (i > 0 && entries_[static_cast<size_t>(i)].undo) i = entries_[static_cast<size_t>(i)].loaded_from;
  return i > 0 ? entries_[static_cast<size_t>(i)].loaded_from : -1;
}

Expected<EditReport> Session::undo(const std::string& instruction) {
  const int target = undo_target();
  if (target < 0) return InvalidArgument("undo: there is nothing left to undo (the session is back at motion_0)");
  auto r = restore(target, instruction);
  if (r.ok()) entries_.back().undo = true;
  return r;
}

bool Session::made_from(int from, int index) const {
  for (int i = from; i >= 0 && i < motion_count(); i = entry(i).loaded_from) {
    if (i == index) return true;
  }
  return false;
}

Status Session::check_loads_from(const Translation& t, int from) const {
  if (from == -1 || t.kind != Translation::Kind::kProgram) return Status::Ok();
  const auto load = program::motion_index(t.program.load);
  if (load && made_from(from, *load)) return Status::Ok();
  return InvalidArgument("the translator's program loads " + t.program.load + ", which motion_" + std::to_string(from) +
                         ", the motion this edit starts from, was not made from");
}

Expected<EditReport> Session::edit(const std::string& instruction, Translator& translator, const std::string& context,
                                   int from) {
  if (from != -1) {
    if (Status st = check_kept(from, "the motion to edit from"); !st.ok()) return st;
  }
  TranslationRequest req;
  req.instruction = instruction;
  req.context = context;
  req.session = this;
  req.from = from;
  auto t = translator.translate(req);
  if (!t.ok()) return t.status();
  if (Status st = check_loads_from(*t, from); !st.ok()) return st;
  switch (t->kind) {
    case Translation::Kind::kNotUnderstood:
      return InvalidArgument(t->message);
    case Translation::Kind::kQuestion:
      return Question(t->message);  // for the user to answer; the session is unchanged
    case Translation::Kind::kRestore: {
      auto r = restore(t->restore, instruction);
      if (r.ok()) {
        entries_.back().undo = t->undo;
        entries_.back().context = context;
        entries_.back().reading = t->message;
      }
      return r;
    }
    case Translation::Kind::kProgram:
      break;
  }
  auto e = compute(t->program, instruction);
  if (!e.ok()) return e.status();
  // A translator that can revise gets one chance to correct an edit whose checks failed.
  if (translator.revises() && e->report->fidelity_passed < e->report->fidelity_total) {
    std::string feedback;
    for (const OpOutcome& o : e->report->ops) {
      if (!o.passed) feedback += (feedback.empty() ? "" : "; ") + o.text + ": " + o.check;
    }
    auto revised = translator.revise(req, *t, "These checks of the intended change failed: " + feedback);
    if (revised.ok() && revised->kind == Translation::Kind::kProgram && check_loads_from(*revised, from).ok()) {
      auto second = compute(revised->program, instruction);
      if (second.ok() && second->report->fidelity_passed > e->report->fidelity_passed) {
        t->tries.insert(t->tries.end(), revised->tries.begin(), revised->tries.end());
        e = std::move(second);
      } else {
        t->tries.push_back("revision after failed checks: not better, the first program is kept");
      }
    } else {
      t->tries.push_back("revision after failed checks: " +
                         (revised.ok() ? revised->message : revised.status().message()));
    }
  }
  e->context = context;
  e->reading = t->message;
  e->report->translation = {translator.name(), t->message, t->assumptions, t->tries};
  auto drop = plan_budget(*e);
  if (!drop.ok()) return drop.status();
  return keep(std::move(e).value(), *drop);
}

}  // namespace meo
