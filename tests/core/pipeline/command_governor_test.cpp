#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "core/pipeline/command_governor.h"

using namespace cicerone;
using pipeline::CommandGovernor;
using pipeline::MotionLimits;

TEST(CommandGovernor, ClampsSpeedAndTurnRate) {
  CommandGovernor g(MotionLimits{0.5, 1.0, 100.0, 100.0, false, 0.1});
  g.update({0.0, 0.0, 0.0}, 0.0);
  const auto c = g.update({0.0, 5.0, -9.0}, 0.1);
  EXPECT_DOUBLE_EQ(c.linear, 0.5);
  EXPECT_DOUBLE_EQ(c.angular, -1.0);
}

TEST(CommandGovernor, LimitsAcceleration) {
  CommandGovernor g(MotionLimits{1.0, 1.0, 0.5, 2.0, false, 0.1});
  g.update({0.0, 0.0, 0.0}, 0.0);
  double t = 0.0;
  sensors::VelocityCommand c;
  for (int i = 1; i <= 10; ++i) c = g.update({0.0, 1.0, 1.0}, t = 0.1 * i);
  EXPECT_NEAR(c.linear, 0.5, 1e-9);   // 1 s at 0.5 m/s^2
  EXPECT_NEAR(c.angular, 1.0, 1e-9);  // reached after 0.5 s
}

TEST(CommandGovernor, NeverReversesUnlessAllowed) {
  CommandGovernor g(MotionLimits{1.0, 1.0, 100.0, 100.0, false, 0.1});
  g.update({0.0, 0.0, 0.0}, 0.0);
  EXPECT_DOUBLE_EQ(g.update({0.0, -1.0, 0.0}, 0.1).linear, 0.0);
  CommandGovernor r(MotionLimits{1.0, 1.0, 100.0, 100.0, true, 0.1});
  r.update({0.0, 0.0, 0.0}, 0.0);
  EXPECT_DOUBLE_EQ(r.update({0.0, -1.0, 0.0}, 0.1).linear, -0.1);
}

// FOLLOW backing away from her: only while a sensor watches behind, and no faster than the
// reverse limit.
TEST(CommandGovernor, ReversesOnlyWhileTheRearIsWatched) {
  CommandGovernor g(MotionLimits{1.0, 1.0, 100.0, 100.0, false, 0.1, 0.25});
  g.update({0.0, 0.0, 0.0}, 0.0);
  EXPECT_DOUBLE_EQ(g.update({0.0, -1.0, 0.0}, 0.1).linear, 0.0);
  EXPECT_DOUBLE_EQ(g.update({0.0, -1.0, 0.0}, 0.2, true).linear, -0.25);
  EXPECT_DOUBLE_EQ(g.update({0.0, -1.0, 0.0}, 0.3).linear, 0.0);  // no longer watched: stop
  // Teleoperation's reverse keeps its own, lower limit.
  CommandGovernor t(MotionLimits{1.0, 1.0, 100.0, 100.0, true, 0.1, 0.25});
  t.update({0.0, 0.0, 0.0}, 0.0);
  EXPECT_DOUBLE_EQ(t.update({0.0, -1.0, 0.0}, 0.1).linear, -0.1);
}

TEST(CommandGovernor, NonFiniteRequestsMeanStopAndTimeJumpsDoNotJump) {
  CommandGovernor g(MotionLimits{1.0, 1.0, 0.5, 0.5, false, 0.1});
  g.update({0.0, 0.0, 0.0}, 0.0);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const auto c = g.update({0.0, nan, nan}, 0.1);
  EXPECT_DOUBLE_EQ(c.linear, 0.0);
  EXPECT_DOUBLE_EQ(c.angular, 0.0);
  // A 10 s gap (paused source) must not let the speed jump to the target at once.
  EXPECT_DOUBLE_EQ(g.update({0.0, 1.0, 0.0}, 10.1).linear, 0.0);
  EXPECT_DOUBLE_EQ(g.update({0.0, 1.0, 0.0}, 9.0).linear, 0.0);  // backwards in time
}

TEST(CommandGovernor, StopNowIsImmediate) {
  CommandGovernor g(MotionLimits{1.0, 1.0, 100.0, 100.0, false, 0.1});
  g.update({0.0, 0.0, 0.0}, 0.0);
  g.update({0.0, 1.0, 1.0}, 0.1);
  const auto c = g.stopNow(0.11);
  EXPECT_DOUBLE_EQ(c.linear, 0.0);
  EXPECT_DOUBLE_EQ(c.angular, 0.0);
}
