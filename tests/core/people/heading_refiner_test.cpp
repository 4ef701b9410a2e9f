#include <gtest/gtest.h>

#include <cmath>

#include "core/people/heading_refiner.h"
#include "people_test_util.h"

using namespace cicerone;
using namespace cicerone::people;
using namespace cicerone::people::testing;

namespace {

/// A room: a wall in front and posts, seen from a laser at `pose` (the room's frame).
sensors::LaserScan roomFrom(const geometry::Pose2& pose, double t) {
  const geometry::Pose2 inv = pose.inverse();
  std::vector<Disc> posts;
  for (const Eigen::Vector2d& p : {Eigen::Vector2d(3.0, 1.0), Eigen::Vector2d(2.0, -1.5),
                                  Eigen::Vector2d(4.0, -0.2), Eigen::Vector2d(1.5, 2.0)})
    posts.push_back({inv * p, 0.15});
  // The wall x = 5 in the room frame, seen from the laser: approximate by many small discs.
  for (double y = -8.0; y <= 8.0; y += 0.05) posts.push_back({inv * Eigen::Vector2d(5.0, y), 0.04});
  auto scan = syntheticScan(posts, 1000.0, t);
  return scan;
}

}  // namespace

TEST(HeadingRefiner, CorrectsWheelSlipWhileTurning) {
  HeadingRefiner refiner;
  // The laser really turns 0.05 rad per scan; odometry believes 0.04 (slip).
  geometry::Pose2 odometry, truth;
  refiner.refine(roomFrom(truth, 0.0), odometry);
  geometry::Pose2 refined;
  for (int k = 1; k <= 5; ++k) {
    truth = truth * geometry::Pose2(0.0, 0.0, 0.05);
    odometry = odometry * geometry::Pose2(0.0, 0.0, 0.04);
    refined = refiner.refine(roomFrom(truth, 0.1 * k), odometry);
  }
  EXPECT_NEAR(odometry.theta(), 0.20, 1e-9);
  EXPECT_NEAR(refined.theta(), truth.theta(), 0.003);  // 5 × 0.01 rad of slip removed
}

TEST(HeadingRefiner, AStandingRobotKeepsOdometry) {
  HeadingRefiner refiner;
  const geometry::Pose2 still(1.0, 2.0, 0.3);
  refiner.refine(roomFrom({}, 0.0), still);
  const auto refined = refiner.refine(roomFrom({}, 0.1), still);
  EXPECT_DOUBLE_EQ(refined.theta(), still.theta());
  EXPECT_DOUBLE_EQ(refined.x(), still.x());
}
