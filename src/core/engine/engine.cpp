#include "meo/core/engine/engine.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <memory>

#include "meo/core/engine/foot_cleanup.hpp"
#include "meo/core/engine/operators.hpp"
#include "meo/core/engine/spline_infiller.hpp"
#include "meo/core/engine/time_warp.hpp"
#include "meo/core/fk.hpp"
#include "meo/core/limits.hpp"
#include "meo/core/metrics/fidelity.hpp"
#include "meo/core/metrics/metrics.hpp"
#include "meo/core/program/printer.hpp"
#include "meo/core/program/typed_program.hpp"
#include "meo/core/resample.hpp"
#include "meo/core/rig/canonical_body.hpp"

namespace meo {
using program::OpKind;
using program::Speed;
using program::TypedOp;
using program::TypedProgram;

namespace {

using Clock = std::chrono::steady_clock;
double ms_since(Clock::time_point t) { return std::chrono::duration<double, std::milli>(Clock::now() - t).count(); }

// Output frame showing loaded time t (the first frame at or after it).
int output_frame_of(const std::vector<double>& time_map, double t) {
  auto it = std::lower_bound(time_map.begin(), time_map.end(), t - 1e-9);
  if (it == time_map.end()) return static_cast<int>(time_map.size()) - 1;
  return static_cast<int>(it - time_map.begin());
}

// Frames where every joint stays within `tol` of the pose at `center`, as one contiguous run.
int held_frames(const Motion& m, int center, double tol) {
  WorldPose ref, cur;
  compute_world_pose(m, center, &ref);
  auto same = [&](int f) {
    compute_world_pose(m, f, &cur);
    for (size_t j = 0; j < ref.positions.size(); ++j) {
      if ((cur.positions[j] - ref.positions[j]).norm() > tol) return false;
    }
    return true;
  };
  int a = center, b = center;
  while (a > 0 && same(a - 1)) --a;
  while (b + 1 < m.frame_count() && same(b + 1)) ++b;
  return b - a + 1;
}

Status check_input(const program::Program& p, const EditInput& in) {
  if (!in.loaded) return InvalidArgument("run_program: no motion given");
  if (in.loaded->joint_count() != canonical::kJointCount) {
    return InvalidArgument("run_program: the motion must be on the canonical body (22 joints); retarget it first");
  }
  if (in.loaded->frame_count() < 2) return InvalidArgument("run_program: the motion needs at least 2 frames");
  if (p.ops.empty()) return InvalidArgument("run_program: the program has no edits");
  // Frame counts below are products of these with seconds: bounded, they stay far inside int.
  if (Status s = check_fps(in.loaded->fps(), "run_program: the motion's frame rate"); !s.ok()) return s;
  return Status::Ok();
}

Status check_options(const EngineOptions& o) {
  if (Status s = check_window_seconds(o.window_seconds); !s.ok()) return InvalidArgument("run_program: " + s.message());
  return Status::Ok();
}

// The first non-finite value of `m`, as a message ("" when every value is finite). The engine never
// returns a motion a writer would refuse or a reader could not read back (docs/LIMITS.md).
std::string first_non_finite(const Motion& m) {
  for (int f = 0; f < m.frame_count(); ++f) {
    for (int j = 0; j < m.joint_count(); ++j) {
      if (!m.rotation(f, j).coeffs().allFinite()) {
        return "frame " + std::to_string(f) + ", joint '" + m.skeleton().joint(j).name + "': rotation";
      }
    }
    for (int j : m.skeleton().translating_joints()) {
      if (!m.translation(f, j).allFinite()) {
        return "frame " + std::to_string(f) + ", joint '" + m.skeleton().joint(j).name + "': translation";
      }
    }
  }
  return "";
}

struct Edits {
  std::vector<int> keyframes;
  std::vector<int> left_moved, right_moved;    // the frames it moves them (foot_cleanup.hpp)
  std::vector<int> left_placed, right_placed;  // of those, the ones where an op placed the foot itself
  // What the plausibility report leaves out: the frames ops move a leg on purpose, except that a
  // jump, which keeps the feet on their places until take-off and from landing on, adds only its
  // flight (`flight`, both feet).
  std::vector<int> left_judged, right_judged, flight;
};

// A pin or a contact: fix_joint, or relative_translate "contact" (a hand on the hip, on a table).
bool holds_contact(const TypedOp& op) {
  return op.kind == OpKind::kFixJoint ||
         (op.kind == OpKind::kRelativeTranslate && op.direction == program::Direction::kContact);
}

// Contacts hold (docs/ENGINE.md, "Contacts"): a pin or contact whose frames a later op moved (the
// waist bent while a hand is on the hip) is applied again after it, so the joint is back on its
// target. Its outcome in the report stays the first one; Fidelity-Auto judges the result.
Status reapply_contacts(const TypedProgram& program, const SpatialContext& ctx, const std::vector<OpOutcome>& ops,
                        Motion* keyed) {
  for (size_t k = 0; k < ops.size(); ++k) {
    const TypedOp& op = program.ops[static_cast<size_t>(ops[k].index)];
    if (!holds_contact(op)) continue;
    const bool moved_later = std::any_of(ops.begin() + static_cast<long>(k) + 1, ops.end(), [&](const OpOutcome& o) {
      return program.ops[static_cast<size_t>(o.index)].kind != OpKind::kChangeSpeed && o.first <= ops[k].last &&
             o.last >= ops[k].first;
    });
    if (!moved_later) continue;
    OpOutcome again;
    if (Status s = apply_spatial_op(op, ctx, keyed, &again); !s.ok()) return s;
  }
  return Status::Ok();
}

// Steps 1-2: resolves each op's times and applies the spatial ones to `keyed` (then the contacts
// again where a later op moved them); speed ops are only resolved here (retimed in step 5).
Status edit_keyframes(const TypedProgram& program, const EditInput& in, const MotionAnalysis& before, Motion* keyed,
                      Edits* edits, EditReport* report) {
  Status s;
  TimeContext tc;
  tc.motion = &before.motion();
  tc.analysis = &before;
  tc.playhead = in.playhead;
  tc.motion_name = in.loaded_name;
  TimeResolver times(tc);
  SpatialContext ctx;
  ctx.loaded = &before;
  ctx.times = &times;
  ctx.ops = &program.ops;
  for (size_t i = 0; i < program.ops.size(); ++i) {
    const TypedOp& op = program.ops[i];
    OpOutcome out;
    out.index = static_cast<int>(i);
    if (op.kind == OpKind::kChangeSpeed) {
      out.op = op.source;
      out.typed = op;
      out.text = program::print_op(op.source);
      s = times.resolve_interval(op.time, op.end, &out.first, &out.last);
      if (!s.ok()) return s;
      if (op.speed != Speed::kPause && out.first == out.last) {
        // A speed change at one moment affects the movement around it: 0.5 s on each side.
        out.first = before.clamp_frame(out.first - before.seconds_to_frames(0.5));
        out.last = before.clamp_frame(out.last + before.seconds_to_frames(0.5));
      }
      report->ops.push_back(out);
      continue;
    }
    s = apply_spatial_op(op, ctx, keyed, &out);
    if (!s.ok()) {
      return Status(s.code(), s.message().rfind("line ", 0) == 0 || op.line == 0
                                  ? s.message()
                                  : "line " + std::to_string(op.line) + ": " + s.message());
    }
    edits->keyframes.insert(edits->keyframes.end(), out.frames.begin(), out.frames.end());
    if (out.left_leg) edits->left_moved.insert(edits->left_moved.end(), out.frames.begin(), out.frames.end());
    if (out.right_leg) edits->right_moved.insert(edits->right_moved.end(), out.frames.begin(), out.frames.end());
    if (out.takeoff >= 0) {
      for (int f = out.takeoff; f <= out.landing; ++f) edits->flight.push_back(f);
    } else {
      if (out.left_leg) edits->left_judged.insert(edits->left_judged.end(), out.frames.begin(), out.frames.end());
      if (out.right_leg) edits->right_judged.insert(edits->right_judged.end(), out.frames.begin(), out.frames.end());
    }
    // Ops that place a foot themselves (a foot moved or pinned, a jump, toes): the floor clamp keeps
    // their ankle and leaves the toe as they set it. A hip or knee rotation does not place the foot.
    if (op.kind != OpKind::kRotate) {
      if (out.left_leg) edits->left_placed.insert(edits->left_placed.end(), out.frames.begin(), out.frames.end());
      if (out.right_leg) edits->right_placed.insert(edits->right_placed.end(), out.frames.begin(), out.frames.end());
    }
    report->ops.push_back(std::move(out));
  }
  return reapply_contacts(program, ctx, report->ops, keyed);
}

// Step 5: the speed ops in program order; each segment is found through the earlier warps.
// `time_map` (per frame of `edited`, the loaded time it shows) follows the warps.
Status retime(Motion* edited, std::vector<double>* time_map, std::vector<OpOutcome>* ops, double fps) {
  for (OpOutcome& o : *ops) {
    if (o.typed.kind != OpKind::kChangeSpeed) continue;
    const double s0 = o.first / fps, e0 = o.last / fps;
    SpeedChange change;
    change.speed = o.typed.speed;
    const int a = output_frame_of(*time_map, s0), b = output_frame_of(*time_map, e0);
    change.start = a / fps;
    change.end = b / fps;
    change.factor = speed_factor(o.typed.speed, o.typed.amount);
    change.hold = o.typed.speed == Speed::kPause ? (o.last > o.first ? e0 - s0 : pause_seconds(o.typed.amount)) : 0.0;
    if (o.typed.speed == Speed::kPause) change.end = change.start;
    const TimeWarp warp = make_speed_warp(change, edited->duration(), fps);
    auto warped = apply_time_warp(*edited, warp);
    if (!warped.ok()) {
      return Status(warped.status().code(),
                    (o.typed.line ? "line " + std::to_string(o.typed.line) + ": " : std::string()) +
                        "do_change_speed: " + warped.status().message());
    }
    Motion retimed = std::move(warped.value());
    std::vector<double> new_map(static_cast<size_t>(retimed.frame_count()));
    for (int i = 0; i < retimed.frame_count(); ++i) {
      new_map[static_cast<size_t>(i)] = interpolate_time_map(*time_map, warp.source_time(i / fps) * fps);
    }
    o.source_seconds = change.end - change.start;
    if (o.typed.speed == Speed::kPause) {
      o.hold_seconds = change.hold;
      const int center = static_cast<int>(std::lround((change.start + 0.5 * change.hold) * fps));
      const double held = (held_frames(retimed, std::min(center, retimed.frame_count() - 1), 0.01) - 1) / fps;
      o.output_seconds = held;
      o.passed = held >= 0.8 * change.hold;
      o.check = "the pose holds for " + std::to_string(held).substr(0, 5) + " s (asked " +
                std::to_string(change.hold).substr(0, 5) + " s)";
      o.first = a;
      o.last = a;
    } else {
      o.output_seconds = warp.output_duration() - (edited->duration() - (change.end - change.start));
      const double ratio = o.source_seconds > 0 ? o.output_seconds / o.source_seconds : 1.0;
      o.passed = o.typed.speed == Speed::kFast ? ratio <= 0.8 : ratio >= 1.25;
      o.check = "segment lasts " + std::to_string(o.output_seconds).substr(0, 5) + " s instead of " +
                std::to_string(o.source_seconds).substr(0, 5) + " s";
    }
    o.frames = {o.first, o.last};
    *edited = std::move(retimed);
    *time_map = std::move(new_map);
  }
  return Status::Ok();
}

// Fidelity of the spatial ops, on the edited motion before retiming. Returns the G-MPJPE to the
// loaded motion (from the analyses' positions); `retimed`: a speed op follows.
// The plausibility rule (docs/ENGINE.md, "Plausibility"), when on: a planted foot that left its
// place, or a foot through the floor, fails every spatial op's check, unless an op asked that foot to
// move. Off, the report's plausibility says the same without changing the checks.
double check_spatial_ops(const MotionAnalysis& before, const Motion& edited, const Edits& edits,
                         const std::vector<Window>& windows, bool plausibility_rule, EditReport* report,
                         bool* retimed) {
  std::vector<OpOutcome>* ops = &report->ops;
  const int n = before.frame_count();
  double error = 0;
  MotionAnalysis after(edited, before.body().height, before.body().floor);
  Plausibility& p = report->plausibility;
  const auto t_plausibility = Clock::now();
  const int blend = std::max(1, static_cast<int>(std::lround(0.1 * before.fps())));  // as the foot clean-up's
  const auto exempt = [&](const std::vector<int>& judged) {
    std::vector<bool> e = moved_on_purpose(n, judged, windows, blend);
    for (int f : edits.flight) e[static_cast<size_t>(std::clamp(f, 0, n - 1))] = true;
    return e;
  };
  p = measure_plausibility(before, after, exempt(edits.left_judged), exempt(edits.right_judged), windows);
  report->times.plausibility = ms_since(t_plausibility);
  const double s = before.body().scale;
  std::string broke;
  if (p.planted_lost > 0) {
    broke = "a planted foot left its place on " + std::to_string(p.planted_lost) + " of " +
            std::to_string(p.planted_frames) + " frames (rising up to " + std::to_string(p.worst_rise).substr(0, 5) +
            " m)";
  }
  if (p.worst_penetration > kPenetrationTolerance * s) {
    broke += (broke.empty() ? "" : "; ") + std::string("a foot went ") +
             std::to_string(p.worst_penetration).substr(0, 5) + " m through the floor";
  }
  p.problem = broke;
  for (OpOutcome& o : *ops) {
    if (o.typed.kind != OpKind::kChangeSpeed) {
      check_fidelity(before, after, &o);
      if (plausibility_rule && !broke.empty() && o.passed) {
        o.passed = false;
        o.check += "; but " + broke;
      }
    }
    *retimed = *retimed || o.typed.kind == OpKind::kChangeSpeed;
  }
  for (int f = 0; f < n; ++f) {
    for (int j = 0; j < canonical::kJointCount; ++j) error += (after.position(f, j) - before.position(f, j)).norm();
  }
  return error / (static_cast<double>(n) * canonical::kJointCount);
}

// The report's header: the program as written, its motions, the input's rate and length.
void start_report(const TypedProgram& program, const Motion& loaded, EditReport* report) {
  report->program = program::print_program(program.source);
  report->load = program.source.load;
  report->save = program.source.save;
  report->fps = loaded.fps();
  report->frames_in = loaded.frame_count();
}

// Known frames are enforced exactly, whatever the infiller did: keyframes from `keyed`, frames
// outside every window from `loaded`.
void enforce_known_frames(const ConstraintSet& c, const Motion& loaded, const Motion& keyed, Motion* edited) {
  for (int f = 0; f < loaded.frame_count(); ++f) {
    const Motion& from = c.is_keyframe(f) ? keyed : (c.in_window(f) ? *edited : loaded);
    if (&from == edited) continue;
    for (int j = 0; j < loaded.joint_count(); ++j) edited->rotation(f, j) = from.rotation(f, j);
    edited->set_root_translation(f, from.root_translation(f));
  }
}

// 3-4. Constraints and infill: the edited keyframes, the frames to preserve and the windows
// between, infilled by options.infiller (the spline when none), then the feet cleaned up.
Status infill_edit(const Motion& loaded, const Motion& keyed, const Edits& edits, const MotionAnalysis& before,
                   const EditInput& in, const EngineOptions& options, Motion* edited, EditReport* report) {
  const int n = loaded.frame_count();
  auto t = Clock::now();
  std::vector<int> candidates = in.earlier_edits;
  if (options.preserve_extrema) {
    const auto extrema = before.important_frames();
    candidates.insert(candidates.end(), extrema.begin(), extrema.end());
  }
  ConstraintOptions co;
  co.window_seconds = options.window_seconds;
  const ConstraintSet c = build_constraints(loaded, keyed, edits.keyframes, candidates, co);
  SplineInfiller spline;
  Infiller* infiller = options.infiller ? options.infiller : &spline;
  auto filled = infiller->infill(c);
  report->infiller = infiller->name();  // after the infill: an "auto" infiller chooses on first use
  if (!filled.ok()) return filled.status();
  if (filled->frame_count() != n || filled->joint_count() != loaded.joint_count()) {
    return Status(StatusCode::kInternal,
                  std::string("infiller '") + infiller->name() + "' returned a motion of the wrong shape");
  }
  *edited = std::move(filled.value());
  enforce_known_frames(c, loaded, keyed, edited);
  report->times.infill = ms_since(t);
  t = Clock::now();
  if (options.foot_cleanup) {
    FootCleanupOptions fo;
    fo.left_moved = edits.left_moved;
    fo.right_moved = edits.right_moved;
    fo.left_placed = edits.left_placed;
    fo.right_placed = edits.right_placed;
    report->foot_cleanup_frames = clean_up_feet(c, before, edited, fo);
  }
  report->times.foot_cleanup = ms_since(t);
  report->keyframes = c.keyframes;
  report->preserved = c.preserved;
  report->windows = c.windows;
  return Status::Ok();
}

// A warning for each op whose legs reached the asked angle on only some planted frames.
void warn_stance_limits(EditReport* report) {
  for (const OpOutcome& o : report->ops) {
    if (o.stance_limited > 0) {
      report->warnings.push_back("line " + std::to_string(o.typed.line) + ": with the " +
                                 std::string(o.stance_limited == 1 ? "foot" : "feet") +
                                 " kept on the ground, the legs reach the asked angle on only " +
                                 std::to_string(o.stance_frames - o.stance_limited) + " of " +
                                 std::to_string(o.stance_frames) + " planted frames (the nearest pose is used)");
    }
  }
}

// Frames to preserve in later edits, in output frames: earlier edits and this edit's keyframes
// (run ends for intervals), sorted, each once.
std::vector<int> edited_output_frames(const std::vector<int>& earlier_edits, const std::vector<int>& keyframes,
                                      const std::vector<double>& time_map, double fps) {
  std::vector<int> marks = earlier_edits;
  for (size_t i = 0; i < keyframes.size(); ++i) {
    const bool run_start = i == 0 || keyframes[i - 1] != keyframes[i] - 1;
    const bool run_end = i + 1 == keyframes.size() || keyframes[i + 1] != keyframes[i] + 1;
    if (run_start || run_end) marks.push_back(keyframes[i]);
  }
  std::vector<int> out;
  for (int f : marks) out.push_back(output_frame_of(time_map, f / fps));
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

}  // namespace

// The whole pipeline on a motion whose times are already frames of it (or entire_motion).
// `program.source` is the program as written: its times are not the local ones (the report's
// program text is set by run_program).
Expected<EditResult> run_local(const TypedProgram& program, const EditInput& in, const EngineOptions& options) {
  Status s;
  const auto t_start = Clock::now();
  const Motion& loaded = *in.loaded;
  const int n = loaded.frame_count();
  const double fps = loaded.fps();
  EditResult result;
  EditReport& report = result.report;
  start_report(program, loaded, &report);

  // 1-2. Resolve times and edit keyframes on a working copy.
  auto t = Clock::now();
  MotionAnalysis before(loaded, in.body_height, in.floor);
  Motion keyed = loaded;
  Edits edits;
  s = edit_keyframes(program, in, before, &keyed, &edits, &report);
  if (!s.ok()) return s;
  const std::vector<int>& keyframes = edits.keyframes;
  report.times.resolve_and_edit = ms_since(t);

  // 3-4. Constraints and infill.
  Motion edited = loaded;
  if (!keyframes.empty()) {
    s = infill_edit(loaded, keyed, edits, before, in, options, &edited, &report);
    if (!s.ok()) return s;
  } else {
    report.infiller = "none";
  }

  // Fidelity of the spatial ops, on the edited motion before retiming.
  t = Clock::now();
  bool retimed = false;
  const double unretimed_error =
      check_spatial_ops(before, edited, edits, report.windows, options.plausibility_rule, &report, &retimed);
  warn_stance_limits(&report);
  report.times.metrics = ms_since(t);

  // 5. Retiming, in program order; each segment is found through the earlier warps.
  t = Clock::now();
  std::vector<double> time_map(static_cast<size_t>(n));
  for (int f = 0; f < n; ++f) time_map[static_cast<size_t>(f)] = f / fps;
  s = retime(&edited, &time_map, &report.ops, fps);
  if (!s.ok()) return s;
  report.times.retime = ms_since(t);
  result.edited_frames = edited_output_frames(in.earlier_edits, keyframes, time_map, fps);

  t = Clock::now();
  if (retimed) {
    auto d = g_mpjpe(sample_at_times(loaded, time_map), edited);
    report.g_mpjpe = d.ok() ? *d : 0.0;
  } else {
    report.g_mpjpe = unretimed_error;
  }
  for (const OpOutcome& o : report.ops) {
    ++report.fidelity_total;
    if (o.passed) ++report.fidelity_passed;
  }
  report.times.metrics += ms_since(t);
  report.frames_out = edited.frame_count();
  result.motion = std::move(edited);
  result.time_map = std::move(time_map);
  report.times.total = ms_since(t_start);
  return result;
}

namespace {

struct Resolved {
  bool entire = false;
  int start = 0, end = 0;
  bool has_end = false;
};

// at_frame(frame), typed and as written.
program::TypedTime frame_time(int frame, int line) {
  program::TypedTime t;
  t.fn = t.source.fn = program::TimeFn::kAtFrame;
  t.frame = t.source.frame = frame;
  t.line = t.source.line = line;
  return t;
}

// Replaces an op's times (typed and as written) by frames.
void set_times(TypedOp* op, const program::TypedTime& start, const std::optional<program::TypedTime>& end) {
  op->time = start;
  op->source.time = start.source;
  if (end) {
    op->end = end;
    op->source.end = end->source;
  }
}

void shift_outcome(OpOutcome* o, int by) {
  const std::string jump_frames = o->takeoff >= 0 ? jump_frames_text(*o) : std::string();
  o->first += by;
  o->last += by;
  for (int& f : o->frames) f += by;
  if (o->takeoff >= 0) {
    o->takeoff += by;
    o->landing += by;
    // The check text names the jump's frames too.
    if (o->check.rfind(jump_frames, 0) == 0) o->check = jump_frames_text(*o) + o->check.substr(jump_frames.size());
  }
}

// occurrence="all" (docs/MEO_LANGUAGE.md, "Repeated moments"): the op runs once per occurrence,
// each reported under the program's call (`origin` maps the expanded ops back). On an interval (the
// validator has both ends at every occurrence, or no end) each start pairs with the next end.
Expected<TypedProgram> expand_occurrences(const TypedProgram& program, TimeResolver* resolver,
                                          std::vector<int>* origin) {
  TypedProgram expanded;
  expanded.source = program.source;
  for (size_t i = 0; i < program.ops.size(); ++i) {
    const TypedOp& op = program.ops[i];
    if (op.time.occurrence.kind != program::OccurrenceKind::kAll) {
      expanded.ops.push_back(op);
      origin->push_back(static_cast<int>(i));
      continue;
    }
    const int verb_joint = program::is_interval_op(op.kind) ? -1 : moving_joint(op.joint);
    auto frames = resolver->resolve_all(op.time, verb_joint);
    if (!frames.ok()) return frames.status();
    // Each start pairs with the first end at or after it not yet taken, as one occurrence's span (an
    // end before every start, or a start after every end, has no pair).
    std::vector<std::pair<int, std::optional<int>>> spans;
    if (op.end) {
      auto e = resolver->resolve_all(*op.end, -1);
      if (!e.ok()) return e.status();
      size_t j = 0;
      for (int f : *frames) {
        while (j < e->size() && (*e)[j] < f) ++j;
        if (j == e->size()) break;
        spans.push_back({f, (*e)[j++]});
      }
      if (spans.empty()) {
        return InvalidArgument(program::print_op(op.source) + ": no occurrence of its end comes after an " +
                               "occurrence of its start; give one occurrence (a number) instead of \"all\"");
      }
    } else {
      for (int f : *frames) spans.push_back({f, std::nullopt});
    }
    for (const auto& [first, last] : spans) {
      TypedOp one = op;
      const std::optional<program::TypedTime> end =
          last ? std::optional<program::TypedTime>(frame_time(*last, op.end->line)) : std::nullopt;
      set_times(&one, frame_time(first, op.time.line), end);
      expanded.ops.push_back(one);
      origin->push_back(static_cast<int>(i));
    }
  }
  return expanded;
}

// Splice: the edited stretch [lo, hi] of `full` replaced by `part` (which may differ in length);
// untouched frames are copied as they are. With the length unchanged the result shares the loaded
// motion's storage, and only the blocks holding changed frames are copied.
void splice(const Motion& full, int lo, int hi, Motion* part, Motion* out) {
  const int n = full.frame_count();
  const double fps = full.fps();
  const int local_in = hi - lo + 1, local_out = part->frame_count();
  const int total = n - local_in + local_out;
  if (local_in == n) {
    *out = std::move(*part);
  } else if (local_out == local_in) {
    *out = full;
    for (int f = 0; f < local_out; ++f) {
      bool same = part->root_translation(f) == full.root_translation(lo + f);
      for (int j = 0; same && j < full.joint_count(); ++j) {
        same = part->rotation(f, j).coeffs() == full.rotation(lo + f, j).coeffs();
      }
      if (same) continue;
      for (int j = 0; j < full.joint_count(); ++j) out->rotation(lo + f, j) = part->rotation(f, j);
      for (int j : full.skeleton().translating_joints()) out->set_translation(lo + f, j, part->translation(f, j));
    }
  } else {
    *out = Motion(full.skeleton(), fps, total);
    out->set_source_unit_scale(full.source_unit_scale());
    out->set_source_name(full.source_name());
    auto copy = [&](const Motion& from, int ff, int tf) {
      for (int j = 0; j < full.joint_count(); ++j) out->rotation(tf, j) = from.rotation(ff, j);
      for (int j : full.skeleton().translating_joints()) out->set_translation(tf, j, from.translation(ff, j));
    };
    for (int f = 0; f < lo; ++f) copy(full, f, f);
    for (int f = 0; f < local_out; ++f) copy(*part, f, lo + f);
    for (int f = hi + 1; f < n; ++f) copy(full, f, f - local_in + local_out);
  }
}

// The local run's report in frames of the whole clip, its ops under the program's own calls.
void shift_report(const TypedProgram& program, const std::vector<int>& origin, int lo, EditReport* rep) {
  for (OpOutcome& o : rep->ops) {
    o.index = origin[static_cast<size_t>(o.index)];
    o.typed = program.ops[static_cast<size_t>(o.index)];
    o.op = o.typed.source;
    o.text = program::print_op(o.op);
    shift_outcome(&o, lo);
  }
  for (int& f : rep->keyframes) f += lo;
  for (int& f : rep->preserved) f += lo;
  for (Window& w : rep->windows) {
    w.first += lo;
    w.last += lo;
  }
}

// Every op's times resolved on the whole clip, and the span [lo, hi] of the frames they name (the
// whole clip when one is entire_motion).
Status resolve_times(const TypedProgram& expanded, TimeResolver* resolver, int n, std::vector<Resolved>* times, int* lo,
                     int* hi) {
  times->assign(expanded.ops.size(), Resolved());
  *lo = n - 1;
  *hi = 0;
  for (size_t i = 0; i < expanded.ops.size(); ++i) {
    const TypedOp& op = expanded.ops[i];
    const bool single = !program::is_interval_op(op.kind);
    auto a = resolver->resolve(op.time, single ? moving_joint(op.joint) : -1);
    if (!a.ok()) return a.status();
    Resolved& r = (*times)[i];
    if (*a == kEntireMotion) {
      r.entire = true;
      *lo = 0;
      *hi = n - 1;
      continue;
    }
    r.start = r.end = *a;
    if (op.end) {
      auto b = resolver->resolve(*op.end, -1);
      if (!b.ok()) return b.status();
      r.end = *b == kEntireMotion ? n - 1 : *b;
      r.has_end = true;
    }
    *lo = std::min({*lo, r.start, r.end});
    *hi = std::max({*hi, r.start, r.end});
  }
  return Status::Ok();
}

// The program on the stretch starting at frame lo: each resolved time as a frame of the stretch.
TypedProgram local_program(const TypedProgram& expanded, const std::vector<Resolved>& times, int lo) {
  TypedProgram local = expanded;
  for (size_t i = 0; i < local.ops.size(); ++i) {
    TypedOp& op = local.ops[i];
    const Resolved& r = times[i];
    if (r.entire) continue;  // kept as entire_motion: the stretch is then the whole clip
    set_times(&op, frame_time(r.start - lo, op.time.line),
              r.has_end ? std::optional<program::TypedTime>(frame_time(r.end - lo, 0)) : std::nullopt);
  }
  return local;
}

// The whole clip's time map: frames outside the stretch keep their times, the stretch's follow
// the local run's map from lo's time.
std::vector<double> spliced_time_map(int n, int lo, int hi, int local_out, double fps,
                                     const std::vector<double>& local_map) {
  const int local_in = hi - lo + 1;
  std::vector<double> map(static_cast<size_t>(n - local_in + local_out));
  for (int f = 0; f < lo; ++f) map[static_cast<size_t>(f)] = f / fps;
  for (int f = 0; f < local_out; ++f) map[static_cast<size_t>(lo + f)] = lo / fps + local_map[static_cast<size_t>(f)];
  for (int f = hi + 1; f < n; ++f) map[static_cast<size_t>(f - local_in + local_out)] = f / fps;
  return map;
}

// Earlier edits outside the stretch and the local run's edited frames, in frames of the result,
// sorted, each once.
std::vector<int> spliced_edited_frames(const std::vector<int>& earlier_edits, const std::vector<int>& local_edited,
                                       int lo, int hi, int local_out) {
  const int local_in = hi - lo + 1;
  std::vector<int> out;
  for (int f : earlier_edits) {
    if (f < lo) out.push_back(f);
    if (f > hi) out.push_back(f - local_in + local_out);
  }
  for (int f : local_edited) out.push_back(f + lo);
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

}  // namespace

Status check_window_seconds(double seconds) {
  if (std::isfinite(seconds) && seconds > 0 && seconds <= kMaxWindowSeconds) return Status::Ok();
  return InvalidArgument("window_seconds must be in (0, " + std::to_string(static_cast<int>(kMaxWindowSeconds)) +
                         "] seconds, got " + std::to_string(seconds));
}

Expected<EditResult> run_program(const program::Program& program, const EditInput& in, const EngineOptions& options) {
  Status s = check_input(program, in);
  if (!s.ok()) return s;
  s = check_options(options);
  if (!s.ok()) return s;
  auto typed = program::compile_program(program);  // docs/ARCHITECTURE.md, "Typed programs"
  if (!typed.ok()) return typed.status();
  const auto t_start = Clock::now();
  const Motion& full = *in.loaded;
  const int n = full.frame_count();
  const double fps = full.fps();

  // Resolve every time on the whole clip, then edit only the stretch the edit can reach: the
  // resolved frames, their transition windows and a margin. Cost then follows the edit, not the clip.
  TimeContext tc;
  tc.motion = &full;
  tc.body_height = in.body_height;
  tc.floor = in.floor;
  tc.playhead = in.playhead;
  tc.motion_name = in.loaded_name;
  TimeResolver resolver(tc);
  std::vector<int> origin;  // per op of `expanded`, its index in `program`
  auto expanded_or = expand_occurrences(*typed, &resolver, &origin);
  if (!expanded_or.ok()) return expanded_or.status();
  std::vector<Resolved> times;
  int lo = 0, hi = 0;
  s = resolve_times(*expanded_or, &resolver, n, &times, &lo, &hi);
  if (!s.ok()) return s;
  // In double, then clamped: (window + 0.75) * fps must not be converted to int unbounded.
  const double margin_d = std::ceil((options.window_seconds + 0.75) * fps);
  const int margin = margin_d < n ? static_cast<int>(margin_d) : n;
  lo = std::max(0, lo - margin);
  hi = std::min(n - 1, hi + margin);

  const TypedProgram local = local_program(*expanded_or, times, lo);
  auto part = lo == 0 && hi == n - 1 ? Expected<Motion>(full) : clip(full, lo, hi - lo + 1);
  if (!part.ok()) return part.status();
  EditInput li = in;
  li.loaded = &*part;
  li.floor = resolver.floor();
  li.earlier_edits.clear();
  for (int f : in.earlier_edits) {
    if (f >= lo && f <= hi) li.earlier_edits.push_back(f - lo);
  }
  auto r = run_local(local, li, options);
  if (!r.ok()) return r.status();
  EditResult out;
  EditResult& lr = *r;
  if (const std::string bad = first_non_finite(lr.motion); !bad.empty()) {
    return Status(StatusCode::kInternal, "run_program: the edit produced a non-finite value (" + bad +
                                             "); nothing was changed. Please report this program and motion.");
  }
  const int local_in = hi - lo + 1, local_out = lr.motion.frame_count();
  if (Status st =
          check_motion_size(static_cast<double>(n) - local_in + local_out, full.joint_count(), "the edited motion");
      !st.ok()) {
    return st;
  }
  const int total = n - local_in + local_out;
  splice(full, lo, hi, &lr.motion, &out.motion);
  out.time_map = spliced_time_map(n, lo, hi, local_out, fps, lr.time_map);
  out.edited_frames = spliced_edited_frames(in.earlier_edits, lr.edited_frames, lo, hi, local_out);

  out.report = std::move(lr.report);
  EditReport& rep = out.report;
  rep.program = program::print_program(program);
  rep.warnings.insert(rep.warnings.begin(), program.warnings.begin(), program.warnings.end());
  rep.frames_in = n;
  rep.frames_out = total;
  shift_report(*typed, origin, lo, &rep);
  // Frames outside the stretch are identical, so they add nothing to the error sum.
  rep.g_mpjpe = lr.report.g_mpjpe * local_out / static_cast<double>(total);
  rep.edited_from = lo;
  rep.edited_to = hi;
  rep.times.total = ms_since(t_start);
  return out;
}

}  // namespace meo
