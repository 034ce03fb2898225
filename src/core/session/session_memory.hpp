// What a session's entries cost in memory, counted as its budget counts them (docs/LIMITS.md,
// "Session memory budget"): the frame blocks (shared blocks once), and everything else a kept motion
// or its record holds on the heap: the skeleton copy, the time map, the edited frames, the strings
// and the report. Each heap allocation is charged kAllocationBytes on top of its capacity (malloc's
// header and rounding), so the count follows what the process really holds.
// Internal to src/core/session: included by session.cpp only.
#pragma once

#include <cstdint>
#include <string>
#include <unordered_set>
#include <vector>

#include "meo/core/session/session.hpp"

namespace meo::session_memory {

constexpr int64_t kAllocationBytes = 16;

inline int64_t string_bytes(const std::string& s) {
  // Short strings live inside the object (no allocation).
  return s.capacity() > 15 ? static_cast<int64_t>(s.capacity()) + 1 + kAllocationBytes : 0;
}

template <typename T>
int64_t vector_bytes(const std::vector<T>& v) {
  return v.capacity() ? static_cast<int64_t>(v.capacity() * sizeof(T)) + kAllocationBytes : 0;
}

inline int64_t strings_bytes(const std::vector<std::string>& v) {
  int64_t bytes = vector_bytes(v);
  for (const std::string& s : v) bytes += string_bytes(s);
  return bytes;
}

inline int64_t op_bytes(const program::Op& op) {
  int64_t bytes = string_bytes(op.joint) + string_bytes(op.direction) + string_bytes(op.target) +
                  string_bytes(op.speed) + string_bytes(op.amount);
  // The time expressions and the compiled op hold a few more short strings: charged as one block.
  return bytes + 256;
}

inline int64_t report_bytes(const EditReport& r) {
  int64_t bytes = static_cast<int64_t>(sizeof(EditReport)) + kAllocationBytes + string_bytes(r.instruction) +
                  string_bytes(r.program) + string_bytes(r.load) + string_bytes(r.save) + string_bytes(r.infiller) +
                  vector_bytes(r.ops) + vector_bytes(r.keyframes) + vector_bytes(r.preserved) +
                  vector_bytes(r.windows) + strings_bytes(r.warnings) + string_bytes(r.translation.translator) +
                  string_bytes(r.translation.reading) + strings_bytes(r.translation.assumptions) +
                  strings_bytes(r.translation.tries);
  for (const OpOutcome& o : r.ops) {
    bytes += string_bytes(o.text) + string_bytes(o.check) + vector_bytes(o.frames) + op_bytes(o.op);
  }
  return bytes;
}

inline int64_t skeleton_bytes(const Skeleton& s) {
  int64_t bytes = vector_bytes(s.joints()) + vector_bytes(s.translating_joints()) +
                  static_cast<int64_t>(s.joints().size() * sizeof(int)) + kAllocationBytes;  // translation slots
  for (const Joint& j : s.joints()) bytes += string_bytes(j.name) + vector_bytes(j.channels);
  return bytes;
}

// A motion: its frame blocks not yet in `seen` (which it extends) plus what it never shares.
inline int64_t motion_bytes(const Motion& m, std::unordered_set<const void*>* seen) {
  if (m.frame_count() == 0) return 0;
  const int64_t blocks = (m.frame_count() + 127) / 128;
  // Per block: the shared_ptr in the motion's list, its control block and two vector allocations.
  return static_cast<int64_t>(m.storage_bytes(seen)) + blocks * (16 + 3 * kAllocationBytes) +
         skeleton_bytes(m.skeleton()) + string_bytes(m.source_name());
}

// What an entry keeps even when its motion was dropped for the budget: its record.
// The typed history's program beyond its struct (SessionEntry::ir).
inline int64_t program_bytes(const program::Program& p) {
  int64_t bytes = string_bytes(p.function_name) + string_bytes(p.load) + string_bytes(p.save) + vector_bytes(p.ops) +
                  strings_bytes(p.warnings);
  for (const program::Op& op : p.ops) bytes += op_bytes(op);
  return bytes;
}

inline int64_t record_bytes(const SessionEntry& e) {
  return static_cast<int64_t>(sizeof(SessionEntry)) + string_bytes(e.instruction) + string_bytes(e.context) +
         string_bytes(e.program) + string_bytes(e.reading) + (e.report ? report_bytes(*e.report) : 0) +
         (e.ir ? program_bytes(*e.ir) : 0);
}

// What dropping the entry's motion would free, beyond the blocks in `seen` (which it extends).
inline int64_t frames_bytes(const SessionEntry& e, std::unordered_set<const void*>* seen) {
  return motion_bytes(e.motion, seen) + vector_bytes(e.source_times) + vector_bytes(e.edited_frames);
}

}  // namespace meo::session_memory
