// Argument handling shared by the meo subcommands.
#pragma once

#include <cstdio>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "meo/core/bvh/bvh_reader.hpp"
#include "meo/core/engine/edit_report.hpp"
#include "meo/core/io/motion_file.hpp"
#include "meo/core/rig/retarget.hpp"
#include "meo/core/status.hpp"

namespace meo::cli {

// Parsed command line: positional arguments and --name value options (flags map to "1").
struct Args {
  std::vector<std::string> positional;
  std::map<std::string, std::string> options;

  bool has(const std::string& name) const { return options.count(name) != 0; }
  std::string get(const std::string& name, const std::string& fallback = "") const;
};

// `flags` are options that take no value. Returns false (after printing why, then calling the
// option error hook) on a bad option.
bool parse_args(int argc, char** argv, const std::vector<std::string>& flags, const std::vector<std::string>& valued,
                Args* out);

// Called with stderr after parse_args has printed an option error: the command table sets it to
// print the running command's usage (tools/commands.hpp). nullptr: nothing more.
void set_option_error_hook(void (*hook)(FILE* out));

// Input options understood by every command that reads a motion: --input-fps N, --units NAME|N
// (BVH), --animation NAME|N, --skin NAME|N, --sample-fps N (glTF). read_option_names() lists them
// (add them to a command's valued options), kReadUsage their usage text.
const std::vector<std::string>& read_option_names();
extern const char* const kReadUsage;
// `valued` plus read_option_names() (each once).
std::vector<std::string> with_read_options(std::vector<std::string> valued);
bool read_options(const Args& args, MotionReadOptions* out);

// Loads a motion in the format its extension names (BVH, glTF, GLB, FBX;
// include/meo/core/io/motion_file.hpp) and prints the error to stderr on failure.
bool load_motion(const std::string& path, const MotionReadOptions& options, Motion* out);

// Writes a motion in the format the path's extension names (--template T.glb for glTF output
// keeps that file's meshes); prints the error on failure.
bool save_motion(const Motion& motion, const std::string& path, const Args& args);

// --rig NAME|map.json as a rig map (empty when not given); prints errors.
bool rig_option(const Args& args, std::optional<RigMap>* out);

// Trims a motion to --start/--end seconds when given; prints errors.
bool trim_option(const Args& args, Motion* motion);

// Retargets with --rig NAME|map.json when given, otherwise detection; prints errors.
bool retarget(const Motion& source, const Args& args, Retargeted* out);

// Parses a number option; prints an error naming the option on failure.
bool number_option(const Args& args, const std::string& name, double* out);

// A number option within [lo, hi]; the error says the value as given and the range.
bool number_option(const Args& args, const std::string& name, double lo, double hi, double* out);

// A whole-number option within [lo, hi] ("1e3" reads as 1000); the error says the value as given
// and the range (never a wrapped or clamped number).
bool int_option(const Args& args, const std::string& name, long long lo, long long hi, int* out);

// A whole number from text within [lo, hi] (false when it is not one).
bool parse_int(const std::string& text, long long lo, long long hi, long long* out);

// An MEO program from a regular file of at most kMaxProgramBytes, or stdin for "-"; the error
// names the file (a directory, FIFO or device is refused before reading).
Expected<std::string> read_program(const std::string& path);

// One line per edit and one per MEO with its resolved frames and its Fidelity-Auto check.
void print_summary(const EditReport& report);

}  // namespace meo::cli
