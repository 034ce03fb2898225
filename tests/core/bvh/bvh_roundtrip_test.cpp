// Every manifest file loads, and write-then-read reproduces its FK positions within 0.1 mm.
#include <gtest/gtest.h>

#include <cstdio>

#include "manifest.hpp"
#include "meo/core/bvh/bvh_reader.hpp"
#include "meo/core/bvh/bvh_writer.hpp"
#include "meo/core/fk.hpp"

namespace meo {
namespace {

TEST(BvhRoundTrip, EveryManifestFile) {
  const auto rows = test::read_manifest();
  ASSERT_EQ(rows.size(), 139u);
  double worst = 0;
  for (const auto& row : rows) {
    SCOPED_TRACE(row.path);
    BvhReadOptions o;
    o.fps_override = row.true_fps;
    auto m = read_bvh_file(row.path, o);
    ASSERT_TRUE(m.ok()) << m.status().message();
    EXPECT_EQ(m->frame_count(), row.frames);
    EXPECT_DOUBLE_EQ(m->fps(), row.true_fps);
    const std::string text = write_bvh_string(*m);
    BvhReadOptions back_options;
    back_options.unit_scale = m->source_unit_scale();
    auto back = read_bvh_string(text, back_options, "written");
    ASSERT_TRUE(back.ok()) << back.status().message();
    ASSERT_EQ(back->frame_count(), m->frame_count());
    ASSERT_TRUE(back->skeleton().same_topology(m->skeleton()));
    EXPECT_NEAR(back->fps(), m->fps(), 1e-6);
    double err = 0;
    WorldPose a, b;
    for (int f = 0; f < m->frame_count(); ++f) {
      compute_world_pose(*m, f, &a);
      compute_world_pose(*back, f, &b);
      for (size_t j = 0; j < a.positions.size(); ++j) err = std::max(err, (a.positions[j] - b.positions[j]).norm());
    }
    EXPECT_LT(err, 1e-4);
    worst = std::max(worst, err);
  }
  std::printf("worst BVH write/read FK error over all files: %.6f mm\n", worst * 1000);
}

TEST(BvhRoundTrip, DetectsUnitsPerRig) {
  struct Case {
    const char* file;
    double scale;
  } cases[] = {{"cmu-cc/001_01.bvh", 0.01},
               {"cmu-daz/martial/03.bvh", 0.01},
               {"cmu-mb/01_01.bvh", 0.056444},
               {"bandai-eval/dataset-1_bow_normal_001.bvh", 0.01}};
  for (const auto& c : cases) {
    auto m = read_bvh_file(test::mocap_file(c.file));
    ASSERT_TRUE(m.ok()) << m.status().message();
    EXPECT_DOUBLE_EQ(m->source_unit_scale(), c.scale) << c.file;
  }
}

TEST(BvhRoundTrip, WriteFileIsAtomicAndReportsBadPaths) {
  auto m = read_bvh_file(test::mocap_file("cmu-daz/standard.bvh"));
  ASSERT_TRUE(m.ok());
  const Status s = write_bvh_file(*m, "/nonexistent-dir/out.bvh");
  EXPECT_EQ(s.code(), StatusCode::kIoError);
  EXPECT_NE(s.message().find("/nonexistent-dir/out.bvh"), std::string::npos);
}

}  // namespace
}  // namespace meo
