// An editing session: the motion stack, the history, the playhead. motion_0 is the source; every
// edit loads any earlier motion and saves the result as the next index, so "no, the other hand" is a
// program that loads motion_0 again. A failed edit leaves the session exactly as it was. Indices never
// change and a kept motion is never modified; the only change to an earlier entry is the memory
// budget dropping the frames of the oldest motions (see set_memory_budget, docs/LIMITS.md "Session
// memory budget"). Not thread-safe: use one session from one thread at a time.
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
  std::string program;  // canonical Python ("" for a restored copy), for display and the LLM prompt
  // The program the edit ran, as the engine read it (names rebased, validated): what the history is
  // read from ("again", "no, the other hand"), never parsed back from `program`. Empty for a copy.
  std::optional<program::Program> ir;
  std::string reading;  // how the translator read the instruction
  std::optional<EditReport> report;
  std::vector<int> edited_frames;    // frames edited in this motion's history (preserved by later edits)
  std::vector<double> source_times;  // per frame, the time in motion_0 it shows (seconds)
  bool undo = false;                 // made by Session::undo (a copy of the motion before an edit)
  // The motion's frames were dropped to keep the session within its memory budget: `motion` is empty,
  // `source_times` and `edited_frames` are cleared; the instruction, program and report stay. It can
  // no longer be loaded, restored, shown or written (those calls say so).
  bool dropped = false;
  int64_t dropped_budget = 0;  // the budget in force when they were dropped (bytes)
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
  // Empty (0 frames) for a dropped motion: check dropped(index) or use motion_on_source_rig.
  const Motion& motion(int index) const { return entry(index).motion; }
  bool dropped(int index) const { return entry(index).dropped; }
  int dropped_count() const;
  // Ok when motion `index` exists and has its frames; else kOutOfRange saying why, led by `what`
  // (out of range, or dropped for the memory budget).
  Status check_kept(int index, const std::string& what) const;
  std::string next_name() const { return "motion_" + std::to_string(motion_count()); }
  double body_height() const { return body_height_; }
  bool has_source_rig() const { return binding_.has_value(); }
  const std::optional<RigBinding>& binding() const { return binding_; }

  // Motion `index` on the user's rig (or canonical when the session has no source rig). An error for an
  // index out of range or a dropped motion.
  Expected<Motion> motion_on_source_rig(int index) const;

  void set_playhead(int frame) { playhead_ = frame; }
  int playhead() const { return playhead_; }

  EngineOptions& engine_options() { return engine_; }
  // The infill every edit uses (nullptr: the spline); shared by copies of the session.
  void set_infiller(std::shared_ptr<Infiller> infiller) {
    infiller_ = std::move(infiller);
    engine_.infiller = infiller_.get();
  }

  // The memory budget (docs/LIMITS.md, "Session memory budget"): bytes the session may keep, counted
  // by kept_bytes(). When keeping the result of an edit, undo or restore would pass it, the frames of
  // the oldest motions are dropped (SessionEntry::dropped, oldest first) until it fits; motion_0, the
  // motion the edit loaded and the new motion are never dropped, and the result's report lists what
  // was dropped in its warnings. When even dropping every other motion is not enough, the edit is
  // refused (kOutOfRange naming the budget) and the session is unchanged. 0: no budget; -1 (the
  // default): the process-wide session_bytes limit at the time of each edit (256 MiB by default;
  // MEO_LIMITS=session_bytes=0 or meo_limit_set("session_bytes", 0) removes it).
  void set_memory_budget(int64_t bytes) { memory_budget_ = bytes; }
  int64_t memory_budget() const;  // the budget in force (-1 resolved)
  // Bytes the session keeps now, counted as the budget counts them: every frame block once (blocks
  // shared between motions, or with the user's rig motion, count once), each kept motion's skeleton,
  // time map and edited frames, and every entry's strings and report (dropped ones included), with a
  // per-allocation overhead, so it follows the heap the session really holds.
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
  // motion as the next one. `from` is the motion the edit starts from, by index (-1: the latest); an
  // earlier one branches: the translator reads that motion and its history, the result is still the
  // next motion, and no program text is rewritten. A program that loads a motion outside `from`'s
  // history (made_from) is refused (a translator's error). An instruction the translator does not understand is an
  // error whose message says what it did not understand; a question from the translator (Translation::kQuestion) is
  // StatusCode::kQuestion with the question as its message. The session is then unchanged.
  Expected<EditReport> edit(const std::string& instruction, Translator& translator, const std::string& context = "",
                            int from = -1);

  // The next motion is a copy of motion `index` (undo, or going back to branch). An error naming the
  // budget when motion `index` was dropped.
  Expected<EditReport> restore(int index, const std::string& instruction = "undo");

  // The motion an undo goes back to: the one the latest edit loaded, walking back through earlier
  // undos, so undo after undo keeps stepping back (motion_3 -> motion_2 -> motion_1 -> motion_0).
  // -1 when there is nothing left to undo. `from`: the same, walking back from motion `from` (an edit
  // from it, Session::edit's `from`) instead of the latest.
  int undo_target(int from = -1) const;
  // Restores undo_target() as the next motion (marked `undo`); an error when there is nothing to undo,
  // or when that motion was dropped for the memory budget (the message says so).
  Expected<EditReport> undo(const std::string& instruction = "undo");

  // Whether motion `index` is motion `from` or one it was made from (the chain of loaded_from): the
  // motions an edit from `from` may load ("no, the other hand" loads the motion the last edit was
  // applied to).
  bool made_from(int from, int index) const;

  // Checks the load/save names against the stack.
  Status check_names(const program::Program& program) const;

 private:
  Session() = default;
  // Makes room for `e` under the memory budget: the indices of the motions to drop (oldest first) so
  // that keeping `e` fits, or the refusal when it cannot fit. Changes nothing.
  Expected<std::vector<int>> plan_budget(const SessionEntry& e) const;
  // Drops the planned motions, notes them in e's report and appends e. Returns e's report.
  EditReport keep(SessionEntry e, const std::vector<int>& drop);
  // Why motion `index` cannot be used by `what` ("" when it can).
  std::string dropped_reason(int index, const std::string& what) const;
  // Ok unless `t` is a program that loads a motion `from` was not made from (-1: any).
  Status check_loads_from(const Translation& t, int from) const;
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
