#include "meo/core/engine/edit_report.hpp"

#include <nlohmann/json.hpp>

#include "meo/core/program/program.hpp"

namespace meo {

namespace {

nlohmann::json plausibility_json(const Plausibility& p) {
  return {{"plausible", p.plausible()},
          {"problem", p.problem},
          {"planted_frames", p.planted_frames},
          {"planted_kept", p.planted_frames - p.planted_lost},
          {"planted_lost", p.planted_lost},
          {"worst_rise_m", p.worst_rise},
          {"worst_penetration_m", p.worst_penetration},
          {"skating_m_per_s", p.skating},
          {"skating_source_m_per_s", p.skating_source},
          {"max_angular_velocity_deg_per_s", p.max_angular_velocity},
          {"max_angular_velocity_source_deg_per_s", p.max_angular_velocity_source},
          {"max_angular_acceleration_deg_per_s2", p.max_angular_acceleration},
          {"max_angular_acceleration_source_deg_per_s2", p.max_angular_acceleration_source},
          {"edge_jerk_m_per_s3", p.edge_jerk},
          {"edge_jerk_source_m_per_s3", p.edge_jerk_source}};
}

// One op of the report: what it asked, where it acted, how Fidelity-Auto judged it.
nlohmann::json op_json(const OpOutcome& o, double fps) {
  using nlohmann::json;
  json frames = json::array();
  // Long intervals are summarised by their ends.
  if (o.frames.size() <= 16) {
    for (int f : o.frames) frames.push_back(f);
  }
  json j = {{"index", o.index},
            {"call", o.text},
            {"op", program::op_name(o.op.kind)},
            {"first_frame", o.first},
            {"last_frame", o.last},
            {"first_seconds", o.first / fps},
            {"last_seconds", o.last / fps},
            {"frame_count", o.frames.size()},
            {"frames", frames},
            {"fidelity", {{"passed", o.passed}, {"check", o.check}}}};
  if (o.op.kind == program::OpKind::kChangeSpeed) {
    j["source_seconds"] = o.source_seconds;
    j["output_seconds"] = o.output_seconds;
    if (o.typed.speed == program::Speed::kPause) j["hold_seconds"] = o.hold_seconds;
  } else {
    j["magnitude"] = o.magnitude;
  }
  // A rotation on a planted leg that moved the body instead (stance.hpp).
  if (o.stance_frames > 0) {
    j["stance"] = {{"frames", o.stance_frames}, {"limited", o.stance_limited}, {"pelvis_drop_m", o.stance_drop}};
  }
  // A waist lift beyond the legs' reach (docs/ENGINE.md, "Jumps from the ground").
  if (o.takeoff >= 0) {
    j["jump"] = {{"takeoff_frame", o.takeoff},
                 {"apex_frame", o.first},
                 {"landing_frame", o.landing},
                 {"air_seconds", o.air_seconds}};
  }
  if (o.on_toes) j["on_toes"] = true;
  return j;
}

}  // namespace

std::string report_to_json(const EditReport& r, int indent) {
  using nlohmann::json;
  const double fps = r.fps > 0 ? r.fps : 1.0;
  json ops = json::array();
  for (const OpOutcome& o : r.ops) ops.push_back(op_json(o, fps));
  json windows = json::array();
  for (const Window& w : r.windows) {
    windows.push_back({{"first", w.first}, {"last", w.last}, {"open_start", w.open_start}, {"open_end", w.open_end}});
  }
  json j = {{"format", "meo-edit-report"},
            {"version", 1},
            {"instruction", r.instruction},
            {"program", r.program},
            {"load", r.load},
            {"save", r.save},
            {"infiller", r.infiller},
            {"fps", r.fps},
            {"frames_in", r.frames_in},
            {"frames_out", r.frames_out},
            {"edited_stretch", {r.edited_from, r.edited_to}},
            {"seconds_in", r.frames_in > 0 ? (r.frames_in - 1) / fps : 0.0},
            {"seconds_out", r.frames_out > 0 ? (r.frames_out - 1) / fps : 0.0},
            {"ops", ops},
            {"keyframes", r.keyframes.size() <= 64 ? json(r.keyframes) : json(r.keyframes.size())},
            {"preserved_frames", r.preserved},
            {"windows", windows},
            {"foot_cleanup_frames", r.foot_cleanup_frames},
            {"plausibility", plausibility_json(r.plausibility)},
            {"g_mpjpe", r.g_mpjpe},
            {"fidelity", {{"passed", r.fidelity_passed}, {"total", r.fidelity_total}, {"score", r.fidelity_score()}}},
            {"warnings", r.warnings},
            {"translation",
             {{"translator", r.translation.translator},
              {"reading", r.translation.reading},
              {"assumptions", r.translation.assumptions},
              {"tries", r.translation.tries}}},
            {"milliseconds",
             {{"resolve_and_edit", r.times.resolve_and_edit},
              {"infill", r.times.infill},
              {"foot_cleanup", r.times.foot_cleanup},
              {"retime", r.times.retime},
              {"metrics", r.times.metrics},
              {"plausibility", r.times.plausibility},
              {"total", r.times.total}}}};
  return j.dump(indent);
}

}  // namespace meo
