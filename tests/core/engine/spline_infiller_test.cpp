// The spline infill (docs/ENGINE.md, "The pipeline"): two keyframes of different ops one frame apart are
// not a frame's motion. "Move the waist down a lot" and both knees bent a lot at one moment key the
// pelvis on adjacent frames at heights far apart; their difference, taken as the slope of the
// 30-frame blend back to the source, sank the pelvis up to a metre below both keys and put the feet
// 0.6 m through the floor. The blend must stay between the values it joins, on four train clips.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <string>

#include "clips.hpp"
#include "meo/core/engine/engine.hpp"
#include "meo/core/program/parser.hpp"

namespace meo {
namespace {

const char* kProgram =
    "def edit():\n"
    "    load_motion(\"motion_0\")\n"
    "    do_translate(\"waist\", \"down\", at_frame(39, is_verb=True), amount=\"a_lot\")\n"
    "    do_rotate(\"left_knee\", \"flex\", at_frame(39, is_verb=True), amount=\"a_lot\")\n"
    "    do_rotate(\"right_knee\", \"flex\", at_frame(39, is_verb=True), amount=\"a_lot\")\n"
    "    save_motion(\"motion_1\")\n";

TEST(SplineInfiller, AdjacentKeysOfTwoOpsDoNotOvershootTheBlend) {
  auto program = program::parse_program(kProgram);
  ASSERT_TRUE(program.ok()) << program.status().message();
  for (const char* path : {"cmu-cc/007_01.bvh", "cmu-cc/003_02.bvh", "cmu-cc/005_16.bvh", "cmu-cc/002_03.bvh"}) {
    const test::Clip clip = test::load_clip(path, path, 0.0, 0.0);
    EditInput in;
    in.loaded = &clip.canonical;
    in.body_height = clip.body_height;
    auto r = run_program(*program, in);
    ASSERT_TRUE(r.ok()) << path << ": " << r.status().message();
    const std::vector<int>& keys = r->report.keyframes;
    ASSERT_FALSE(keys.empty()) << path;
    // The lowest the pelvis may go: its lowest keyed height, or the source's own at that frame.
    double lowest_key = 1e9;
    for (int k : keys) lowest_key = std::min(lowest_key, r->motion.root_translation(k).y());
    double worst = 0;  // m below both
    for (int f = 0; f < r->motion.frame_count(); ++f) {
      const double floor_of_blend = std::min(lowest_key, clip.canonical.root_translation(f).y());
      worst = std::max(worst, floor_of_blend - r->motion.root_translation(f).y());
    }
    const Plausibility& p = r->report.plausibility;
    std::printf("%s: keys at frames", path);
    for (int k : keys) std::printf(" %d", k);
    std::printf("; pelvis at most %.3f m below its keys and the source, feet %.3f m through the floor\n", worst,
                p.worst_penetration);
    EXPECT_LE(worst, 0.005) << path;
    EXPECT_LE(p.worst_penetration, kPenetrationTolerance) << path << ": " << p.problem;
  }
}

}  // namespace
}  // namespace meo
