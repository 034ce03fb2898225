#include "cli_common.hpp"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <vector>

#include "meo/core/engine/edit_report.hpp"
#include "meo/core/io/file_output.hpp"
#include "meo/core/resample.hpp"

namespace meo::cli {

namespace {
// The program text limit, as the parser's (ParseOptions::max_bytes, 1 MiB; docs/LIMITS.md).
constexpr std::uint64_t kMaxProgramBytes = std::uint64_t{1} << 20;

void (*g_option_error_hook)(FILE*) = nullptr;

bool option_error() {
  if (g_option_error_hook != nullptr) g_option_error_hook(stderr);
  return false;
}
}  // namespace

void set_option_error_hook(void (*hook)(FILE* out)) { g_option_error_hook = hook; }

std::string Args::get(const std::string& name, const std::string& fallback) const {
  const auto it = options.find(name);
  return it == options.end() ? fallback : it->second;
}

bool parse_args(int argc, char** argv, const std::vector<std::string>& flags, const std::vector<std::string>& valued,
                Args* out) {
  for (int i = 0; i < argc; ++i) {
    const std::string a = argv[i];
    if (a.size() > 1 && a[0] == '-' && a[1] == '-') {
      std::string name = a.substr(2);
      std::string value;
      const size_t eq = name.find('=');
      if (eq != std::string::npos) {
        value = name.substr(eq + 1);
        name = name.substr(0, eq);
      }
      if (std::find(flags.begin(), flags.end(), name) != flags.end()) {
        out->options[name] = "1";
      } else if (std::find(valued.begin(), valued.end(), name) != valued.end()) {
        if (eq == std::string::npos) {
          if (i + 1 >= argc) {
            std::fprintf(stderr, "meo: option --%s needs a value\n", name.c_str());
            return option_error();
          }
          value = argv[++i];
        }
        out->options[name] = value;
      } else {
        std::fprintf(stderr, "meo: unknown option %s\n", a.c_str());
        return option_error();
      }
    } else if (a == "-o") {
      if (i + 1 >= argc) {
        std::fprintf(stderr, "meo: option -o needs a file name\n");
        return option_error();
      }
      out->options["output"] = argv[++i];
    } else {
      out->positional.push_back(a);
    }
  }
  return true;
}

bool number_option(const Args& args, const std::string& name, double* out) {
  if (!args.has(name)) return true;
  const std::string v = args.get(name);
  char* end = nullptr;
  const double d = std::strtod(v.c_str(), &end);
  if (v.empty() || *end != '\0' || !std::isfinite(d)) {
    std::fprintf(stderr, "meo: --%s expects a number, got '%s'\n", name.c_str(), v.c_str());
    return false;
  }
  *out = d;
  return true;
}

bool number_option(const Args& args, const std::string& name, double lo, double hi, double* out) {
  double d = *out;
  if (!number_option(args, name, &d)) return false;
  if (args.has(name) && (d < lo || d > hi)) {
    std::fprintf(stderr, "meo: --%s must be between %g and %g, got '%s'\n", name.c_str(), lo, hi,
                 args.get(name).c_str());
    return false;
  }
  *out = d;
  return true;
}

bool parse_int(const std::string& text, long long lo, long long hi, long long* out) {
  char* end = nullptr;
  errno = 0;
  const double d = std::strtod(text.c_str(), &end);
  // Compare as doubles before any cast: 1e12 or 2^64 must not wrap into range.
  if (text.empty() || *end != '\0' || !std::isfinite(d) || d != std::floor(d) || d < static_cast<double>(lo) ||
      d > static_cast<double>(hi)) {
    return false;
  }
  *out = static_cast<long long>(d);
  return true;
}

bool int_option(const Args& args, const std::string& name, long long lo, long long hi, int* out) {
  if (!args.has(name)) return true;
  double d = 0;
  if (!number_option(args, name, &d)) return false;  // "expects a number"
  long long v = 0;
  if (!parse_int(args.get(name), lo, hi, &v)) {
    std::fprintf(stderr, "meo: --%s must be a whole number from %lld to %lld, got '%s'\n", name.c_str(), lo, hi,
                 args.get(name).c_str());
    return false;
  }
  *out = static_cast<int>(v);
  return true;
}

Expected<std::string> read_program(const std::string& path) {
  Expected<std::string> text = path == "-" ? read_stream_fd(0, kMaxProgramBytes, "the program on stdin")
                                           : read_regular_file(path, kMaxProgramBytes, "program");
  if (!text) return text.status();
  return text;
}

const std::vector<std::string>& read_option_names() {
  static const std::vector<std::string> names = {"input-fps", "units", "animation", "skin", "sample-fps"};
  return names;
}
const char* const kReadUsage = "[--input-fps N] [--units U] [--animation NAME|N] [--skin NAME|N] [--sample-fps N]";

std::vector<std::string> with_read_options(std::vector<std::string> valued) {
  for (const auto& o : read_option_names())
    if (std::find(valued.begin(), valued.end(), o) == valued.end()) valued.push_back(o);
  return valued;
}

bool read_options(const Args& args, MotionReadOptions* out) {
  // glTF/FBX: which animation and skin, and the rate keys are resampled to.
  out->animation = args.get("animation");
  out->skin = args.get("skin");
  if (!number_option(args, "sample-fps", 1, 10000, &out->sample_fps)) return false;
  // 1 to 10,000 fps, as a BVH's own frame rate (docs/LIMITS.md).
  if (!number_option(args, "input-fps", 1, 10000, &out->fps_override)) return false;
  if (args.has("units")) {
    out->unit_scale = parse_unit_scale(args.get("units"));
    // Metres per unit: a scale past these bounds turns offsets into infinities or zeros.
    if (out->unit_scale <= 0 || out->unit_scale < 1e-6 || out->unit_scale > 1000) {
      std::fprintf(stderr, "meo: --units expects m, cm, mm, inch, cmu or metres per unit (1e-06 to 1000), got '%s'\n",
                   args.get("units").c_str());
      return false;
    }
  }
  return true;
}

// Options the input's format has no use for are refused, not ignored (the C ABI does the same:
// docs/C_API.md, "Load options").
bool options_fit_format(const std::string& path, const MotionReadOptions& o) {
  auto format = motion_format_for_path(path, false);
  if (!format) return true;  // read_motion_file names the extension problem
  const char* unused = nullptr;
  if (*format == MotionFormat::kBvh) {
    if (!o.animation.empty()) unused = "--animation applies to glTF and FBX input; a BVH holds one animation";
    if (!o.skin.empty()) unused = "--skin applies to glTF input";
    if (o.sample_fps != 0) unused = "--sample-fps applies to glTF and FBX input (--input-fps sets a BVH's frame rate)";
  } else if (*format == MotionFormat::kFbx) {
    if (!o.skin.empty()) unused = "--skin applies to glTF input";
    if (o.fps_override != 0) unused = "--input-fps applies to BVH input; an FBX's keys are resampled to --sample-fps";
  } else if (o.fps_override != 0) {
    unused = "--input-fps applies to BVH input; glTF keys are resampled to --sample-fps";
  }
  if (unused == nullptr) return true;
  std::fprintf(stderr, "meo: %s: %s\n", path.c_str(), unused);
  return false;
}

// A body under 0.5 m or over 2.5 m at rest (the largest extent of its rest pose below the root
// joint: the height, or the arm span of a T-pose) was most likely read in the wrong unit: a warning names --units
// (docs/ARCHITECTURE.md, "The command line").
namespace {
void warn_implausible_size(const std::string& path, const Motion& m) {
  const Skeleton& sk = m.skeleton();
  std::vector<Vec3> world(static_cast<size_t>(sk.joint_count()));
  Vec3 lo = Vec3::Constant(1e300), hi = Vec3::Constant(-1e300);
  for (int j = 0; j < sk.joint_count(); ++j) {
    const Joint& joint = sk.joint(j);
    const Vec3 above = joint.parent >= 0 ? world[static_cast<size_t>(joint.parent)] : Vec3::Zero();
    world[static_cast<size_t>(j)] = joint.offset + above;
    if (j == 0) continue;  // the root may sit far from the body (Bandai's joint_Root above Hips)
    lo = lo.cwiseMin(world[static_cast<size_t>(j)]);
    hi = hi.cwiseMax(world[static_cast<size_t>(j)]);
  }
  if (sk.joint_count() < 3) return;
  const double size = (hi - lo).maxCoeff();
  if (!(size < 0.5 || size > 2.5)) return;
  std::fprintf(stderr,
               "meo: warning: %s: the body is %.2f m tall (or wide) at rest, read as %g metres per file unit; "
               "if that unit is wrong, give the file's with --units (m, cm, mm, inch, cmu)\n",
               path.c_str(), size, m.source_unit_scale());
}
}  // namespace

bool load_motion(const std::string& path, const MotionReadOptions& options, Motion* out) {
  if (!options_fit_format(path, options)) return false;
  auto m = read_motion_file(path, options);
  if (!m) {
    std::fprintf(stderr, "meo: %s\n", m.status().message().c_str());
    return false;
  }
  warn_implausible_size(path, *m);
  *out = std::move(m).value();
  return true;
}

bool save_motion(const Motion& motion, const std::string& path, const Args& args) {
  MotionWriteOptions o;
  o.template_path = args.get("template");
  const Status s = write_motion_file(motion, path, o);
  if (!s.ok()) {
    std::fprintf(stderr, "meo: %s\n", s.message().c_str());
    return false;
  }
  return true;
}

bool rig_option(const Args& args, std::optional<RigMap>* out) {
  out->reset();
  if (!args.has("rig")) return true;
  const std::string rig = args.get("rig");
  const bool is_file = rig.size() > 5 && rig.substr(rig.size() - 5) == ".json";
  Expected<RigMap> map = is_file ? read_rig_map_json(rig) : builtin_rig_map(rig);
  if (!map) {
    std::fprintf(stderr, "meo: %s\n", map.status().message().c_str());
    return false;
  }
  *out = std::move(map).value();
  return true;
}

bool retarget(const Motion& source, const Args& args, Retargeted* out) {
  RetargetOptions o;
  std::optional<RigMap> map;
  if (!rig_option(args, &map)) return false;
  if (map) o.rig_map = &*map;
  auto r = retarget_to_canonical(source, o);
  if (!r) {
    std::fprintf(stderr, "meo: %s: %s\n", source.source_name().c_str(), r.status().message().c_str());
    return false;
  }
  *out = std::move(r).value();
  return true;
}

bool trim_option(const Args& args, Motion* m) {
  double start = 0, end = m->duration();
  if (!number_option(args, "start", &start) || !number_option(args, "end", &end)) return false;
  if (!args.has("start") && !args.has("end")) return true;
  // In seconds first: a huge --end must not wrap to a small frame number.
  const double fa = std::round(start * m->fps()), fb = std::round(end * m->fps());
  if (!(fa >= 0) || !(fb < m->frame_count()) || fb <= fa) {
    std::fprintf(stderr, "meo: --start/--end must lie inside the clip (0 to %.2f s) with start < end\n", m->duration());
    return false;
  }
  const int a = static_cast<int>(fa), b = static_cast<int>(fb);
  auto c = clip(*m, a, b - a + 1);
  if (!c.ok()) {
    std::fprintf(stderr, "meo: %s\n", c.status().message().c_str());
    return false;
  }
  *m = std::move(c).value();
  return true;
}

void print_summary(const EditReport& r) {
  std::printf("%s -> %s: %d -> %d frames at %g fps, infill %s, G-MPJPE %.3f m, fidelity %d/%d\n", r.load.c_str(),
              r.save.c_str(), r.frames_in, r.frames_out, r.fps, r.infiller.c_str(), r.g_mpjpe, r.fidelity_passed,
              r.fidelity_total);
  for (const auto& o : r.ops) {
    std::printf("  %s %s\n    frames %d-%d (%.2f-%.2f s): %s\n", o.passed ? "ok  " : "FAIL", o.text.c_str(), o.first,
                o.last, o.first / r.fps, o.last / r.fps, o.check.c_str());
    if (o.stance_frames > 0) {
      std::printf("    planted foot kept on %d frames: the pelvis moved instead (up to %.3f m down)\n", o.stance_frames,
                  o.stance_drop);
    }
  }
  // docs/MEO_LANGUAGE.md, "Plausibility".
  const Plausibility& p = r.plausibility;
  if (p.planted_frames > 0 || !p.plausible()) {
    std::printf("  feet: planted on %d of %d source-planted frames, worst rise %.3f m, through the floor %.3f m%s%s\n",
                p.planted_frames - p.planted_lost, p.planted_frames, p.worst_rise, std::max(0.0, p.worst_penetration),
                p.plausible() ? "" : ": ", p.problem.c_str());
  }
  for (const auto& w : r.warnings) std::printf("  warning: %s\n", w.c_str());
}

}  // namespace meo::cli
