#include "meo/core/limits.hpp"

#include <atomic>
#include <cfloat>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <mutex>

#include "meo/core/log.hpp"

namespace meo {
namespace {

std::mutex& limits_mutex() {
  static std::mutex m;
  return m;
}

Status apply(Limits* l, const std::string& name, double value);

// The defaults, then MEO_LIMITS ("frames=2000000,joints=5000") for hosts that cannot call set_limit
// (the CLI, scripts). A bad entry is skipped with a warning naming it, collected in `warnings` and
// logged by the caller once limits_mutex is released (a log sink may call get_limit).
Limits from_environment(std::vector<std::string>* warnings) {
  Limits l;
  const char* env = std::getenv("MEO_LIMITS");
  if (!env) return l;
  const std::string text = env;
  size_t pos = 0;
  while (pos <= text.size()) {
    size_t end = text.find(',', pos);
    if (end == std::string::npos) end = text.size();
    const std::string item = text.substr(pos, end - pos);
    pos = end + 1;
    if (item.find_first_not_of(" \t") == std::string::npos) continue;
    const size_t eq = item.find('=');
    char* stop = nullptr;
    const std::string value = eq == std::string::npos ? "" : item.substr(eq + 1);
    const double v = value.empty() ? std::nan("") : std::strtod(value.c_str(), &stop);
    Status st = eq == std::string::npos || !stop || *stop != '\0' ? InvalidArgument("expected name=number")
                                                                  : apply(&l, item.substr(0, eq), v);
    if (!st.ok()) warnings->push_back("MEO_LIMITS: '" + item + "' ignored: " + st.message());
  }
  return l;
}

// The environment is read once, outside limits_mutex, and its warnings logged with no lock held.
struct Loaded {
  Limits limits;
  std::vector<std::string> warnings;
};
Loaded& loaded() {
  static Loaded l = [] {
    Loaded out;
    out.limits = from_environment(&out.warnings);
    return out;
  }();
  return l;
}

// Call before taking limits_mutex: makes sure the environment has been read and warned about. The
// flag is set before logging, so a sink that reads a limit does not log (or wait) again.
void ensure_loaded() {
  static std::atomic<bool> warned{false};
  Loaded& l = loaded();
  if (l.warnings.empty() || warned.exchange(true)) return;
  for (const std::string& w : l.warnings) log(LogLevel::kWarning, w);
}

Limits& current() { return loaded().limits; }

struct Field {
  const char* name;
  bool count;  // a whole number
  bool zero_ok;
  int64_t Limits::*i;
  double Limits::*d;
  double max;  // frames, joints and channels are counted in int
};

const Field kFields[] = {
    {"frames", true, false, &Limits::frames, nullptr, 2147483647.0},
    {"joints", true, false, &Limits::joints, nullptr, 2147483647.0},
    {"channels", true, false, &Limits::channels, nullptr, 2147483647.0},
    {"frame_joints", true, false, &Limits::frame_joints, nullptr, 9e18},
    {"program_bytes", true, false, &Limits::program_bytes, nullptr, 9e18},
    {"bvh_output_bytes", true, false, &Limits::bvh_output_bytes, nullptr, 9e18},
    {"bvh_value", false, false, nullptr, &Limits::bvh_value, DBL_MAX},
    {"min_fps", false, false, nullptr, &Limits::min_fps, DBL_MAX},
    {"max_fps", false, false, nullptr, &Limits::max_fps, DBL_MAX},
    {"min_unit_scale", false, false, nullptr, &Limits::min_unit_scale, DBL_MAX},
    {"max_unit_scale", false, false, nullptr, &Limits::max_unit_scale, DBL_MAX},
    {"session_bytes", true, true, &Limits::session_bytes, nullptr, 9e18},
    {"json_depth", true, false, &Limits::json_depth, nullptr, 100000.0},
    {"animation_keys", true, false, &Limits::animation_keys, nullptr, 9e18},
    {"node_depth", true, false, &Limits::node_depth, nullptr, 2147483647.0},
};

const Field* find_field(const std::string& name) {
  for (const Field& f : kFields) {
    if (name == f.name) return &f;
  }
  return nullptr;
}

double read(const Limits& l, const Field& f) { return f.i ? static_cast<double>(l.*(f.i)) : l.*(f.d); }

std::string number(double v) {
  char buf[64];
  if (std::isfinite(v) && v == std::floor(v) && std::abs(v) < 1e15) {
    std::snprintf(buf, sizeof(buf), "%.0f", v);
  } else {
    std::snprintf(buf, sizeof(buf), "%g", v);
  }
  return buf;
}

std::string names_list() {
  std::string s;
  for (const Field& f : kFields) s += (s.empty() ? "" : ", ") + std::string(f.name);
  return s;
}

// A value for `f` (nothing stored yet).
Status check_value(const Field& f, double v) {
  const std::string where = std::string("limit '") + f.name + "'";
  if (!std::isfinite(v)) return InvalidArgument(where + ": the value must be finite, got " + number(v));
  if (v < 0 || (v == 0 && !f.zero_ok)) {
    return InvalidArgument(where + ": the value must be " + (f.zero_ok ? "0 or more" : "positive") + ", got " +
                           number(v));
  }
  if (f.count && v != std::floor(v)) {
    return InvalidArgument(where + ": the value must be a whole number, got " + number(v));
  }
  if (v > f.max) return InvalidArgument(where + ": the value must be at most " + number(f.max) + ", got " + number(v));
  return Status::Ok();
}

Status check_all(const Limits& l) {
  for (const Field& f : kFields) {
    if (Status s = check_value(f, read(l, f)); !s.ok()) return s;
  }
  if (l.min_fps > l.max_fps) return InvalidArgument("limits: min_fps must not be above max_fps");
  if (l.min_unit_scale > l.max_unit_scale) {
    return InvalidArgument("limits: min_unit_scale must not be above max_unit_scale");
  }
  return Status::Ok();
}

// Sets one field of `l` when the result is valid; `l` is unchanged otherwise.
Status apply(Limits* l, const std::string& name, double value) {
  const Field* f = find_field(name);
  if (!f) return InvalidArgument("unknown limit '" + name + "' (the limits are: " + names_list() + ")");
  if (Status s = check_value(*f, value); !s.ok()) return s;
  Limits next = *l;
  if (f->i) {
    next.*(f->i) = static_cast<int64_t>(value);
  } else {
    next.*(f->d) = value;
  }
  if (Status s = check_all(next); !s.ok()) return s;
  *l = next;
  return Status::Ok();
}

}  // namespace

Limits limits() {
  ensure_loaded();
  std::lock_guard<std::mutex> lock(limits_mutex());
  return current();
}

Status set_limits(const Limits& l) {
  ensure_loaded();
  if (Status s = check_all(l); !s.ok()) return s;
  std::lock_guard<std::mutex> lock(limits_mutex());
  current() = l;
  return Status::Ok();
}

void reset_limits() {
  ensure_loaded();
  std::lock_guard<std::mutex> lock(limits_mutex());
  current() = Limits();
}

std::vector<std::string> limit_names() {
  std::vector<std::string> out;
  for (const Field& f : kFields) out.emplace_back(f.name);
  return out;
}

Expected<double> get_limit(const std::string& name) {
  const Field* f = find_field(name);
  if (!f) return InvalidArgument("unknown limit '" + name + "' (the limits are: " + names_list() + ")");
  ensure_loaded();
  std::lock_guard<std::mutex> lock(limits_mutex());
  return read(current(), *f);
}

Status set_limit(const std::string& name, double value) {
  ensure_loaded();
  std::lock_guard<std::mutex> lock(limits_mutex());
  return apply(&current(), name, value);
}

Status limit_exceeded(const std::string& name, const std::string& what, double got) {
  const Field* f = find_field(name);
  double value = 0;
  if (f) {
    ensure_loaded();
    std::lock_guard<std::mutex> lock(limits_mutex());
    value = read(current(), *f);
  }
  const bool lower = name.rfind("min_", 0) == 0;
  return OutOfRange(what + " (" + number(got) + "): " + (lower ? "below" : "past") + " the " + name + " limit of " +
                    number(value) + "; " + (lower ? "lower" : "raise") + " it with meo::set_limit(\"" + name +
                    "\", ...), meo_limit_set(\"" + name + "\", ...) or the environment variable MEO_LIMITS=\"" + name +
                    "=...\" (docs/LIMITS.md)");
}

Status check_motion_size(double frames, double joints, const std::string& what) {
  const Limits l = limits();
  if (!(frames <= static_cast<double>(l.frames)))
    return limit_exceeded("frames", what + " would have too many frames", frames);
  if (!(joints <= static_cast<double>(l.joints)))
    return limit_exceeded("joints", what + " would have too many joints", joints);
  if (!(frames * joints <= static_cast<double>(l.frame_joints))) {
    return limit_exceeded("frame_joints", what + " would have too many frames x joints", frames * joints);
  }
  return Status::Ok();
}

Status check_unit_scale(double scale, const std::string& what) {
  if (scale == 0) return Status::Ok();
  const Limits l = limits();
  if (!(scale >= l.min_unit_scale)) return limit_exceeded("min_unit_scale", what, scale);
  if (!(scale <= l.max_unit_scale)) return limit_exceeded("max_unit_scale", what, scale);
  return Status::Ok();
}

Status check_fps(double fps, const std::string& what) {
  const Limits l = limits();
  if (!(fps >= l.min_fps)) return limit_exceeded("min_fps", what, fps);
  if (!(fps <= l.max_fps)) return limit_exceeded("max_fps", what, fps);
  return Status::Ok();
}

}  // namespace meo
