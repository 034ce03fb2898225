// MEO_LIMITS read from the environment (docs/LIMITS.md, "Changing a bound"): ctest runs this with
// MEO_LIMITS="frames=abc,joints=5000". A bad entry is logged as a warning with no lock held, so a log
// sink that reads a limit itself neither hangs nor logs again, and the good entries apply.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "meo/core/limits.hpp"
#include "meo/core/log.hpp"

namespace meo {
namespace {

TEST(LimitsEnvironment, ABadEntryIsLoggedAndTheSinkMayReadLimits) {
  std::vector<std::string> warnings;
  double seen_joints = 0;
  set_log_sink([&](LogLevel level, const std::string& m) {
    if (level < LogLevel::kWarning) return;
    warnings.push_back(m);
    auto j = get_limit("joints");  // used to wait forever on limits_mutex
    seen_joints = j.ok() ? *j : -1;
  });
  const Limits l = limits();
  set_log_sink(nullptr);
  EXPECT_EQ(l.joints, 5000);
  EXPECT_EQ(l.frames, Limits().frames);
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_NE(warnings[0].find("MEO_LIMITS: 'frames=abc' ignored"), std::string::npos) << warnings[0];
  EXPECT_EQ(seen_joints, 5000);
  // Read once: later calls log nothing more.
  set_log_sink([&](LogLevel, const std::string& m) { warnings.push_back(m); });
  (void)limits();
  set_log_sink(nullptr);
  EXPECT_EQ(warnings.size(), 1u);
}

}  // namespace
}  // namespace meo
