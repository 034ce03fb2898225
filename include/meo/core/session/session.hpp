// An editing session: the motion stack, the history, the playhead. motion_0 is the source; every
// edit loads any earlier motion and saves the result as the next index, so "no, the other hand" is a
// program that loads motion_0 again. Nothing on the stack is ever modified or removed: a failed edit
// leaves the session exactly as it was. Not thread-safe: use one session from one thread at a time.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "meo/core/engine/engine.hpp"
#include "meo/core/rig/retarget.hpp"
#include "meo/core/session/translator.hpp"

namespace meo {

struct SessionEntry {
  Motion motion;         // canonical body
  int loaded_from = -1;  // -1 for motion_0
  std::string instruction;
  std::string context;  // the context string the instruction came with
  std::string program;  // canonical Python ("" for a restored copy)
  std::string reading;  // how the translator read the instruction
  std::optional<EditReport> report;
  std::vector<int> edited_frames;    // frames edited in this motion's history (preserved by later edits)
  std::vector<double> source_times;  // per frame, the time in motion_0 it shows (seconds)
  bool undo = false;                 // made by Session::undo (a copy of the motion before an edit)
};

class Session {
 public:
  // From a motion on the user's rig: retargets to the canonical body and keeps the binding, so every
  // result can be written back onto that rig.
  static Expected<Session> from_source(const Motion& source, const RetargetOptions& options = {});
  // From a canonical motion (22 joints); results stay canonical.
  static Expected<Session> from_canonical(const Motion& canonical, double body_height = 0);

  int motion_count() const { return static_cast<int>(entries_.size()); }
  const SessionEntry& entry(int index) const { return entries_[static_cast<size_t>(index)]; }
  const Motion& motion(int index) const { return entry(index).motion; }
  std::string next_name() const { return "motion_" + std::to_string(motion_count()); }
  double body_height() const { return body_height_; }
  bool has_source_rig() const { return binding_.has_value(); }
  const std::optional<RigBinding>& binding() const { return binding_; }

  // Motion `index` on the user's rig (or canonical when the session has no source rig).
  Expected<Motion> motion_on_source_rig(int index) const;

  void set_playhead(int frame) { playhead_ = frame; }
  int playhead() const { return playhead_; }

  EngineOptions& engine_options() { return engine_; }
  // The infill every edit uses (nullptr: the spline); shared by copies of the session.
  void set_infiller(std::shared_ptr<Infiller> infiller) {
    infiller_ = std::move(infiller);
    engine_.infiller = infiller_.get();
  }

  // The memory budget (docs/LIMITS.md): bytes of motion data the session may keep (frame storage shared
  // between motions counted once, plus each motion's time map and edited frames). An edit, undo or
  // restore whose result would take the session past it is refused (kOutOfRange naming the budget) and
  // the session is unchanged; earlier motions are never dropped. 0: no budget; -1 (the default): the
  // process-wide session_bytes limit at the time of each edit (0 by default, so no budget).
  void set_memory_budget(int64_t bytes) { memory_budget_ = bytes; }
  int64_t memory_budget() const;  // the budget in force (-1 resolved)
  // Bytes the session keeps now, counted as the budget counts them.
  int64_t kept_bytes() const;

  // Runs a program (Python text or JSON). On success the result is the new last motion and its report
  // is returned; on failure nothing changes. A stored program whose indices are stale (it saves
  // motion_K with K below the next index, e.g. a program written as motion_0 -> motion_1 run later
  // in the session) is rebased: one that edited the then-latest motion (load = K - 1) runs on the
  // current latest motion, one that loaded an earlier motion keeps it; the result is the next motion
  // and the report's warnings say so. A save index past the next one is still an error.
  Expected<EditReport> run(const std::string& program_text, const std::string& instruction = "");
  Expected<EditReport> run(const program::Program& program, const std::string& instruction = "");

  // Translates an instruction and runs the result: a program, or for "undo" a copy of an earlier
  // motion as the next one. An instruction the translator does not understand is an error whose
  // message says what it did not understand; the session is then unchanged.
  Expected<EditReport> edit(const std::string& instruction, Translator& translator, const std::string& context = "");

  // The next motion is a copy of motion `index` (undo, or going back to branch).
  Expected<EditReport> restore(int index, const std::string& instruction = "undo");

  // The motion an undo goes back to: the one the latest edit loaded, walking back through earlier
  // undos, so undo after undo keeps stepping back (motion_3 -> motion_2 -> motion_1 -> motion_0).
  // -1 when there is nothing left to undo.
  int undo_target() const;
  // Restores undo_target() as the next motion (marked `undo`); an error when there is nothing to undo.
  Expected<EditReport> undo(const std::string& instruction = "undo");

  // Checks the load/save names against the stack.
  Status check_names(const program::Program& program) const;

 private:
  Session() = default;
  // The refusal when keeping `e` as well would pass the memory budget (Ok when it fits).
  Status check_budget(const SessionEntry& e) const;
  // Runs a program against the stack without changing it.
  Expected<SessionEntry> compute(const program::Program& program, const std::string& instruction) const;

  std::vector<SessionEntry> entries_;
  std::optional<RigBinding> binding_;
  Motion source_;  // the user's rig motion (empty without one)
  double body_height_ = 0;
  double floor_ = 0;  // of motion_0, found once; edits keep it
  int playhead_ = 0;
  EngineOptions engine_;
  std::shared_ptr<Infiller> infiller_;
  int64_t memory_budget_ = -1;
};

}  // namespace meo
