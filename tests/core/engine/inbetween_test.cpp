// In-betweening on real clips (meo/core/engine/inbetween.hpp): frames outside the gap and at the
// keys are bit-identical on the canonical body and on every source rig; the inside is regenerated;
// bad gaps are clear errors.
#include "meo/core/engine/inbetween.hpp"

#include <gtest/gtest.h>

#include "clips.hpp"
#include "manifest.hpp"
#include "meo/core/bvh/bvh_reader.hpp"
#include "meo/core/engine/spline_infiller.hpp"
#include "meo/core/math/rotation.hpp"
#include "meo/core/metrics/masked_gap.hpp"

namespace meo {
namespace {

bool same_frame(const Motion& a, const Motion& b, int f) {
  for (int j = 0; j < a.joint_count(); ++j) {
    const Quat &p = a.rotation(f, j), &q = b.rotation(f, j);
    if (p.w() != q.w() || p.x() != q.x() || p.y() != q.y() || p.z() != q.z()) return false;
    if (a.skeleton().joint(j).has_translation() && a.translation(f, j) != b.translation(f, j)) return false;
  }
  return true;
}

TEST(Inbetween, ResolvesSecondsAndRejectsBadGaps) {
  auto g = resolve_gap(60, 300, 1.0, 2.0, {1.5, 1.5, 1.25});
  ASSERT_TRUE(g.ok()) << g.status().message();
  EXPECT_EQ(g->from, 60);
  EXPECT_EQ(g->to, 120);
  EXPECT_EQ(g->keys, (std::vector<int>{75, 90}));
  auto expect_error = [](Expected<GapFrames> r, const std::string& part) {
    ASSERT_FALSE(r.ok());
    EXPECT_EQ(r.status().code(), StatusCode::kInvalidArgument);
    EXPECT_NE(r.status().message().find(part), std::string::npos) << r.status().message();
  };
  expect_error(resolve_gap(60, 300, 2.0, 1.0, {}), "--from (2 s) must be before --to (1 s)");
  expect_error(resolve_gap(60, 300, 1.0, 1.0, {}), "must be before");
  expect_error(resolve_gap(60, 300, -0.5, 1.0, {}), "--from -0.5 s is outside the clip");
  expect_error(resolve_gap(60, 300, 1.0, 9.0, {}),
               "--to 9 s is past the clip's end; the clip runs from 0 to 4.98333 s");
  expect_error(resolve_gap(60, 300, 1.0, 1.02, {}), "no frame lies strictly between");
  expect_error(resolve_gap(60, 300, 1.0, 2.0, {2.0}), "--key 2 s is outside the gap");
  expect_error(resolve_gap(60, 300, 1.0, 2.0, {0.5}), "frames 61 to 119");
  expect_error(resolve_gap(60, 300, std::nan(""), 2.0, {}), "--from must be a finite number");
}

TEST(Inbetween, CanonicalKeepsOutsideAndKeysExactly) {
  const auto clip = test::kick_clip();
  const Motion& m = clip.canonical;
  auto g = resolve_gap(m.fps(), m.frame_count(), 1.0, 2.5, {1.6, 2.0});
  ASSERT_TRUE(g.ok()) << g.status().message();
  SplineInfiller spline;
  auto out = inbetween_canonical(m, *g, spline);
  ASSERT_TRUE(out.ok()) << out.status().message();
  int changed = 0;
  for (int f = 0; f < m.frame_count(); ++f) {
    const bool key = f == g->keys[0] || f == g->keys[1];
    if (f <= g->from || f >= g->to || key) {
      EXPECT_TRUE(same_frame(m, *out, f)) << "frame " << f;
    } else {
      changed += same_frame(m, *out, f) ? 0 : 1;
    }
  }
  EXPECT_EQ(changed, g->to - g->from - 1 - 2);  // every regenerated frame differs from the old motion
  // The straight line of the gap's ends is far from the kick; the keys bring it closer.
  const Window inside{g->from + 1, g->to - 1};
  GapFrames no_keys{g->from, g->to, {}};
  auto bare = inbetween_canonical(m, no_keys, spline);
  ASSERT_TRUE(bare.ok());
  EXPECT_LT(gap_joint_error(m, *out, inside), 0.8 * gap_joint_error(m, *bare, inside));
}

// Each rig in the data: the result is on the clip's own skeleton, frames outside the gap and at the
// key are bit-identical to the file's, and the regenerated frames are the canonical infill's.
TEST(Inbetween, SourceRigsKeepOutsideAndKeysExactly) {
  SplineInfiller spline;
  int leaves = 0;
  for (const std::string rel : {"cmu-daz/martial/03.bvh", "cmu-cc/002_01.bvh", "cmu-mb/01_01.bvh",
                                "bandai-eval/dataset-1_bow_normal_001.bvh"}) {
    SCOPED_TRACE(rel);
    auto src = read_bvh_file(test::mocap_file(rel));
    ASSERT_TRUE(src.ok()) << src.status().message();
    auto r = retarget_to_canonical(*src);
    ASSERT_TRUE(r.ok()) << r.status().message();
    const double mid = src->duration() / 2;
    auto g = resolve_gap(src->fps(), src->frame_count(), mid - 0.75, mid + 0.75, {mid});
    ASSERT_TRUE(g.ok()) << g.status().message();
    Motion canon_out;
    auto out = inbetween_source(*src, r->motion, r->binding, *g, spline, &canon_out);
    ASSERT_TRUE(out.ok()) << out.status().message();
    ASSERT_EQ(out->joint_count(), src->joint_count());
    ASSERT_EQ(out->frame_count(), src->frame_count());
    int changed = 0;
    for (int f = 0; f < src->frame_count(); ++f) {
      if (f <= g->from || f >= g->to || f == g->keys[0]) {
        ASSERT_TRUE(same_frame(*src, *out, f)) << "frame " << f;
      } else {
        changed += same_frame(*src, *out, f) ? 0 : 1;
      }
    }
    EXPECT_GT(changed, (g->to - g->from - 2) / 2);
    // Joints the rig map leaves out and that drive no mapped joint (fingers, end bones) are slerped
    // between the gap's end and the key, not left with the old motion.
    const Skeleton& sk = src->skeleton();
    std::vector<char> mapped_below(static_cast<size_t>(sk.joint_count()), 0);
    for (int s : r->binding.map.source_joint)
      if (s >= 0) mapped_below[static_cast<size_t>(s)] = 1;
    for (int s = sk.joint_count() - 1; s > 0; --s)
      if (mapped_below[static_cast<size_t>(s)]) mapped_below[static_cast<size_t>(sk.parent(s))] = 1;
    const int a = g->from, b = g->keys[0], f = (a + b) / 2;
    const double t = static_cast<double>(f - a) / (b - a);
    for (int s = 0; s < sk.joint_count(); ++s) {
      if (mapped_below[static_cast<size_t>(s)] || sk.joint(s).end_site) continue;
      ++leaves;
      EXPECT_LT(out->rotation(f, s).angularDistance(slerp(src->rotation(a, s), src->rotation(b, s), t)), 1e-9)
          << sk.joint(s).name;
    }

    // The source-rig result retargets back to the canonical infill (within 2 cm per joint).
    auto back = retarget_to_canonical(*out);
    ASSERT_TRUE(back.ok());
    EXPECT_LT(gap_joint_error(canon_out, back->motion, Window{g->from + 1, g->to - 1}), 0.02);
  }
  EXPECT_GT(leaves, 10);  // the cc rig's fingers, at least
}

}  // namespace
}  // namespace meo
