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

namespace meo {
namespace {

bool descends_from(const Skeleton& sk, int j, int ancestor) {
  for (int k = j; k >= 0; k = sk.parent(k)) {
    if (k == ancestor) return true;
  }
  return false;
}

// Bending the canonical left elbow moves the source's left forearm chain (hand, fingers) and
// nothing else, on every rig.
TEST(Retarget, EditedMotionMovesOnlyTheEditedChain) {
  const char* files[] = {"cmu-cc/002_01.bvh", "cmu-daz/martial/03.bvh", "cmu-mb/131_01.bvh",
                         "bandai-eval/dataset-1_bow_normal_001.bvh"};
  for (const char* file : files) {
    SCOPED_TRACE(file);
    auto src = read_bvh_file(test::mocap_file(file));
    ASSERT_TRUE(src.ok());
    auto r = retarget_to_canonical(*src);
    ASSERT_TRUE(r.ok());
    Motion edited = r->motion;
    const Quat bend(Eigen::AngleAxisd(0.6, Vec3::UnitY()));
    for (int f = 0; f < edited.frame_count(); ++f)
      edited.rotation(f, kLeftElbow) = edited.rotation(f, kLeftElbow) * bend;
    auto back = transfer_to_source(*src, r->binding, r->motion, edited);
    ASSERT_TRUE(back.ok()) << back.status().message();
    const int elbow_src = r->binding.map.source_joint[kLeftElbow];
    const int wrist_src = r->binding.map.source_joint[kLeftWrist];
    WorldPose a, b, ce;
    double unchanged = 0, wrist_moved = 1e9, wrist_vs_canon = 0;
    for (int f = 0; f < src->frame_count(); f += 10) {
      compute_world_pose(*src, f, &a);
      compute_world_pose(*back, f, &b);
      compute_world_pose(edited, f, &ce);
      for (int s = 0; s < src->joint_count(); ++s) {
        if (!descends_from(src->skeleton(), s, elbow_src))
          unchanged = std::max(unchanged, (a.positions[s] - b.positions[s]).norm());
      }
      wrist_moved = std::min(wrist_moved, (a.positions[wrist_src] - b.positions[wrist_src]).norm());
      wrist_vs_canon = std::max(
          wrist_vs_canon,
          (source_position_in_canonical_world(r->binding, b.positions[wrist_src]) - ce.positions[kLeftWrist]).norm());
    }
    EXPECT_LT(unchanged, 1e-6);
    EXPECT_GT(wrist_moved, 0.05);
    // The source's hand lands where the edited canonical hand is.
    EXPECT_LT(wrist_vs_canon, 0.02);
  }
}

TEST(Retarget, BandaiRestIsNotATPoseButCanonicalRestIs) {
  auto src = read_bvh_file(test::mocap_file("bandai-eval/dataset-1_bow_normal_001.bvh"));
  ASSERT_TRUE(src.ok());
  auto r = retarget_to_canonical(*src);
  ASSERT_TRUE(r.ok());
  EXPECT_FALSE(r->binding.reference_is_rest);
  const WorldPose rest = rest_pose(r->binding.canonical_skeleton);
  const Vec3 arm = (rest.positions[kLeftWrist] - rest.positions[kLeftShoulder]).normalized();
  const Vec3 leg = (rest.positions[kLeftAnkle] - rest.positions[kLeftHip]).normalized();
  EXPECT_GT(arm.x(), 0.95);   // left arm out along +X
  EXPECT_LT(leg.y(), -0.95);  // legs straight down
  EXPECT_GT(rest.positions[kHead].y(), rest.positions[kPelvis].y() + 0.4);
}

}  // namespace
}  // namespace meo

#include "meo/core/bvh/bvh_writer.hpp"

namespace meo {
namespace {

// The canonical body is stored in SMPL order, not depth-first; writing it as BVH and reading it
// back must still give the same poses (frame values follow the written hierarchy).
TEST(Retarget, CanonicalBodyWritesAndReadsBack) {
  auto src = read_bvh_file(test::mocap_file("cmu-daz/martial/03.bvh"));
  ASSERT_TRUE(src.ok());
  auto r = retarget_to_canonical(*src);
  ASSERT_TRUE(r.ok());
  BvhReadOptions o;
  o.unit_scale = r->motion.source_unit_scale();
  auto back = read_bvh_string(write_bvh_string(r->motion), o, "canonical.bvh");
  ASSERT_TRUE(back.ok()) << back.status().message();
  WorldPose a, b;
  double err = 0;
  for (int f = 0; f < r->motion.frame_count(); f += 25) {
    compute_world_pose(r->motion, f, &a);
    compute_world_pose(*back, f, &b);
    for (int j = 0; j < kJointCount; ++j) {
      const int k = back->skeleton().find(kNames[static_cast<size_t>(j)]);
      ASSERT_GE(k, 0);
      err = std::max(err, (a.positions[static_cast<size_t>(j)] - b.positions[static_cast<size_t>(k)]).norm());
    }
  }
  EXPECT_LT(err, 1e-4);
}

// A canonical motion is recognised by its skeleton alone: the retargeted body's 22 joints in their
// own (SMPL) order. A source rig is not, nor are the same names in another order (a canonical body
// written as BVH reads back depth-first).
TEST(Retarget, ACanonicalSkeletonIsRecognisedByItsJointsAlone) {
  for (const char* file : {"cmu-cc/002_01.bvh", "cmu-daz/martial/03.bvh"}) {
    SCOPED_TRACE(file);
    auto src = read_bvh_file(test::mocap_file(file));
    ASSERT_TRUE(src.ok());
    EXPECT_FALSE(canonical::is_canonical_skeleton(src->skeleton()));
    auto r = retarget_to_canonical(*src);
    ASSERT_TRUE(r.ok());
    EXPECT_TRUE(canonical::is_canonical_skeleton(r->motion.skeleton()));
    auto back = read_bvh_string(write_bvh_string(r->motion));
    ASSERT_TRUE(back.ok()) << back.status().message();
    ASSERT_EQ(back->joint_count(), kJointCount);
    bool reordered = false;
    for (int j = 0; j < kJointCount; ++j) {
      reordered = reordered || back->skeleton().joint(j).name != kNames[static_cast<size_t>(j)];
    }
    ASSERT_TRUE(reordered) << "the BVH kept SMPL order; this case needs another reordering";
    EXPECT_FALSE(canonical::is_canonical_skeleton(back->skeleton()));
  }
}

}  // namespace
}  // namespace meo
