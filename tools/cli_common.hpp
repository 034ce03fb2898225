// Argument handling shared by the meo subcommands.
#pragma once

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "meo/core/bvh/bvh_reader.hpp"
#include "meo/core/engine/edit_report.hpp"
#include "meo/core/rig/retarget.hpp"

namespace meo::cli {

// Parsed command line: positional arguments and --name value options (flags map to "1").
struct Args {
  std::vector<std::string> positional;
  std::map<std::string, std::string> options;

  bool has(const std::string& name) const { return options.count(name) != 0; }
  std::string get(const std::string& name, const std::string& fallback = "") const;
};

// `flags` are options that take no value. Returns false (after printing why) on a bad option.
bool parse_args(int argc, char** argv, const std::vector<std::string>& flags, const std::vector<std::string>& valued,
                Args* out);

// Input options understood by every command: --input-fps N, --units NAME|N.
bool read_options(const Args& args, BvhReadOptions* out);

// Loads a BVH and prints the error to stderr on failure.
bool load_motion(const std::string& path, const BvhReadOptions& options, Motion* out);

// --rig NAME|map.json as a rig map (empty when not given); prints errors.
bool rig_option(const Args& args, std::optional<RigMap>* out);

// Trims a motion to --start/--end seconds when given; prints errors.
bool trim_option(const Args& args, Motion* motion);

// Retargets with --rig NAME|map.json when given, otherwise detection; prints errors.
bool retarget(const Motion& source, const Args& args, Retargeted* out);

// Parses a number option; prints an error naming the option on failure.
bool number_option(const Args& args, const std::string& name, double* out);

// One line per edit and one per MEO with its resolved frames and its Fidelity-Auto check.
void print_summary(const EditReport& report);

}  // namespace meo::cli
