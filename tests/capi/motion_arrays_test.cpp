// The in-memory motions of the C ABI (include/meo/meo_motion.h, docs/C_API.md): motions from
// arrays and arrays back, BVH from and to memory, and every kind of bad input the contract names
// (each with its status and a message that names the argument).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <fstream>
#include <limits>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "manifest.hpp"
#include "meo/meo.h"

namespace {

struct MotionFree {
  void operator()(meo_motion* m) const { meo_motion_free(m); }
};
using MotionPtr = std::unique_ptr<meo_motion, MotionFree>;

struct StringFree {
  void operator()(char* s) const { meo_string_free(s); }
};
using StringPtr = std::unique_ptr<char, StringFree>;

const double kNaN = std::numeric_limits<double>::quiet_NaN();
const double kInf = std::numeric_limits<double>::infinity();

std::string last_error() { return meo_last_error_message(); }

bool mentions(const std::string& text, const std::string& word) { return text.find(word) != std::string::npos; }

// A small rig: hips (root) -> spine -> head -> head_End (a leaf named as a BVH End Site), and
// spine -> arm (a leaf that rotates, so it keeps channels). Offsets in centimetres.
struct Rig {
  std::vector<std::string> name_storage = {"hips", "spine", "head", "head_End", "arm"};
  std::vector<const char*> names;
  std::vector<int32_t> parents = {-1, 0, 1, 2, 1};
  std::vector<double> offsets = {0, 0, 0, 0, 10, 0, 0, 20.5, 1, 0, 8, 0, 15, 18, -2};
  int frames = 3;
  std::vector<double> rotations;     // frames x joints x 4
  std::vector<double> translations;  // frames x 3
  meo_skeleton_desc desc = MEO_SKELETON_DESC_INIT;

