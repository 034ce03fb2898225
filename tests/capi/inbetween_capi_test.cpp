// meo_motion_inbetween (include/meo/meo_inbetween.h): frames outside the gap and at the keys are
// bit-identical on the clip's own rig and on the canonical body, the inside is regenerated, bad
// gaps and options are clear errors, and "auto" is the spline.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "manifest.hpp"
#include "meo/meo.h"

namespace {

struct Frames {
  std::vector<double> rot, root;
  int joints = 0, frames = 0;
};

Frames read(const meo_motion* m) {
  Frames f;
  f.joints = meo_motion_joint_count(m);
  f.frames = meo_motion_frame_count(m);
  f.rot.resize(static_cast<size_t>(f.joints) * f.frames * 4);
  f.root.resize(static_cast<size_t>(f.frames) * 3);
  EXPECT_EQ(meo_motion_local_rotations(f.rot.data(), f.rot.size(), m, 0, f.frames, nullptr), MEO_OK);
  EXPECT_EQ(meo_motion_root_translations(f.root.data(), f.root.size(), m, 0, f.frames), MEO_OK);
  return f;
}

bool same(const Frames& a, const Frames& b, int f) {
  const size_t r = static_cast<size_t>(a.joints) * 4;
  for (size_t i = 0; i < r; ++i)
    if (a.rot[f * r + i] != b.rot[f * r + i]) return false;
  for (size_t i = 0; i < 3; ++i)
    if (a.root[f * 3 + i] != b.root[f * 3 + i]) return false;
  return true;
}

// The clip, then its inbetween with `opts`; checks frames outside (from, to) and the keys.
void check_gap(const meo_motion* clip, const meo_inbetween_options& o) {
  meo_motion* out = nullptr;
  ASSERT_EQ(meo_motion_inbetween(&out, clip, &o), MEO_OK) << meo_last_error_message();
  const Frames a = read(clip), b = read(out);
  ASSERT_EQ(a.joints, b.joints);
  ASSERT_EQ(a.frames, b.frames);
  const double fps = meo_motion_fps(clip);
  const int from = static_cast<int>(o.from_seconds * fps + 0.5), to = static_cast<int>(o.to_seconds * fps + 0.5);
  std::vector<int> keys;
  for (size_t k = 0; k < o.key_count; ++k) keys.push_back(static_cast<int>(o.keys[k] * fps + 0.5));
  int changed = 0;
  for (int f = 0; f < a.frames; ++f) {
    bool key = false;
    for (int k : keys) key = key || k == f;
    if (f <= from || f >= to || key) {
      ASSERT_TRUE(same(a, b, f)) << "frame " << f;
    } else {
      changed += same(a, b, f) ? 0 : 1;
    }
  }
  EXPECT_GT(changed, (to - from - 1 - static_cast<int>(keys.size())) / 2);
  meo_motion_free(out);
}

TEST(InbetweenCApi, KeepsOutsideAndKeysOnTheSourceRigAndCanonical) {
  meo_motion* clip = nullptr;
  ASSERT_EQ(meo_motion_load(&clip, meo::test::mocap_file("cmu-daz/martial/03.bvh").c_str(), nullptr), MEO_OK)
      << meo_last_error_message();
  meo_inbetween_options o;
  ASSERT_EQ(meo_inbetween_options_init(&o, MEO_INBETWEEN_OPTIONS_VERSION), MEO_OK);
  const double keys[] = {14.5, 15.0};
  o.from_seconds = 14.0;
  o.to_seconds = 16.0;
  o.keys = keys;
  o.key_count = 2;
  o.infiller = "spline";
  check_gap(clip, o);
  o.infiller = nullptr;  // "auto": the spline
  check_gap(clip, o);
  meo_motion* canonical = nullptr;
  ASSERT_EQ(meo_motion_retarget(&canonical, clip, nullptr), MEO_OK);
  o.key_count = 0;
  check_gap(canonical, o);
  meo_motion_free(canonical);
  meo_motion_free(clip);
}

TEST(InbetweenCApi, ClearErrors) {
  meo_motion* clip = nullptr;
  ASSERT_EQ(meo_motion_load(&clip, meo::test::mocap_file("cmu-cc/002_01.bvh").c_str(), nullptr), MEO_OK);
  meo_inbetween_options o = MEO_INBETWEEN_OPTIONS_INIT;
  meo_motion* out = reinterpret_cast<meo_motion*>(&o);  // must be reset to NULL on failure
  auto expect = [&](meo_status want, const std::string& part) {
    EXPECT_EQ(meo_motion_inbetween(&out, clip, &o), want);
    EXPECT_EQ(out, nullptr);
    EXPECT_NE(std::string(meo_last_error_message()).find(part), std::string::npos) << meo_last_error_message();
  };
  o.from_seconds = 2.0;
  o.to_seconds = 1.0;
  expect(MEO_ERROR_INVALID_ARGUMENT, "--from (2 s) must be before --to (1 s)");
  o.from_seconds = 1.0;
  o.to_seconds = 30.0;
  expect(MEO_ERROR_INVALID_ARGUMENT, "past the clip's end");
  o.to_seconds = 2.0;
  const double outside[] = {2.5};
  o.keys = outside;
  o.key_count = 1;
  expect(MEO_ERROR_INVALID_ARGUMENT, "--key 2.5 s is outside the gap");
  o.key_count = 1000000;
  expect(MEO_ERROR_INVALID_ARGUMENT, "key_count 1000000 is more than the clip's 171 frames");
  o.key_count = 1;
  o.keys = nullptr;
  expect(MEO_ERROR_INVALID_ARGUMENT, "opts->keys");
  o.key_count = 0;
  o.infiller = "splines";
  expect(MEO_ERROR_INVALID_ARGUMENT, "auto, diffusion or spline");
  o.infiller = "spline";
  o.version = 99;
  expect(MEO_ERROR_UNSUPPORTED, "options version 99");
  EXPECT_EQ(meo_motion_inbetween(&out, clip, nullptr), MEO_ERROR_INVALID_ARGUMENT);
  EXPECT_EQ(meo_inbetween_options_init(&o, 7), MEO_ERROR_UNSUPPORTED);
  meo_motion_free(clip);
}

}  // namespace
