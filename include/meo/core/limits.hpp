// Process-wide resource bounds (docs/LIMITS.md). Every input that decides how much memory or time meo
// spends (a BVH header, a program, a retiming, an output) is checked against these before anything
// is allocated, and a refusal is a Status naming the limit, its value and how to raise it.
// The bounds are one struct with defaults, read and set under a mutex, so any thread may change them;
// a change applies to work started after it.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "meo/core/status.hpp"

namespace meo {

struct Limits {
  // Frames of one motion: read from a file, resampled, or made longer by do_change_speed.
  int64_t frames = 1'000'000;
  // Joints of one skeleton, end sites included.
  int64_t joints = 1'000;
  // Channels (values per frame) of one BVH hierarchy.
  int64_t channels = 6'000;
  // Frames x joints of one motion (its memory is about 32 bytes per frame-joint).
  int64_t frame_joints = 50'000'000;
  // Bytes of one program, Python text or JSON.
  int64_t program_bytes = 1 << 20;
  // Bytes of one BVH text written.
  int64_t bvh_output_bytes = int64_t{512} << 20;
  // Largest magnitude of a number in a BVH file (OFFSETs and frame values, in file units or degrees).
  double bvh_value = 1e8;
  // Frame rates (frames per second) of motions read, overridden or resampled.
  double min_fps = 1.0;
  double max_fps = 10'000.0;
  // Unit scales (metres per file unit) for reading and writing.
  double min_unit_scale = 1e-6;
  double max_unit_scale = 1e6;
  // Bytes of motion data a session keeps (0: no bound, only when asked for). See Session::set_memory_budget.
  int64_t session_bytes = int64_t{256} << 20;
  // Nesting of arrays and objects in a glTF's JSON, checked on the bytes before it is parsed.
  int64_t json_depth = 128;
  // Keyframes of one glTF/FBX animation read: the sum over its channels of each sampler's key count
  // (a channel costs its keys even when it shares a sampler; about 40 bytes a key).
  int64_t animation_keys = 8'000'000;
  // Nodes between a skeleton's root and the file's top (glTF ancestors, FBX node depth).
  int64_t node_depth = 1'000;
};

// A copy of the current bounds. They start as the defaults above, changed by the environment variable
// MEO_LIMITS when it is set: comma-separated name=value pairs ("frames=2000000,joints=5000"; the names
// are those of set_limit; a bad pair is skipped with a logged warning).
Limits limits();
// Replaces all bounds. Errors (nothing changes): a value out of its domain (see set_limit).
Status set_limits(const Limits& l);

// The bounds by name, for the C ABI and tools: "frames", "joints", "channels", "frame_joints",
// "program_bytes", "bvh_output_bytes", "bvh_value", "min_fps", "max_fps", "min_unit_scale",
// "max_unit_scale", "session_bytes", "json_depth", "animation_keys", "node_depth".
std::vector<std::string> limit_names();
Expected<double> get_limit(const std::string& name);
// Errors: an unknown name (kInvalidArgument listing the names), a value that is not finite, not
// positive (session_bytes may be 0), not whole for a count, or min/max pairs the wrong way round.
Status set_limit(const std::string& name, double value);

// Back to the defaults above, ignoring MEO_LIMITS (tests).
void reset_limits();

// The refusal for a value past a limit, kOutOfRange: "<what> (<got>): past the <name> limit of <limit>; raise
// it with meo::set_limit("<name>", ...), meo_limit_set("<name>", ...) or the environment variable
// MEO_LIMITS="<name>=..." (docs/LIMITS.md)" ("below" and "lower" for the min_ limits).
Status limit_exceeded(const std::string& name, const std::string& what, double got);

// Checks the size of a motion about to be allocated against frames, joints and frame_joints.
// `what` names it in the message: "<what> would have too many frames (N): past the frames limit of ...".
Status check_motion_size(double frames, double joints, const std::string& what);

// A unit scale (metres per file unit) for reading or writing: 0 (automatic) or within
// [min_unit_scale, max_unit_scale]. A frame rate within [min_fps, max_fps]. `what` names the value.
Status check_unit_scale(double metres_per_unit, const std::string& what);
Status check_fps(double fps, const std::string& what);

}  // namespace meo
