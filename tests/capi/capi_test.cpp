// The C ABI: status codes, last-error messages, NULL handling, options versions, real files.
#include <gtest/gtest.h>

#include <cstring>
#include <string>
#include <vector>

#include "manifest.hpp"
#include "meo/meo.h"

namespace {

TEST(CApi, Version) {
  EXPECT_STREQ(meo_version(), MEO_VERSION_STRING);
  EXPECT_EQ(meo_version_number(), MEO_VERSION_NUMBER);
  EXPECT_STREQ(meo_status_name(MEO_ERROR_PARSE), "MEO_ERROR_PARSE");
}

TEST(CApi, NullArgumentsAndFreeNull) {
  meo_motion* m = reinterpret_cast<meo_motion*>(0x1);
  EXPECT_EQ(meo_motion_load(&m, nullptr, nullptr), MEO_ERROR_INVALID_ARGUMENT);
  EXPECT_EQ(m, nullptr);
  EXPECT_NE(std::string(meo_last_error_message()).find("path"), std::string::npos);
  EXPECT_EQ(meo_motion_load(nullptr, "x.bvh", nullptr), MEO_ERROR_INVALID_ARGUMENT);
  EXPECT_EQ(meo_motion_save(nullptr, "x.bvh"), MEO_ERROR_INVALID_ARGUMENT);
  EXPECT_EQ(meo_motion_frame_count(nullptr), 0);
  EXPECT_EQ(meo_motion_joint_count(nullptr), 0);
  EXPECT_EQ(meo_motion_joint_name(nullptr, 0), nullptr);
  EXPECT_EQ(meo_motion_joint_parent(nullptr, 0), -2);
  EXPECT_STREQ(meo_motion_rig_name(nullptr), "");
  meo_motion_free(nullptr);
  EXPECT_EQ(meo_motion_load_options_init(nullptr, MEO_MOTION_LOAD_OPTIONS_VERSION), MEO_ERROR_INVALID_ARGUMENT);
  meo_motion_load_options o;
  EXPECT_EQ(meo_motion_load_options_init(&o, 99), MEO_ERROR_UNSUPPORTED);
  EXPECT_EQ(meo_motion_load_options_init(&o, MEO_MOTION_LOAD_OPTIONS_VERSION), MEO_OK);
  EXPECT_EQ(o.fps_override, 0.0);
}

TEST(CApi, LoadErrorsNameTheFile) {
  meo_motion* m = nullptr;
  EXPECT_EQ(meo_motion_load(&m, "/no/such.bvh", nullptr), MEO_ERROR_IO);
  EXPECT_NE(std::string(meo_last_error_message()).find("/no/such.bvh"), std::string::npos);
  meo_motion_load_options o = MEO_MOTION_LOAD_OPTIONS_INIT;
  o.version = 42;
  EXPECT_EQ(meo_motion_load(&m, meo::test::mocap_file("cmu-daz/standard.bvh").c_str(), &o), MEO_ERROR_UNSUPPORTED);
}

TEST(CApi, LoadInspectRetargetSave) {
  meo_motion* m = nullptr;
  meo_motion_load_options o = MEO_MOTION_LOAD_OPTIONS_INIT;
  o.fps_override = 60;
  ASSERT_EQ(meo_motion_load(&m, meo::test::mocap_file("cmu-daz/salsa/01.bvh").c_str(), &o), MEO_OK)
      << meo_last_error_message();
  EXPECT_EQ(meo_motion_fps(m), 60.0);
  EXPECT_GT(meo_motion_frame_count(m), 100);
  EXPECT_STREQ(meo_motion_joint_name(m, 0), "hip");
  EXPECT_EQ(meo_motion_joint_parent(m, 0), -1);
  EXPECT_EQ(meo_motion_joint_name(m, 9999), nullptr);

  const int joints = meo_motion_joint_count(m);
  std::vector<double> pos(static_cast<size_t>(joints) * 3 * 2);
  EXPECT_EQ(meo_motion_joint_positions(pos.data(), pos.size() - 1, m, 0, 2), MEO_ERROR_OUT_OF_RANGE);
  EXPECT_EQ(meo_motion_joint_positions(pos.data(), pos.size(), m, meo_motion_frame_count(m) - 1, 2),
            MEO_ERROR_OUT_OF_RANGE);
  ASSERT_EQ(meo_motion_joint_positions(pos.data(), pos.size(), m, 0, 2), MEO_OK);

  meo_motion* body = nullptr;
  meo_retarget_options ro = MEO_RETARGET_OPTIONS_INIT;
  ro.rig = "bandai";
  EXPECT_EQ(meo_motion_retarget(&body, m, &ro), MEO_ERROR_RIG);
  EXPECT_NE(std::string(meo_last_error_message()).find("bandai"), std::string::npos);
  ro.rig = "nonsense";
  EXPECT_EQ(meo_motion_retarget(&body, m, &ro), MEO_ERROR_INVALID_ARGUMENT);
  ASSERT_EQ(meo_motion_retarget(&body, m, nullptr), MEO_OK) << meo_last_error_message();
  EXPECT_EQ(meo_motion_joint_count(body), 22);
  EXPECT_STREQ(meo_motion_joint_name(body, 15), "head");
  EXPECT_STREQ(meo_motion_rig_name(body), "daz");

  const std::string out = std::string(::testing::TempDir()) + "/capi_body.bvh";
  ASSERT_EQ(meo_motion_save(body, out.c_str()), MEO_OK) << meo_last_error_message();
  meo_motion* again = nullptr;
  ASSERT_EQ(meo_motion_load(&again, out.c_str(), nullptr), MEO_OK) << meo_last_error_message();
  EXPECT_EQ(meo_motion_frame_count(again), meo_motion_frame_count(body));
  EXPECT_EQ(meo_motion_save(body, "/no/dir/x.bvh"), MEO_ERROR_IO);
  meo_motion_free(again);
  meo_motion_free(body);
  meo_motion_free(m);
}

}  // namespace
