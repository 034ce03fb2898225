// The C ABI of the limits (include/meo/meo_limits.h): get, set, validation, and a set limit that the
// library then enforces (docs/LIMITS.md).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <string>

#include "meo/meo.h"
#include "meo/meo_limits.h"

namespace {

TEST(LimitsCapi, GetSetAndValidate) {
  double v = 0;
  ASSERT_EQ(meo_limit_get(&v, "frames"), MEO_OK);
  EXPECT_EQ(v, 1e6);
  ASSERT_EQ(meo_limit_get(&v, "max_fps"), MEO_OK);
  EXPECT_EQ(v, 1e4);
  EXPECT_EQ(meo_limit_get(nullptr, "frames"), MEO_ERROR_INVALID_ARGUMENT);
  EXPECT_NE(std::string(meo_last_error_message()).find("'out'"), std::string::npos);
  EXPECT_EQ(meo_limit_get(&v, nullptr), MEO_ERROR_INVALID_ARGUMENT);
  EXPECT_EQ(meo_limit_get(&v, "nope"), MEO_ERROR_INVALID_ARGUMENT);
  EXPECT_NE(std::string(meo_last_error_message()).find("unknown limit 'nope'"), std::string::npos);
  EXPECT_EQ(meo_limit_set("frames", -1), MEO_ERROR_INVALID_ARGUMENT);
  EXPECT_EQ(meo_limit_set("frames", NAN), MEO_ERROR_INVALID_ARGUMENT);
  EXPECT_EQ(meo_limit_set(nullptr, 1), MEO_ERROR_INVALID_ARGUMENT);
  ASSERT_EQ(meo_limit_get(&v, "frames"), MEO_OK);
  EXPECT_EQ(v, 1e6);  // unchanged by the refusals
  ASSERT_EQ(meo_limit_set("frames", 3), MEO_OK);
  ASSERT_EQ(meo_limit_get(&v, "frames"), MEO_OK);
  EXPECT_EQ(v, 3);

  // Enforced: a 5-frame file is refused, with the limit named in the message.
  const std::string path = ::testing::TempDir() + "/limits_capi.bvh";
  {
    std::ofstream f(path);
    f << "HIERARCHY\nROOT a\n{\nOFFSET 0 0 0\nCHANNELS 3 Xposition Yposition Zposition\nEnd Site\n{\nOFFSET 0 1 "
         "0\n}\n}\n"
         "MOTION\nFrames: 5\nFrame Time: 0.1\n0 0 0\n0 0 0\n0 0 0\n0 0 0\n0 0 0\n";
  }
  meo_motion* m = nullptr;
  EXPECT_EQ(meo_motion_load(&m, path.c_str(), nullptr), MEO_ERROR_PARSE);
  EXPECT_NE(std::string(meo_last_error_message()).find("frames limit of 3"), std::string::npos)
      << meo_last_error_message();
  ASSERT_EQ(meo_limit_set("frames", 1e6), MEO_OK);
  ASSERT_EQ(meo_motion_load(&m, path.c_str(), nullptr), MEO_OK) << meo_last_error_message();
  meo_motion_free(m);
  std::remove(path.c_str());
}

}  // namespace
