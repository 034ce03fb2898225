// G-MPJPE on cases with known answers, and the engine's report agreeing with it.
#include "meo/core/metrics/metrics.hpp"

#include <gtest/gtest.h>

#include "clips.hpp"
#include "meo/core/engine/engine.hpp"
#include "meo/core/program/parser.hpp"
#include "meo/core/resample.hpp"

namespace meo {
namespace {

TEST(Metrics, GMpjpeOfAShiftIsTheShift) {
  const test::Clip c = test::walk_clip();
  Motion moved = c.canonical;
  for (int f = 0; f < moved.frame_count(); ++f)
    moved.set_root_translation(f, moved.root_translation(f) + Vec3(0.3, 0, 0.4));
  EXPECT_NEAR(*g_mpjpe(c.canonical, moved), 0.5, 1e-9);
  EXPECT_DOUBLE_EQ(*g_mpjpe(c.canonical, c.canonical), 0.0);
  // Half the frames moved: half the error.
  Motion half = c.canonical;
  for (int f = 0; f < half.frame_count(); f += 2)
    half.set_root_translation(f, half.root_translation(f) + Vec3(0, 1, 0));
  const double share = ((half.frame_count() + 1) / 2) / static_cast<double>(half.frame_count());
  EXPECT_NEAR(*g_mpjpe(c.canonical, half), share, 1e-9);
  auto shorter = clip(c.canonical, 0, 10);
  EXPECT_FALSE(g_mpjpe(c.canonical, *shorter).ok());
}

TEST(Metrics, TheReportGivesTheSameGMpjpe) {
  const test::Clip c = test::kick_clip();
  auto p = program::parse_program(
      "def edit():\n    load_motion(\"motion_0\")\n    do_translate(\"waist\", \"down\", at_frame(100))\n"
      "    do_rotate(\"left_shoulder\", \"flex\", at_frame(200))\n    save_motion(\"motion_1\")\n");
  ASSERT_TRUE(p.ok());
  EditInput in;
  in.loaded = &c.canonical;
  in.body_height = c.body_height;
  auto r = run_program(*p, in);
  ASSERT_TRUE(r.ok()) << r.status().message();
  EXPECT_GT(r->report.g_mpjpe, 0.001);
  EXPECT_NEAR(r->report.g_mpjpe, *g_mpjpe(c.canonical, r->motion), 1e-9);
}

}  // namespace
}  // namespace meo
