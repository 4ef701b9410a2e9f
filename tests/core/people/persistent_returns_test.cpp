#include "core/people/persistent_returns.h"

#include <gtest/gtest.h>

#include <cmath>

#include "people_test_util.h"

using namespace cicerone;
using namespace cicerone::people;
using namespace cicerone::people::testing;

namespace {
// A return from the wall at x = 5 straight ahead lands (with the 5 cm depth) at x = 5.05.
const Eigen::Vector2d kWallAhead(5.05, 0.0);
}  // namespace

TEST(PersistentReturns, APlaceHitEveryScanIsHeldSinceItsFirstReturn) {
  PersistentReturns returns;
  for (double t = 2.0; t < 6.0; t += 0.1) returns.observe(syntheticScan({}, 5.0, t), {});
  EXPECT_NEAR(returns.heldSince(kWallAhead, 6.0), 2.0, 1e-9);
  // Free space in front of the wall never returned anything.
  EXPECT_TRUE(std::isinf(returns.heldSince({2.5, 0.0}, 6.0)));
}

TEST(PersistentReturns, TheSamePlaceIsFoundFromAMovedRobot) {
  PersistentReturns returns;
  returns.observe(syntheticScan({}, 5.0, 1.0), {});
  // The robot 1 m further on: the wall is 4 m ahead in its laser frame, the same place in odom.
  returns.observe(syntheticScan({}, 4.0, 2.0), geometry::Pose2(1.0, 0.0, 0.0));
  EXPECT_NEAR(returns.heldSince(kWallAhead, 2.0), 1.0, 1e-9);
}

TEST(PersistentReturns, ALongGapStartsANewStreakAndAShortOneDoesNot) {
  PersistentReturnsOptions options;
  options.max_gap = 3.0;
  PersistentReturns returns(options);
  const Disc post{{2.0, 0.0}, 0.06};
  returns.observe(syntheticScan({post}, 5.0, 0.0), {});
  returns.observe(syntheticScan({post}, 5.0, 2.0), {});  // 2 s unseen (the robot turned away)
  EXPECT_NEAR(returns.heldSince({2.0, 0.0}, 2.0), 0.0, 1e-9);
  returns.observe(syntheticScan({post}, 5.0, 6.0), {});  // 4 s unseen: a new streak
  EXPECT_NEAR(returns.heldSince({2.0, 0.0}, 6.0), 6.0, 1e-9);
  // Nothing for longer than max_gap: not held at all.
  EXPECT_TRUE(std::isinf(returns.heldSince({2.0, 0.0}, 9.5)));
}

TEST(PersistentReturns, NaNAndOutOfRangeBeamsAreIgnored) {
  PersistentReturns returns;
  auto scan = syntheticScan({}, 5.0, 1.0);
  for (size_t i = 0; i < scan.ranges.size(); i += 2) scan.ranges[i] = std::nanf("");
  scan.ranges[180] = 100.0f;  // beyond range_max (80 m)
  returns.observe(scan, {});
  returns.expire(100.0);  // and forgotten after the memory
  EXPECT_TRUE(std::isinf(returns.heldSince(kWallAhead, 100.0)));
}