  Rig() {
    for (const auto& n : name_storage) names.push_back(n.c_str());
    for (int f = 0; f < frames; ++f) {
      for (int j = 0; j < joint_count(); ++j) {
        if (j == 3) {  // the End Site does not rotate
          rotations.insert(rotations.end(), {0, 0, 0, 1});
          continue;
        }
        const double a = 0.1 * (f + 1) + 0.2 * j;
        // Slightly off unit length (1 + 2e-4): meo normalises it.
        const double s = 1.0002;
        rotations.insert(rotations.end(),
                         {s * std::sin(a) * 0.6, s * std::sin(a) * 0.48, s * std::sin(a) * 0.64, s * std::cos(a)});
      }
      translations.insert(translations.end(), {1.5 * f, 95.0 + f, -3.25 * f});
    }
    sync();
  }
  int joint_count() const { return static_cast<int>(names.size()); }
  void sync() {
    desc.joint_count = joint_count();
    desc.names = names.data();
    desc.parents = parents.data();
    desc.rest_offsets = offsets.data();
    desc.unit_scale = 0.01;
  }
  meo_status create(meo_motion** out, double fps = 30) const {
    return meo_motion_create(out, &desc, fps, frames, rotations.data(), rotations.size(), translations.data(),
                             translations.size());
  }
};

std::string read_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// ---- positive ------------------------------------------------------------------------------

TEST(MotionArrays, CreateReadsBackBitExactAfterNormalisation) {
  Rig rig;
  meo_motion* raw = nullptr;
  ASSERT_EQ(rig.create(&raw, 60), MEO_OK) << last_error();
  MotionPtr m(raw);
  const int J = rig.joint_count();
  EXPECT_EQ(meo_motion_joint_count(m.get()), J);
  EXPECT_EQ(meo_motion_frame_count(m.get()), rig.frames);
  EXPECT_EQ(meo_motion_fps(m.get()), 60.0);
  EXPECT_EQ(meo_motion_unit_scale(m.get()), 0.01);
  for (int j = 0; j < J; ++j) EXPECT_STREQ(meo_motion_joint_name(m.get(), j), rig.names[static_cast<size_t>(j)]);

  std::vector<int32_t> parents(static_cast<size_t>(J));
  ASSERT_EQ(meo_motion_parents(parents.data(), parents.size(), m.get()), MEO_OK);
  EXPECT_EQ(parents, rig.parents);

  // Lengths come back in metres: the centimetre values times 0.01, exactly as meo multiplies.
  std::vector<double> offsets(static_cast<size_t>(J) * 3);
  ASSERT_EQ(meo_motion_rest_offsets(offsets.data(), offsets.size(), m.get()), MEO_OK);
  for (size_t i = 0; i < offsets.size(); ++i) EXPECT_EQ(offsets[i], rig.offsets[i] * 0.01) << i;
  std::vector<double> root(static_cast<size_t>(rig.frames) * 3);
  ASSERT_EQ(meo_motion_root_translations(root.data(), root.size(), m.get(), 0, rig.frames), MEO_OK);
  for (size_t i = 0; i < root.size(); ++i) EXPECT_EQ(root[i], rig.translations[i] * 0.01) << i;

  std::vector<double> rot(rig.rotations.size());
  ASSERT_EQ(meo_motion_local_rotations(rot.data(), rot.size(), m.get(), 0, rig.frames, nullptr), MEO_OK);
  for (size_t q = 0; q < rot.size(); q += 4) {
    const double* in = &rig.rotations[q];
    const double n2 = in[0] * in[0] + in[1] * in[1] + in[2] * in[2] + in[3] * in[3];
    const double n = std::sqrt(n2);
    for (int c = 0; c < 4; ++c) EXPECT_EQ(rot[q + static_cast<size_t>(c)], n2 == 1.0 ? in[c] : in[c] / n) << q;
  }
  // A window of frames, into a buffer larger than needed.
  std::vector<double> one(static_cast<size_t>(J) * 4 + 7, -9.0);
  ASSERT_EQ(meo_motion_local_rotations(one.data(), one.size(), m.get(), 2, 1, nullptr), MEO_OK);
  for (int i = 0; i < J * 4; ++i) EXPECT_EQ(one[static_cast<size_t>(i)], rot[static_cast<size_t>(2 * J * 4 + i)]);
  EXPECT_EQ(one.back(), -9.0);

  // The input arrays were copied: changing them now changes nothing.
  rig.rotations.assign(rig.rotations.size(), kNaN);
  rig.name_storage[0] = "changed";
  std::vector<double> again(rot.size());
  ASSERT_EQ(meo_motion_local_rotations(again.data(), again.size(), m.get(), 0, rig.frames, nullptr), MEO_OK);
  EXPECT_EQ(again, rot);
  EXPECT_STREQ(meo_motion_joint_name(m.get(), 0), "hips");
}

TEST(MotionArrays, UnitScaleZeroMeansMetres) {
  Rig rig;
  rig.desc.unit_scale = 0;
  meo_motion* raw = nullptr;
  ASSERT_EQ(rig.create(&raw), MEO_OK) << last_error();
  MotionPtr m(raw);
  EXPECT_EQ(meo_motion_unit_scale(m.get()), 1.0);
  std::vector<double> offsets(15);
  ASSERT_EQ(meo_motion_rest_offsets(offsets.data(), offsets.size(), m.get()), MEO_OK);
  EXPECT_EQ(offsets, rig.offsets);
}

TEST(MotionArrays, RestRotationsComposeAndFactorOut) {
  Rig rig;
  const int J = rig.joint_count();
  std::vector<double> rest;
  for (int j = 0; j < J; ++j) {
    const double h = 0.35 * (j + 1);  // about an oblique axis
    rest.insert(rest.end(), {std::sin(h) * 0.8, 0.0, std::sin(h) * 0.6, std::cos(h)});
  }
  rest[3 * 4 + 0] = 0;  // the End Site's rest is the identity, so it stays an End Site
  rest[3 * 4 + 2] = 0;
  rest[3 * 4 + 3] = 1;
  rig.desc.rest_rotations = rest.data();
  meo_motion* raw = nullptr;
  ASSERT_EQ(rig.create(&raw), MEO_OK) << last_error();
  MotionPtr m(raw);

  std::vector<double> host(rig.rotations.size()), meo_local(rig.rotations.size());
  ASSERT_EQ(meo_motion_local_rotations(host.data(), host.size(), m.get(), 0, rig.frames, rest.data()), MEO_OK);
  ASSERT_EQ(meo_motion_local_rotations(meo_local.data(), meo_local.size(), m.get(), 0, rig.frames, nullptr), MEO_OK);
  double max_host = 0, max_composed = 0;
  for (int f = 0; f < rig.frames; ++f) {
    for (int j = 0; j < J; ++j) {
      const size_t q = (static_cast<size_t>(f) * J + j) * 4;
      const double* h = &rig.rotations[q];
      const double n = std::sqrt(h[0] * h[0] + h[1] * h[1] + h[2] * h[2] + h[3] * h[3]);
      const double hx = h[0] / n, hy = h[1] / n, hz = h[2] / n, hw = h[3] / n;
      for (int c = 0; c < 4; ++c) max_host = std::max(max_host, std::abs(host[q + c] - h[c] / n));
      // rest * host (Hamilton product, (x, y, z, w))
      const double* r = &rest[static_cast<size_t>(j) * 4];
      const double cx = r[3] * hx + r[0] * hw + r[1] * hz - r[2] * hy;
      const double cy = r[3] * hy - r[0] * hz + r[1] * hw + r[2] * hx;
      const double cz = r[3] * hz + r[0] * hy - r[1] * hx + r[2] * hw;
      const double cw = r[3] * hw - r[0] * hx - r[1] * hy - r[2] * hz;
      const double c4[4] = {cx, cy, cz, cw};
      for (int c = 0; c < 4; ++c) max_composed = std::max(max_composed, std::abs(meo_local[q + c] - c4[c]));
    }
  }
  EXPECT_LT(max_host, 1e-12);
  EXPECT_LT(max_composed, 1e-12);
  // The composition is real: without the rest rotations the values differ from the host's.
  EXPECT_GT(std::abs(meo_local[4] - host[4]) + std::abs(meo_local[6] - host[6]), 1e-3);
}

TEST(MotionArrays, SaveMemoryLoadMemoryRoundTripsExactly) {
  Rig rig;
  meo_motion* raw = nullptr;
  ASSERT_EQ(rig.create(&raw), MEO_OK) << last_error();
  MotionPtr m(raw);
  char* text_raw = nullptr;
  size_t size = 0;
  ASSERT_EQ(meo_motion_save_memory(&text_raw, &size, m.get()), MEO_OK) << last_error();
  StringPtr text(text_raw);
  ASSERT_EQ(std::strlen(text.get()), size);
  const std::string bvh(text.get(), size);
  // Lengths in the source unit (centimetres); the leaf named "<parent>_End" that does not rotate
  // is an End Site, the rotating leaf keeps its channels; ZXY rotation channels.
  EXPECT_TRUE(mentions(bvh, "ROOT hips")) << bvh;
  EXPECT_TRUE(mentions(bvh, "CHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation")) << bvh;
  EXPECT_TRUE(mentions(bvh, "OFFSET 0 20.5 1")) << bvh;
  EXPECT_TRUE(mentions(bvh, "End Site")) << bvh;
  EXPECT_TRUE(mentions(bvh, "JOINT arm")) << bvh;
  EXPECT_FALSE(mentions(bvh, "JOINT head_End")) << bvh;

  // BVH text names no unit: loading it detects one from the skeleton's size, which for this small
  // rig is not centimetres. The caller passes the unit back to get the same motion.
  meo_motion* detected_raw = nullptr;
  ASSERT_EQ(meo_motion_load_memory(&detected_raw, text.get(), size, "round trip", nullptr), MEO_OK) << last_error();
  MotionPtr detected(detected_raw);
  EXPECT_NE(meo_motion_unit_scale(detected.get()), 0.01);
  meo_motion_load_options opts = MEO_MOTION_LOAD_OPTIONS_INIT;
  opts.unit_scale = meo_motion_unit_scale(m.get());
  meo_motion* back_raw = nullptr;
  ASSERT_EQ(meo_motion_load_memory(&back_raw, text.get(), size, "round trip", &opts), MEO_OK) << last_error();
  MotionPtr back(back_raw);
  const int J = rig.joint_count();
  ASSERT_EQ(meo_motion_joint_count(back.get()), J);
  EXPECT_EQ(meo_motion_frame_count(back.get()), rig.frames);
  EXPECT_EQ(meo_motion_fps(back.get()), 30.0);
  EXPECT_EQ(meo_motion_unit_scale(back.get()), 0.01);
  for (int j = 0; j < J; ++j) {
    EXPECT_STREQ(meo_motion_joint_name(back.get(), j), rig.names[static_cast<size_t>(j)]);
    EXPECT_EQ(meo_motion_joint_parent(back.get(), j), rig.parents[static_cast<size_t>(j)]);
  }
  std::vector<double> a(rig.rotations.size()), b(rig.rotations.size());
  ASSERT_EQ(meo_motion_local_rotations(a.data(), a.size(), m.get(), 0, rig.frames, nullptr), MEO_OK);
  ASSERT_EQ(meo_motion_local_rotations(b.data(), b.size(), back.get(), 0, rig.frames, nullptr), MEO_OK);
  double max_rot = 0;
  for (size_t q = 0; q < a.size(); q += 4) {
    const double dot = a[q] * b[q] + a[q + 1] * b[q + 1] + a[q + 2] * b[q + 2] + a[q + 3] * b[q + 3];
    const double sign = dot < 0 ? -1.0 : 1.0;  // q and -q are the same rotation
    for (int c = 0; c < 4; ++c) max_rot = std::max(max_rot, std::abs(a[q + c] - sign * b[q + c]));
  }
  EXPECT_LT(max_rot, 1e-7);  // the BVH text holds degrees to 6 decimals
  std::vector<double> ta(9), tb(9), oa(15), ob(15);
  ASSERT_EQ(meo_motion_root_translations(ta.data(), 9, m.get(), 0, 3), MEO_OK);
  ASSERT_EQ(meo_motion_root_translations(tb.data(), 9, back.get(), 0, 3), MEO_OK);
  ASSERT_EQ(meo_motion_rest_offsets(oa.data(), 15, m.get()), MEO_OK);
  ASSERT_EQ(meo_motion_rest_offsets(ob.data(), 15, back.get()), MEO_OK);
  for (size_t i = 0; i < 9; ++i) EXPECT_NEAR(ta[i], tb[i], 1e-12);
  for (size_t i = 0; i < 15; ++i) EXPECT_NEAR(oa[i], ob[i], 1e-12);

  // And once more: the reloaded motion saves to the same text.
  char* text2_raw = nullptr;
  ASSERT_EQ(meo_motion_save_memory(&text2_raw, nullptr, back.get()), MEO_OK);
  StringPtr text2(text2_raw);
  EXPECT_EQ(bvh, std::string(text2.get()));
}

// Text of `m` saved to memory, loaded back in its own unit.
MotionPtr save_and_reload(const meo_motion* m, std::string* text) {
  char* raw = nullptr;
  size_t size = 0;
  if (meo_motion_save_memory(&raw, &size, m) != MEO_OK) return nullptr;
  StringPtr owned(raw);
  *text = std::string(raw, size);
  meo_motion_load_options opts = MEO_MOTION_LOAD_OPTIONS_INIT;
  opts.unit_scale = meo_motion_unit_scale(m);
  meo_motion* back = nullptr;
  if (meo_motion_load_memory(&back, raw, size, "reload", &opts) != MEO_OK) return nullptr;
  return MotionPtr(back);
}

TEST(MotionArrays, AnEndSiteNameThatRotatesStaysAJoint) {
  Rig rig;
  rig.rotations[(1 * 5 + 3) * 4 + 0] = 0.1;  // head_End turns in frame 1
  rig.rotations[(1 * 5 + 3) * 4 + 3] = std::sqrt(1 - 0.01);
  meo_motion* raw = nullptr;
  ASSERT_EQ(rig.create(&raw), MEO_OK) << last_error();
  MotionPtr m(raw);
  std::string text;
  MotionPtr back = save_and_reload(m.get(), &text);
  ASSERT_TRUE(back) << last_error();
  EXPECT_TRUE(mentions(text, "JOINT head_End")) << text;
  EXPECT_FALSE(mentions(text, "End Site")) << text;
  for (int j = 0; j < rig.joint_count(); ++j)
    EXPECT_STREQ(meo_motion_joint_name(back.get(), j), rig.names[static_cast<size_t>(j)]);
  std::vector<double> q(rig.rotations.size());
  ASSERT_EQ(meo_motion_local_rotations(q.data(), q.size(), back.get(), 0, rig.frames, nullptr), MEO_OK);
  EXPECT_NEAR(q[(1 * 5 + 3) * 4 + 0], 0.1, 1e-7);
}

TEST(MotionArrays, BreadthFirstOrderIsAcceptedAndReloadsDepthFirst) {
  Rig rig;
  // hips -> {spine, arm}, spine -> head, arm -> hand: breadth-first indices.
  rig.name_storage = {"hips", "spine", "arm", "head", "hand"};
  rig.names.clear();
  for (const auto& n : rig.name_storage) rig.names.push_back(n.c_str());
  rig.parents = {-1, 0, 0, 1, 2};
  rig.sync();
  meo_motion* raw = nullptr;
  ASSERT_EQ(rig.create(&raw), MEO_OK) << last_error();
  MotionPtr m(raw);
  std::string text;
  MotionPtr back = save_and_reload(m.get(), &text);
  ASSERT_TRUE(back) << last_error();
  const char* depth_first[] = {"hips", "spine", "head", "arm", "hand"};
  for (int j = 0; j < 5; ++j) EXPECT_STREQ(meo_motion_joint_name(back.get(), j), depth_first[j]);
  // Same pose: world positions agree joint by joint once the order is mapped.
  std::vector<double> a(3 * 5 * 3), b(a.size());
  ASSERT_EQ(meo_motion_joint_positions(a.data(), a.size(), m.get(), 0, 3), MEO_OK);
  ASSERT_EQ(meo_motion_joint_positions(b.data(), b.size(), back.get(), 0, 3), MEO_OK);
  const int map[] = {0, 1, 3, 2, 4};  // created index -> reloaded index
  for (int f = 0; f < 3; ++f) {
    for (int j = 0; j < 5; ++j) {
      for (int k = 0; k < 3; ++k) {
        EXPECT_NEAR(a[static_cast<size_t>((f * 5 + j) * 3 + k)], b[static_cast<size_t>((f * 5 + map[j]) * 3 + k)],
                    1e-8);
      }
    }
  }
}

TEST(MotionArrays, RealFileThroughMemoryMatchesTheFile) {
  const std::string path = meo::test::mocap_file("cmu-cc/007_01.bvh");
  const std::string text = read_text(path);
  ASSERT_FALSE(text.empty()) << path;
  meo_motion *from_file = nullptr, *from_memory = nullptr;
  ASSERT_EQ(meo_motion_load(&from_file, path.c_str(), nullptr), MEO_OK) << last_error();
  MotionPtr f(from_file);
  ASSERT_EQ(meo_motion_load_memory(&from_memory, text.data(), text.size(), "007_01", nullptr), MEO_OK) << last_error();
  MotionPtr m(from_memory);
  const int J = meo_motion_joint_count(f.get()), F = meo_motion_frame_count(f.get());
  ASSERT_EQ(meo_motion_joint_count(m.get()), J);
  ASSERT_EQ(meo_motion_frame_count(m.get()), F);
  EXPECT_EQ(meo_motion_unit_scale(m.get()), meo_motion_unit_scale(f.get()));
  std::vector<double> a(static_cast<size_t>(F) * J * 4), b(a.size());
  ASSERT_EQ(meo_motion_local_rotations(a.data(), a.size(), f.get(), 0, F, nullptr), MEO_OK);
  ASSERT_EQ(meo_motion_local_rotations(b.data(), b.size(), m.get(), 0, F, nullptr), MEO_OK);
  EXPECT_EQ(a, b);

  // Arrays read back from the file build a motion that saves to the file's hierarchy (names,
  // End Sites) and reloads with the same joints.
  std::vector<const char*> names;
  for (int j = 0; j < J; ++j) names.push_back(meo_motion_joint_name(f.get(), j));
  std::vector<int32_t> parents(static_cast<size_t>(J));
  std::vector<double> offsets(static_cast<size_t>(J) * 3), root(static_cast<size_t>(F) * 3);
  ASSERT_EQ(meo_motion_parents(parents.data(), parents.size(), f.get()), MEO_OK);
  ASSERT_EQ(meo_motion_rest_offsets(offsets.data(), offsets.size(), f.get()), MEO_OK);
  ASSERT_EQ(meo_motion_root_translations(root.data(), root.size(), f.get(), 0, F), MEO_OK);
  meo_skeleton_desc d = MEO_SKELETON_DESC_INIT;
  d.joint_count = J;
  d.names = names.data();
  d.parents = parents.data();
  d.rest_offsets = offsets.data();
  meo_motion* created_raw = nullptr;
  ASSERT_EQ(
      meo_motion_create(&created_raw, &d, meo_motion_fps(f.get()), F, a.data(), a.size(), root.data(), root.size()),
      MEO_OK)
      << last_error();
  MotionPtr created(created_raw);
  char* out_raw = nullptr;
  size_t size = 0;
  ASSERT_EQ(meo_motion_save_memory(&out_raw, &size, created.get()), MEO_OK);
  StringPtr out(out_raw);
  const std::string saved(out.get(), size);
  size_t file_end_sites = 0, saved_end_sites = 0;
  for (size_t p = text.find("End Site"); p != std::string::npos; p = text.find("End Site", p + 1)) ++file_end_sites;
  for (size_t p = saved.find("End Site"); p != std::string::npos; p = saved.find("End Site", p + 1)) ++saved_end_sites;
  EXPECT_GT(file_end_sites, 0u);
  EXPECT_EQ(saved_end_sites, file_end_sites);
  meo_motion* back_raw = nullptr;
  ASSERT_EQ(meo_motion_load_memory(&back_raw, out.get(), size, nullptr, nullptr), MEO_OK) << last_error();
  MotionPtr back(back_raw);
  ASSERT_EQ(meo_motion_joint_count(back.get()), J);
  for (int j = 0; j < J; ++j) {
    EXPECT_STREQ(meo_motion_joint_name(back.get(), j), names[static_cast<size_t>(j)]);
    EXPECT_EQ(meo_motion_joint_parent(back.get(), j), parents[static_cast<size_t>(j)]);
  }
}

// ---- bad input: meo_motion_create -----------------------------------------------------------

// Runs create, expects `status`, a NULL *out and a message naming each of `words`.
void expect_create_error(const Rig& rig, meo_status status, std::vector<std::string> words, double fps = 30) {
  meo_motion* m = reinterpret_cast<meo_motion*>(0x1);
  EXPECT_EQ(rig.create(&m, fps), status);
  EXPECT_EQ(m, nullptr);
  if (m != reinterpret_cast<meo_motion*>(0x1)) meo_motion_free(m);
  const std::string e = last_error();
  EXPECT_TRUE(mentions(e, "meo_motion_create")) << e;
  for (const auto& w : words) EXPECT_TRUE(mentions(e, w)) << "'" << w << "' not in: " << e;
}

TEST(MotionArraysBadInput, MismatchedArraySizes) {
  Rig rig;
  meo_motion* m = nullptr;
  EXPECT_EQ(meo_motion_create(&m, &rig.desc, 30, rig.frames, rig.rotations.data(), rig.rotations.size() - 4,
                              rig.translations.data(), rig.translations.size()),
            MEO_ERROR_INVALID_ARGUMENT);
  EXPECT_TRUE(mentions(last_error(), "local_rotations")) << last_error();
  EXPECT_TRUE(mentions(last_error(), "rotations_len")) << last_error();
  EXPECT_EQ(meo_motion_create(&m, &rig.desc, 30, rig.frames, rig.rotations.data(), rig.rotations.size(),
                              rig.translations.data(), rig.translations.size() + 3),
            MEO_ERROR_INVALID_ARGUMENT);
  EXPECT_TRUE(mentions(last_error(), "root_translations")) << last_error();
  EXPECT_TRUE(mentions(last_error(), "translations_len")) << last_error();
  // frame_count that does not match the arrays
  EXPECT_EQ(meo_motion_create(&m, &rig.desc, 30, rig.frames + 1, rig.rotations.data(), rig.rotations.size(),
                              rig.translations.data(), rig.translations.size()),
            MEO_ERROR_INVALID_ARGUMENT);
  EXPECT_TRUE(mentions(last_error(), "local_rotations")) << last_error();
  // joint_count that does not match the arrays
  Rig fewer;
  fewer.desc.joint_count = 4;
  expect_create_error(fewer, MEO_ERROR_INVALID_ARGUMENT, {"local_rotations", "rotations_len"});
  EXPECT_EQ(m, nullptr);
}

TEST(MotionArraysBadInput, NaNAndNonUnitQuaternions) {
  Rig nan;
  nan.rotations[(1 * 5 + 2) * 4 + 1] = kNaN;  // frame 1, joint 2
  expect_create_error(nan, MEO_ERROR_INVALID_ARGUMENT, {"local_rotations", "frame 1", "joint 2", "head", "not finite"});
  Rig inf;
  inf.rotations[(2 * 5 + 0) * 4 + 3] = kInf;
  expect_create_error(inf, MEO_ERROR_INVALID_ARGUMENT, {"local_rotations", "frame 2", "joint 0"});
  Rig twice;
  for (int c = 0; c < 4; ++c) twice.rotations[(0 * 5 + 4) * 4 + c] *= 2.0;  // length 2
  expect_create_error(twice, MEO_ERROR_INVALID_ARGUMENT, {"local_rotations", "frame 0", "joint 4", "arm", "length 2"});
  Rig zero;
  for (int c = 0; c < 4; ++c) zero.rotations[(2 * 5 + 1) * 4 + c] = 0.0;
  expect_create_error(zero, MEO_ERROR_INVALID_ARGUMENT, {"local_rotations", "frame 2", "joint 1", "length 0"});
  Rig bad_rest;
  std::vector<double> rest(20, 0.0);
  for (int j = 0; j < 5; ++j) rest[static_cast<size_t>(j) * 4 + 3] = 1.0;
  rest[3 * 4 + 3] = 1.01;  // 1e-2 off: rejected
  bad_rest.desc.rest_rotations = rest.data();
  expect_create_error(bad_rest, MEO_ERROR_INVALID_ARGUMENT, {"rest_rotations", "joint 3"});
  rest[3 * 4 + 3] = kNaN;
  expect_create_error(bad_rest, MEO_ERROR_INVALID_ARGUMENT, {"rest_rotations", "joint 3", "not finite"});
}

TEST(MotionArraysBadInput, NonFiniteOffsetsAndTranslations) {
  Rig off;
  off.offsets[2 * 3 + 1] = kNaN;
  expect_create_error(off, MEO_ERROR_INVALID_ARGUMENT, {"rest_offsets", "joint 2", "axis 1"});
  Rig tr;
  tr.translations[2 * 3 + 2] = -kInf;
  expect_create_error(tr, MEO_ERROR_INVALID_ARGUMENT, {"root_translations", "frame 2", "axis 2"});
}

TEST(MotionArraysBadInput, ParentCyclesAndForwardReferences) {
  Rig cycle;
  cycle.parents = {-1, 2, 1, 2, 1};  // 1 -> 2 -> 1
  cycle.sync();
  expect_create_error(cycle, MEO_ERROR_INVALID_ARGUMENT, {"parents", "cycle", "1 -> 2 -> 1"});
  Rig self;
  self.parents = {-1, 0, 2, 2, 1};
  self.sync();
  expect_create_error(self, MEO_ERROR_INVALID_ARGUMENT, {"parents[2]", "own parent"});
  Rig forward;
  forward.parents = {-1, 0, 3, 1, 1};  // 2's parent is 3, which comes later (no cycle)
  forward.sync();
  expect_create_error(forward, MEO_ERROR_INVALID_ARGUMENT, {"parents[2]", "forward reference"});
  Rig root;
  root.parents = {0, 0, 1, 2, 1};
  root.sync();
  expect_create_error(root, MEO_ERROR_INVALID_ARGUMENT, {"parents[0]", "-1"});
  Rig two_roots;
  two_roots.parents = {-1, 0, -1, 2, 1};
  two_roots.sync();
  expect_create_error(two_roots, MEO_ERROR_INVALID_ARGUMENT, {"parents[2]", "root"});
  Rig out_of_range;
  out_of_range.parents = {-1, 0, 1, 7, -5};
  out_of_range.sync();
  expect_create_error(out_of_range, MEO_ERROR_INVALID_ARGUMENT, {"parents[3]", "7"});
}

TEST(MotionArraysBadInput, ZeroJointsAndBadNames) {
  Rig none;
  none.desc.joint_count = 0;
  none.desc.names = nullptr;
  none.desc.parents = nullptr;
  none.desc.rest_offsets = nullptr;
  expect_create_error(none, MEO_ERROR_INVALID_ARGUMENT, {"joint_count", "at least 1 joint"});
  Rig negative;
  negative.desc.joint_count = -3;
  expect_create_error(negative, MEO_ERROR_INVALID_ARGUMENT, {"joint_count"});
  Rig dup;
  dup.names[4] = "spine";
  expect_create_error(dup, MEO_ERROR_INVALID_ARGUMENT, {"names[4]", "duplicate"});
  Rig empty;
  empty.names[1] = "";
  expect_create_error(empty, MEO_ERROR_INVALID_ARGUMENT, {"names[1]", "empty"});
  Rig null_name;
  null_name.names[2] = nullptr;
  expect_create_error(null_name, MEO_ERROR_INVALID_ARGUMENT, {"names[2]", "NULL"});
  Rig newline;
  newline.names[2] = "head\nROOT evil";
  expect_create_error(newline, MEO_ERROR_INVALID_ARGUMENT, {"names[2]", "control character"});
}

TEST(MotionArraysBadInput, FpsOutOfRange) {
  Rig rig;
  for (double fps : {0.0, -30.0, kNaN, kInf, 0.5, 10001.0}) {
    SCOPED_TRACE(fps);
    expect_create_error(rig, MEO_ERROR_INVALID_ARGUMENT, {"fps", "1 to 10000"}, fps);
  }
  meo_motion* raw = nullptr;
  ASSERT_EQ(rig.create(&raw, 10000.0), MEO_OK) << last_error();
  meo_motion_free(raw);
  ASSERT_EQ(rig.create(&raw, 1.0), MEO_OK) << last_error();
  meo_motion_free(raw);
}

TEST(MotionArraysBadInput, FrameCounts) {
  Rig rig;
  meo_motion* m = nullptr;
  // Rejected from the count alone, before the (too short) arrays are read or anything allocated.
  EXPECT_EQ(meo_motion_create(&m, &rig.desc, 30, 10'000'001, rig.rotations.data(), rig.rotations.size(),
                              rig.translations.data(), rig.translations.size()),
            MEO_ERROR_INVALID_ARGUMENT);
  EXPECT_TRUE(mentions(last_error(), "frame_count 10000001")) << last_error();
  EXPECT_TRUE(mentions(last_error(), "frames limit")) << last_error();
  EXPECT_EQ(meo_motion_create(&m, &rig.desc, 30, INT32_MAX, rig.rotations.data(), rig.rotations.size(),
                              rig.translations.data(), rig.translations.size()),
            MEO_ERROR_INVALID_ARGUMENT);
  EXPECT_TRUE(mentions(last_error(), "frame_count")) << last_error();
  // Under the frame limit but past 5e7 joint frames: 9e6 frames x 6 joints.
  Rig six;
  six.name_storage.push_back("extra");
  six.names.clear();
  for (const auto& n : six.name_storage) six.names.push_back(n.c_str());
  six.parents.push_back(0);
  six.offsets.insert(six.offsets.end(), {1, 2, 3});
  six.sync();
  double frames_limit = 0;
  ASSERT_EQ(meo_limit_get(&frames_limit, "frames"), MEO_OK);
  ASSERT_EQ(meo_limit_set("frames", 1e7), MEO_OK);  // so that the product is what is past its limit
  EXPECT_EQ(meo_motion_create(&m, &six.desc, 30, 9'000'000, six.rotations.data(), six.rotations.size(),
                              six.translations.data(), six.translations.size()),
            MEO_ERROR_INVALID_ARGUMENT);
  EXPECT_TRUE(mentions(last_error(), "frame_count x joint_count")) << last_error();
  EXPECT_TRUE(mentions(last_error(), "frame_joints limit")) << last_error();
  ASSERT_EQ(meo_limit_set("frames", frames_limit), MEO_OK);
  for (int32_t frames : {0, -1}) {
    EXPECT_EQ(meo_motion_create(&m, &rig.desc, 30, frames, rig.rotations.data(), rig.rotations.size(),
                                rig.translations.data(), rig.translations.size()),
              MEO_ERROR_INVALID_ARGUMENT);
    EXPECT_TRUE(mentions(last_error(), "frame_count")) << last_error();
  }
  EXPECT_EQ(m, nullptr);
}

TEST(MotionArraysBadInput, UnitScale) {
  for (double s : {-0.01, kNaN, kInf}) {
    Rig rig;
    rig.desc.unit_scale = s;
    expect_create_error(rig, MEO_ERROR_INVALID_ARGUMENT, {"unit_scale"});
  }
}

TEST(MotionArraysBadInput, SaveMemoryPastTheOutputLimitIsAnError) {
  // A writer refusal is a status, never MEO_OK with an empty buffer.
  Rig rig;
  meo_motion* raw = nullptr;
  ASSERT_EQ(rig.create(&raw), MEO_OK) << last_error();
  MotionPtr m(raw);
  double limit = 0;
  ASSERT_EQ(meo_limit_get(&limit, "bvh_output_bytes"), MEO_OK);
  ASSERT_EQ(meo_limit_set("bvh_output_bytes", 64), MEO_OK);
  char* text = reinterpret_cast<char*>(1);
  size_t size = 99;
  const meo_status st = meo_motion_save_memory(&text, &size, m.get());
  const std::string message = last_error();
  ASSERT_EQ(meo_limit_set("bvh_output_bytes", limit), MEO_OK);
  EXPECT_EQ(st, MEO_ERROR_OUT_OF_RANGE) << message;
  EXPECT_EQ(text, nullptr);
  EXPECT_EQ(size, 0u);
  EXPECT_TRUE(mentions(message, "bvh_output_bytes")) << message;
}

TEST(MotionArraysBadInput, NullPointersAndVersion) {
  Rig rig;
  meo_motion* m = nullptr;
  const double* R = rig.rotations.data();
  const double* T = rig.translations.data();
  const size_t RL = rig.rotations.size(), TL = rig.translations.size();
  EXPECT_EQ(meo_motion_create(nullptr, &rig.desc, 30, 3, R, RL, T, TL), MEO_ERROR_INVALID_ARGUMENT);
  EXPECT_TRUE(mentions(last_error(), "'out'")) << last_error();
  EXPECT_EQ(meo_motion_create(&m, nullptr, 30, 3, R, RL, T, TL), MEO_ERROR_INVALID_ARGUMENT);
  EXPECT_TRUE(mentions(last_error(), "'skeleton'")) << last_error();
  EXPECT_EQ(meo_motion_create(&m, &rig.desc, 30, 3, nullptr, RL, T, TL), MEO_ERROR_INVALID_ARGUMENT);
  EXPECT_TRUE(mentions(last_error(), "'local_rotations'")) << last_error();
  EXPECT_EQ(meo_motion_create(&m, &rig.desc, 30, 3, R, RL, nullptr, TL), MEO_ERROR_INVALID_ARGUMENT);
  EXPECT_TRUE(mentions(last_error(), "'root_translations'")) << last_error();
  for (int field = 0; field < 3; ++field) {
    meo_skeleton_desc d = rig.desc;
    if (field == 0) d.names = nullptr;
    if (field == 1) d.parents = nullptr;
    if (field == 2) d.rest_offsets = nullptr;
    EXPECT_EQ(meo_motion_create(&m, &d, 30, 3, R, RL, T, TL), MEO_ERROR_INVALID_ARGUMENT);
    const char* expected[] = {"skeleton->names", "skeleton->parents", "skeleton->rest_offsets"};
    EXPECT_TRUE(mentions(last_error(), expected[field])) << last_error();
  }
  meo_skeleton_desc v = rig.desc;
  v.version = 7;
  EXPECT_EQ(meo_motion_create(&m, &v, 30, 3, R, RL, T, TL), MEO_ERROR_UNSUPPORTED);
  EXPECT_TRUE(mentions(last_error(), "version 7")) << last_error();
  EXPECT_EQ(m, nullptr);

  // Read-back and memory functions.
  double d[4];
  int32_t p[4];
  EXPECT_EQ(meo_motion_unit_scale(nullptr), 0.0);
  EXPECT_EQ(meo_motion_parents(p, 4, nullptr), MEO_ERROR_INVALID_ARGUMENT);
  EXPECT_TRUE(mentions(last_error(), "'motion'")) << last_error();
  EXPECT_EQ(meo_motion_rest_offsets(d, 4, nullptr), MEO_ERROR_INVALID_ARGUMENT);
  EXPECT_EQ(meo_motion_local_rotations(d, 4, nullptr, 0, 1, nullptr), MEO_ERROR_INVALID_ARGUMENT);
  EXPECT_EQ(meo_motion_root_translations(d, 4, nullptr, 0, 1), MEO_ERROR_INVALID_ARGUMENT);
  ASSERT_EQ(rig.create(&m), MEO_OK);
  MotionPtr owned(m);
  EXPECT_EQ(meo_motion_parents(nullptr, 4, m), MEO_ERROR_INVALID_ARGUMENT);
  EXPECT_TRUE(mentions(last_error(), "'out'")) << last_error();
  EXPECT_EQ(meo_motion_rest_offsets(nullptr, 4, m), MEO_ERROR_INVALID_ARGUMENT);
  EXPECT_EQ(meo_motion_local_rotations(nullptr, 4, m, 0, 1, nullptr), MEO_ERROR_INVALID_ARGUMENT);
  EXPECT_EQ(meo_motion_root_translations(nullptr, 4, m, 0, 1), MEO_ERROR_INVALID_ARGUMENT);
  meo_motion* loaded = reinterpret_cast<meo_motion*>(0x1);
  EXPECT_EQ(meo_motion_load_memory(&loaded, nullptr, 10, "x", nullptr), MEO_ERROR_INVALID_ARGUMENT);
  EXPECT_TRUE(mentions(last_error(), "'data'")) << last_error();
  EXPECT_EQ(loaded, nullptr);
  EXPECT_EQ(meo_motion_load_memory(nullptr, "HIERARCHY", 9, "x", nullptr), MEO_ERROR_INVALID_ARGUMENT);
  char* text = reinterpret_cast<char*>(0x1);
  size_t size = 99;
  EXPECT_EQ(meo_motion_save_memory(&text, &size, nullptr), MEO_ERROR_INVALID_ARGUMENT);
  EXPECT_EQ(text, nullptr);
  EXPECT_EQ(size, 0u);
  EXPECT_EQ(meo_motion_save_memory(nullptr, &size, m), MEO_ERROR_INVALID_ARGUMENT);
  meo_motion_load_options o = MEO_MOTION_LOAD_OPTIONS_INIT;
  o.version = 5;
  EXPECT_EQ(meo_motion_load_memory(&loaded, "HIERARCHY", 9, "x", &o), MEO_ERROR_UNSUPPORTED);
}

TEST(MotionArraysBadInput, ReadBackBuffersTooSmallAndFramesOutside) {
  Rig rig;
  meo_motion* raw = nullptr;
  ASSERT_EQ(rig.create(&raw), MEO_OK);
  MotionPtr m(raw);
  std::vector<double> d(100, -1.0);
  std::vector<int32_t> p(100, -7);
  EXPECT_EQ(meo_motion_parents(p.data(), 4, m.get()), MEO_ERROR_OUT_OF_RANGE);
  EXPECT_TRUE(mentions(last_error(), "out_len")) << last_error();
  EXPECT_TRUE(mentions(last_error(), "5 needed")) << last_error();
  EXPECT_EQ(p[0], -7);  // nothing written
  EXPECT_EQ(meo_motion_rest_offsets(d.data(), 14, m.get()), MEO_ERROR_OUT_OF_RANGE);
  EXPECT_TRUE(mentions(last_error(), "15 needed")) << last_error();
  EXPECT_EQ(meo_motion_local_rotations(d.data(), 39, m.get(), 1, 2, nullptr), MEO_ERROR_OUT_OF_RANGE);
  EXPECT_TRUE(mentions(last_error(), "40 needed")) << last_error();
  EXPECT_EQ(meo_motion_root_translations(d.data(), 5, m.get(), 0, 2), MEO_ERROR_OUT_OF_RANGE);
  EXPECT_TRUE(mentions(last_error(), "6 needed")) << last_error();
  EXPECT_EQ(d[0], -1.0);
  EXPECT_EQ(meo_motion_local_rotations(d.data(), d.size(), m.get(), 2, 2, nullptr), MEO_ERROR_OUT_OF_RANGE);
  EXPECT_TRUE(mentions(last_error(), "first_frame")) << last_error();
  EXPECT_EQ(meo_motion_root_translations(d.data(), d.size(), m.get(), -1, 1), MEO_ERROR_OUT_OF_RANGE);
  EXPECT_EQ(meo_motion_root_translations(d.data(), d.size(), m.get(), 0, -1), MEO_ERROR_OUT_OF_RANGE);
  EXPECT_EQ(meo_motion_root_translations(d.data(), d.size(), m.get(), INT32_MAX, 2), MEO_ERROR_OUT_OF_RANGE);
  // Zero frames is an empty read, not an error.
  EXPECT_EQ(meo_motion_root_translations(d.data(), 0, m.get(), 3, 0), MEO_OK);
  // Bad rest rotations given to the read-back.
  std::vector<double> rest(20, 0.0);
  rest[3] = 3.0;
  EXPECT_EQ(meo_motion_local_rotations(d.data(), d.size(), m.get(), 0, 1, rest.data()), MEO_ERROR_INVALID_ARGUMENT);
  EXPECT_TRUE(mentions(last_error(), "rest_rotations")) << last_error();
  EXPECT_TRUE(mentions(last_error(), "joint 0")) << last_error();
}

TEST(MotionArraysBadInput, TruncatedBvhBuffers) {
  const std::string text = read_text(meo::test::mocap_file("cmu-cc/007_01.bvh"));
  ASSERT_GT(text.size(), 1000u);
  const size_t motion_at = text.find("MOTION");
  ASSERT_NE(motion_at, std::string::npos);
  // Cuts in the hierarchy, at the MOTION header, inside it, and through the frame lines (never
  // inside the last line, where a cut number could still parse).
  const size_t last_line = text.rfind('\n', text.size() - 2);
  std::vector<size_t> cuts = {0,
                              1,
                              9,
                              17,
                              40,
                              motion_at / 3,
                              motion_at / 2,
                              motion_at - 3,
                              motion_at,
                              motion_at + 6,
                              motion_at + 12,
                              motion_at + 25,
                              motion_at + 40};
  for (int k = 1; k <= 8; ++k) cuts.push_back(motion_at + (last_line - motion_at) * k / 9);
  for (size_t cut : cuts) {
    SCOPED_TRACE(cut);
    // A heap block of exactly `cut` bytes, so that a read past the end shows under ASan.
    std::unique_ptr<char[]> piece(new char[cut]);
    std::memcpy(piece.get(), text.data(), cut);
    meo_motion* m = reinterpret_cast<meo_motion*>(0x1);
    const meo_status st = meo_motion_load_memory(&m, piece.get(), cut, "clip.bvh", nullptr);
    EXPECT_EQ(st, MEO_ERROR_PARSE) << last_error();
    EXPECT_EQ(m, nullptr);
    if (st == MEO_OK) meo_motion_free(m);
    const std::string e = last_error();
    EXPECT_TRUE(mentions(e, "clip.bvh:")) << e;  // the name and a line number
  }
  // Without a name the message says where the text came from.
  meo_motion* m = nullptr;
  EXPECT_EQ(meo_motion_load_memory(&m, text.data(), motion_at + 40, nullptr, nullptr), MEO_ERROR_PARSE);
  EXPECT_TRUE(mentions(last_error(), "<memory>:")) << last_error();
  // Not BVH at all, and bytes that are not text.
  const char garbage[] = {'\x7f', 'E', 'L', 'F', '\0', '\x01', '\x02'};
  EXPECT_EQ(meo_motion_load_memory(&m, garbage, sizeof garbage, "lib.so", nullptr), MEO_ERROR_PARSE);
  EXPECT_TRUE(mentions(last_error(), "lib.so:1")) << last_error();
  // The whole buffer loads (and a buffer is not read past `size`: no NUL needed).
  std::vector<char> exact(text.begin(), text.end());
  ASSERT_EQ(meo_motion_load_memory(&m, exact.data(), exact.size(), "clip.bvh", nullptr), MEO_OK) << last_error();
  meo_motion_free(m);
}

}  // namespace
