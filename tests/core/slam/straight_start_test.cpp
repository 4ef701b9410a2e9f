// Regression: a robot that starts by driving perfectly straight (perfect odometry, not the
// slightest rotation) stayed frozen at the origin. The walls parallel to the drive are seen at
// grazing angles, sampled a beam every ~0.7 m; the next scan, taken 3 cm on with the same beam
// angles, samples them in the same pattern 3 cm on, and the one-scan submap (which holds only the
// first pattern, unknown between) scored that pattern best 3 cm back: every scan was matched
// back to where the submap was seen from, the motion filter never let a second scan in.
#include <gtest/gtest.h>

#include <cmath>

#include "core/slam/local_slam.h"
#include "core/slam/scan_filter.h"
#include "synthetic_world.h"

using namespace cicerone;
using namespace cicerone::slam;
using geometry::Pose2;

TEST(SlamStraightStart, LocalSlamTracksAPerfectlyStraightDrive) {
  LocalSlam slam(SlamOptions{});
  const auto room = synthetic::roomWalls();
  const Pose2 start(1.5, 1.5, 0.0);
  Pose2 last, expected;
  int inserted = 0;
  for (int i = 0; i <= 100; ++i) {
    const Pose2 truth = start * Pose2(0.03 * i, 0.0, 0.0);
    sensors::LaserScan scan = synthetic::simulateScan(room, truth);
    scan.timestamp = 10.0 + 0.1 * i;
    scan.has_odometry_pose = true;
    scan.odometry_pose = start.between(truth);  // perfect odometry
    const LocalSlamResult r = slam.addScan(scan);
    expected = start.between(truth);
    EXPECT_LT(r.local_pose.distanceTo(expected), 0.04) << "scan " << i << " at " << r.local_pose.x();
    if (r.inserted) ++inserted;
    last = r.local_pose;
  }
  EXPECT_LT(last.distanceTo(expected), 0.02) << last.x() << ", " << last.y();
  EXPECT_LT(std::abs(geometry::angleDiff(last.theta(), expected.theta())), 0.005);
  EXPECT_GE(inserted, 25);  // a node every 0.1 m of the 3 m
}

// A wall seen at a grazing angle (returns 0.5 m apart) weighs less in matching than one sampled
// densely; a lone return beside a dense run keeps the weight its nearer neighbour gives it.
TEST(SlamStraightStart, SparselySampledReturnsWeighLess) {
  std::vector<Eigen::Vector2f> returns;
  for (int i = 0; i < 5; ++i) returns.emplace_back(1.0f, 0.02f * i);       // dense: 2 cm apart
  for (int i = 1; i <= 3; ++i) returns.emplace_back(1.0f + 0.5f * i, 2.0f);  // sparse: 0.5 m apart
  const auto w = samplingWeights(returns, 0.05f);
  ASSERT_EQ(w.size(), returns.size());
  for (int i = 0; i < 5; ++i) EXPECT_FLOAT_EQ(w[i], 1.0f) << i;
  for (int i = 5; i < 8; ++i) EXPECT_NEAR(w[i], 0.1f, 1e-6f) << i;
  for (float v : samplingWeights(returns, 0.0f)) EXPECT_EQ(v, 1.0f);
}
