// Every operator x direction x time function on real clips (a kick, a walk, a jump, a dance):
// each program must run, and Fidelity-Auto must pass for at least 95% of them. The failures are
// printed; docs/MEO_LANGUAGE.md lists them as known limitations.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <map>

#include "clips.hpp"
#include "meo/core/engine/engine.hpp"
#include "meo/core/metrics/plausibility.hpp"
#include "meo/core/program/parser.hpp"
#include "meo/core/program/vocabulary.hpp"

namespace meo {
namespace {

using program::OpKind;

struct Case {
  std::string clip;
  std::string program;
};

std::string wrap(const std::string& call) {
  return "def edit():\n    load_motion(\"motion_0\")\n    " + call + "\n    save_motion(\"motion_1\")\n";
}

std::string q(const std::string& s) { return "\"" + s + "\""; }

// Time expressions for single-time ops, given the edited joint and the clip length.
std::vector<std::string> single_times(const std::string& joint, int frames) {
  const std::string self = joint == "waist" ? "waist" : joint;
  const std::string reach = joint.find("left") != std::string::npos ? "left_hand" : "right_hand";
  return {"at_frame(" + std::to_string(frames / 3) + ")",
          "at_global_moment(\"start_of_motion\")",
          "at_global_moment(\"middle_of_motion\")",
          "at_global_moment(\"end_of_motion\")",
          "at_global_moment(\"entire_motion\")",
          "when_joint(" + q(self) + ", \"highest\")",
          "as_joint(\"waist\", \"lowest\")",
          "before_joint(" + q(reach) + ", \"furthest_from_body\")",
          "after_joint(\"left_foot\", \"leaves_ground\")",
          "get_current_frame()",
          "at_frame(" + std::to_string(frames / 4) + ", is_verb=True)",
          "when_joint(" + q(self) + ", \"midrange_height\", is_verb=True)",
          "when_joint(\"right_foot\", \"touches_ground\")",
          "as_joint(" + q(reach) + ", \"closest_to_body\")"};
}

// (start, end) pairs for interval ops.
std::vector<std::string> intervals(int frames) {
  return {"at_frame(" + std::to_string(frames / 4) + "), at_frame(" + std::to_string(frames / 2) + ")",
          "at_global_moment(\"entire_motion\")",
          "at_global_moment(\"start_of_motion\"), at_global_moment(\"middle_of_motion\")",
          "when_joint(\"waist\", \"highest\"), at_global_moment(\"end_of_motion\")",
          "after_joint(\"right_foot\", \"leaves_ground\"), after_joint(\"left_foot\", \"touches_ground\")",
          "get_current_frame(), at_global_moment(\"end_of_motion\")",
          "at_frame(" + std::to_string(frames / 2) + ")"};
}

std::string target_for(const std::string& joint, const std::string& direction) {
  if (joint == "waist") return direction == "below" ? "head" : "left_foot";
  if (joint.find("hand") != std::string::npos) return direction == "below" ? "chest" : "head";
  const std::string other = joint == "left_foot" ? "right_knee" : "left_knee";
  if (direction == "above" || direction == "contact" || direction == "towards" || direction == "away") return "ground";
  return other;
}

std::vector<std::string> all_calls(int frames) {
  std::vector<std::string> calls;
  for (const auto& j : program::editable_joints(OpKind::kRotate)) {
    for (const auto& d : program::directions_for(OpKind::kRotate, j)) {
      for (const auto& t : single_times(j, frames)) calls.push_back("do_rotate(" + q(j) + ", " + q(d) + ", " + t + ")");
    }
  }
  for (const auto& j : program::editable_joints(OpKind::kTranslate)) {
    for (const auto& d : program::directions_for(OpKind::kTranslate, j)) {
      for (const auto& t : single_times(j, frames))
        calls.push_back("do_translate(" + q(j) + ", " + q(d) + ", " + t + ")");
    }
  }
  for (const auto& j : program::editable_joints(OpKind::kRelativeTranslate)) {
    for (const auto& d : program::directions_for(OpKind::kRelativeTranslate, j)) {
      for (const auto& t : intervals(frames)) {
        calls.push_back("do_relative_translate(" + q(j) + ", " + q(target_for(j, d)) + ", " + q(d) + ", " + t + ")");
      }
    }
  }
  const std::map<std::string, std::vector<std::string>> locations = {{"left_hand", {"in_place", "right_hand", "head"}},
                                                                     {"right_hand", {"in_place", "left_hip", "ground"}},
                                                                     {"left_foot", {"ground", "in_place"}},
                                                                     {"right_foot", {"ground", "in_place"}},
                                                                     {"waist", {"in_place"}}};
  for (const auto& [j, locs] : locations) {
    for (const auto& l : locs) {
      for (const auto& t : intervals(frames)) calls.push_back("do_fix_joint(" + q(j) + ", " + q(l) + ", " + t + ")");
    }
  }
  for (const auto& s : program::speeds()) {
    for (const auto& t : intervals(frames)) calls.push_back("do_change_speed(" + q(s) + ", " + t + ")");
  }
  // Amounts on a few ops.
  for (const auto& a : program::amounts()) {
    calls.push_back("do_rotate(\"right_knee\", \"flex\", at_global_moment(\"middle_of_motion\"), amount=" + q(a) + ")");
    calls.push_back("do_translate(\"left_hand\", \"up\", at_frame(" + std::to_string(frames / 2) + "), amount=" + q(a) +
                    ")");
    calls.push_back("do_change_speed(\"fast\", at_frame(" + std::to_string(frames / 4) + "), at_frame(" +
                    std::to_string(frames / 2) + "), amount=" + q(a) + ")");
  }
  return calls;
}

// MEO_COMBINATIONS_EVERY=N runs every Nth case only (counted over all clips, so every op kind is
// still reached): the sanitizer stage (scripts/sanitize.sh) samples the suite this way.
int case_stride() {
  const char* every = std::getenv("MEO_COMBINATIONS_EVERY");
  const int n = every ? std::atoi(every) : 1;
  return n > 1 ? n : 1;
}

TEST(EngineCombinations, FidelityAutoOnRealClips) {
  const int stride = case_stride();
  int index = 0;
  const std::vector<test::Clip> clips = {test::kick_clip(), test::walk_clip(), test::jump_clip(), test::dance_clip()};
  int total = 0, passed = 0, errors = 0, at_limit = 0;
  // The plausibility report (docs/ENGINE.md, "Plausibility"), summed over the table.
  int planted = 0, lost = 0, plausible_passes = 0, penetrating = 0;
  std::map<std::string, std::pair<int, int>> by_op;  // op kind -> (passed, total)
  std::vector<std::string> failures;
  for (const auto& clip : clips) {
    for (const auto& call : all_calls(clip.canonical.frame_count())) {
      if (index++ % stride != 0) continue;
      auto p = program::parse_program(wrap(call));
      ASSERT_TRUE(p.ok()) << call << ": " << p.status().message();
      EditInput in;
      in.loaded = &clip.canonical;
      in.body_height = clip.body_height;
      in.playhead = clip.canonical.frame_count() * 2 / 3;
      auto r = run_program(*p, in);
      ++total;
      const std::string kind = call.substr(0, call.find('('));
      ++by_op[kind].second;
      if (!r.ok()) {
        ++errors;
        failures.push_back(clip.name + ": " + call + ": ERROR " + r.status().message());
        continue;
      }
      const auto& o = r->report.ops.front();
      const Plausibility& pl = r->report.plausibility;
      planted += pl.planted_frames;
      lost += pl.planted_lost;
      if (pl.worst_penetration > kPenetrationTolerance) {
        ++penetrating;
        std::printf("  through the floor: %s: %s: %.3f m\n", clip.name.c_str(), call.c_str(), pl.worst_penetration);
      }
      // With the plausibility rule on (EngineOptions::plausibility_rule) the checks change only for
      // an implausible edit: that one is run again with the rule.
      bool rule_pass = o.passed;
      if (!pl.plausible()) {
        EngineOptions with_rule;
        with_rule.plausibility_rule = true;
        auto again = run_program(*p, in, with_rule);
        rule_pass = again.ok() && again->report.ops.front().passed;
      }
      if (rule_pass) ++plausible_passes;
      if (o.passed) {
        ++passed;
        if (o.at_limit) ++at_limit;
        ++by_op[kind].first;
      } else {
        failures.push_back(clip.name + ": " + call + ": " + o.check);
      }
      // Every result is a well-formed motion.
      ASSERT_EQ(r->motion.joint_count(), clip.canonical.joint_count());
      ASSERT_GT(r->motion.frame_count(), 1);
    }
  }
  for (const auto& f : failures) std::printf("  not passed: %s\n", f.c_str());
  for (const auto& [kind, pt] : by_op) std::printf("%-24s %4d / %4d\n", kind.c_str(), pt.first, pt.second);
  std::printf("Fidelity-Auto: %d / %d passed (%.1f%%), %d errors; %d of the passes were joints at their limit\n",
              passed, total, 100.0 * passed / total, errors, at_limit);
  std::printf(
      "plausibility: planted feet kept on %d of %d frames (%.2f%% lost); %d edits put a foot more than 2 cm "
      "through the floor; Fidelity-Auto with the plausibility rule: %d / %d (%.1f%%)\n",
      planted - lost, planted, 100.0 * lost / std::max(1, planted), penetrating, plausible_passes, total,
      100.0 * plausible_passes / total);
  EXPECT_GE(static_cast<double>(passed) / total, 0.95);
  // Plausible edits: planted feet kept on 99% of their frames, no foot more than 2 cm through the floor.
  EXPECT_LT(static_cast<double>(lost) / std::max(1, planted), 0.01);
  EXPECT_EQ(penetrating, 0);
}

}  // namespace
}  // namespace meo
