#include "meo/core/session/session.hpp"

#include <cmath>
#include <unordered_set>

#include "meo/core/engine/time_warp.hpp"
#include "meo/core/limits.hpp"
#include "meo/core/metrics/metrics.hpp"
#include "meo/core/program/program_json.hpp"
#include "meo/core/query/motion_query.hpp"
#include "meo/core/rig/canonical_body.hpp"

namespace meo {

namespace {

// The bytes of an entry beyond `seen`'s frame blocks (which it extends).
int64_t entry_bytes(const SessionEntry& e, std::unordered_set<const void*>* seen) {
  size_t bytes = sizeof(SessionEntry) + e.motion.storage_bytes(seen) + e.source_times.capacity() * sizeof(double) +
                 e.edited_frames.capacity() * sizeof(int) + e.instruction.capacity() + e.context.capacity() +
                 e.program.capacity() + e.reading.capacity();
  if (e.report) bytes += sizeof(EditReport) + e.report->program.capacity();
  return static_cast<int64_t>(bytes);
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
  if (p.save != next_name()) {
    return InvalidArgument((p.save_line ? "line " + std::to_string(p.save_line) + ": " : std::string()) +
                           "save_motion(\"" + p.save + "\"): the result is always saved as the next motion, \"" +
                           next_name() + "\"");
  }
  return Status::Ok();
}

int64_t Session::memory_budget() const { return memory_budget_ >= 0 ? memory_budget_ : limits().session_bytes; }

int64_t Session::kept_bytes() const {
  std::unordered_set<const void*> seen;
  int64_t bytes = static_cast<int64_t>(source_.storage_bytes(&seen));
  for (const SessionEntry& e : entries_) bytes += entry_bytes(e, &seen);
  return bytes;
}

Status Session::check_budget(const SessionEntry& e) const {
  const int64_t budget = memory_budget();
  if (budget <= 0) return Status::Ok();
  std::unordered_set<const void*> seen;
  int64_t bytes = static_cast<int64_t>(source_.storage_bytes(&seen));
  for (const SessionEntry& k : entries_) bytes += entry_bytes(k, &seen);
  const int64_t total = bytes + entry_bytes(e, &seen);
  if (total <= budget) return Status::Ok();
  return OutOfRange("session: keeping " + next_name() + " would bring the session's motions to " +
                    std::to_string(total) + " bytes, past its memory budget of " + std::to_string(budget) +
                    " bytes (it keeps " + std::to_string(bytes) + " bytes in " + std::to_string(motion_count()) +
                    " motions); the session is unchanged. Raise the budget with Session::set_memory_budget or "
                    "meo_limit_set(\"session_bytes\", ...), or start a new session from the motion you want to "
                    "keep (docs/LIMITS.md)");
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
  if (Status s = check_budget(*e); !s.ok()) return s;
  EditReport report = *e->report;
  entries_.push_back(std::move(e).value());
  return report;
}

Expected<EditReport> Session::restore(int index, const std::string& instruction) {
  if (index < 0 || index >= motion_count()) {
    return OutOfRange("restore: motion_" + std::to_string(index) +
                      " does not exist (the session has motion_0 to motion_" + std::to_string(motion_count() - 1) +
                      ")");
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
  if (Status s = check_budget(e); !s.ok()) return s;
  entries_.push_back(std::move(e));
  return r;
}

int Session::undo_target() const {
  int i = motion_count() - 1;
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

Expected<EditReport> Session::edit(const std::string& instruction, Translator& translator, const std::string& context) {
  TranslationRequest req;
  req.instruction = instruction;
  req.context = context;
  req.session = this;
  auto t = translator.translate(req);
  if (!t.ok()) return t.status();
  switch (t->kind) {
    case Translation::Kind::kNotUnderstood:
      return InvalidArgument(t->message);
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
    if (revised.ok() && revised->kind == Translation::Kind::kProgram) {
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
  if (Status s = check_budget(*e); !s.ok()) return s;
  EditReport report = *e->report;
  entries_.push_back(std::move(e).value());
  return report;
}

}  // namespace meo
