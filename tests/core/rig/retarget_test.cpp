// Retargeting every file of the manifest to the canonical body, and back.
#include "meo/core/rig/retarget.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <map>

#include "manifest.hpp"
#include "meo/core/bvh/bvh_reader.hpp"
#include "meo/core/fk.hpp"

namespace meo {
namespace {

using namespace canonical;

Expected<Motion> load(const test::ManifestRow& row) {
  BvhReadOptions o;
  o.fps_override = row.true_fps;
  return read_bvh_file(row.path, o);
}

TEST(Retarget, RejectsEmptyMotionAndUnknownRig) {
  Skeleton sk;
  Joint root;
  root.name = "Root";
  root.channels = {Channel::kXpos, Channel::kYpos, Channel::kZpos, Channel::kZrot, Channel::kXrot, Channel::kYrot};
  sk.add_joint(root);
  Joint child;
  child.name = "Thing";
  child.parent = 0;
  child.offset = Vec3(0, 1, 0);
  child.channels = {Channel::kZrot};
  sk.add_joint(child);
  auto empty = retarget_to_canonical(Motion(sk, 30, 0));
  EXPECT_EQ(empty.status().code(), StatusCode::kInvalidArgument);
  auto unknown = retarget_to_canonical(Motion(sk, 30, 3));
  ASSERT_FALSE(unknown.ok());
  EXPECT_EQ(unknown.status().code(), StatusCode::kRigError);
  EXPECT_NE(unknown.status().message().find("left_knee"), std::string::npos) << unknown.status().message();
  EXPECT_NE(unknown.status().message().find("Thing"), std::string::npos) << unknown.status().message();
}

// Every manifest file: plausible height, grounded feet, mapped joints on their source joints,
// and the unedited canonical motion transferred back reproduces the source.
TEST(Retarget, EveryManifestFile) {
  const auto rows = test::read_manifest();
  ASSERT_EQ(rows.size(), 139u);
  std::map<std::string, double> worst_joint_error, worst_roundtrip;
  for (const auto& row : rows) {
    SCOPED_TRACE(row.path);
    auto src = load(row);
    ASSERT_TRUE(src.ok()) << src.status().message();
    auto r = retarget_to_canonical(*src);
    ASSERT_TRUE(r.ok()) << r.status().message();
    const RigBinding& b = r->binding;
    EXPECT_EQ(b.map.name, row.rig);
    EXPECT_GE(b.body_height, 1.4);
    EXPECT_LE(b.body_height, 2.1);

    const Motion& c = r->motion;
    ASSERT_EQ(c.frame_count(), src->frame_count());
    double lowest = 1e300, max_err = 0;
    WorldPose cp, sp;
    const int stride = std::max(1, c.frame_count() / 400);
    // The converter's rest-pose lead-in is not part of the performance (see count_lead_in_frames).
    for (int f = 0; f < c.frame_count(); ++f) {
      compute_world_pose(c, f, &cp);
      if (f >= b.lead_in_frames) {
        for (int j : {kLeftAnkle, kRightAnkle, kLeftFoot, kRightFoot}) lowest = std::min(lowest, cp.positions[j].y());
      }
      if (f % stride != 0) continue;
      compute_world_pose(*src, f, &sp);
      for (int j = 0; j < kJointCount; ++j) {
        const int s = b.map.source_joint[static_cast<size_t>(j)];
        if (s < 0) continue;
        const Vec3 expect = source_position_in_canonical_world(b, sp.positions[static_cast<size_t>(s)]);
        max_err = std::max(max_err, (cp.positions[static_cast<size_t>(j)] - expect).norm());
      }
    }
    EXPECT_LT(max_err, 0.02);
    EXPECT_GT(lowest, -0.05);
    EXPECT_LT(lowest, 0.05);
    worst_joint_error[row.rig] = std::max(worst_joint_error[row.rig], max_err);

    auto back = transfer_to_source(*src, b, c, c);
    ASSERT_TRUE(back.ok()) << back.status().message();
    double rt = 0;
    for (int f = 0; f < c.frame_count(); f += stride) {
      compute_world_pose(*src, f, &sp);
      compute_world_pose(*back, f, &cp);
      for (size_t s = 0; s < sp.positions.size(); ++s) rt = std::max(rt, (sp.positions[s] - cp.positions[s]).norm());
    }
    EXPECT_LT(rt, 0.001);
    worst_roundtrip[row.rig] = std::max(worst_roundtrip[row.rig], rt);
  }
  for (const auto& [rig, e] : worst_joint_error) {
    std::printf("rig %-7s worst mapped-joint error %.2f mm, worst canonical->source round trip %.4f mm\n", rig.c_str(),
                e * 1000, worst_roundtrip[rig] * 1000);
  }
}

}  // namespace
}  // namespace meo
