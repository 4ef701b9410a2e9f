#include "core/slam/local_slam.h"

#include <gtest/gtest.h>

#include <algorithm>

#include "synthetic_world.h"

using namespace cicerone;
using namespace cicerone::slam;
using geometry::Pose2;

namespace {

/// A 0.4 m square "person" centred at c.
std::vector<synthetic::Wall> person(const Eigen::Vector2d& c) {
  const double h = 0.2;
  const Eigen::Vector2d a = c + Eigen::Vector2d(-h, -h), b = c + Eigen::Vector2d(h, -h),
                        d = c + Eigen::Vector2d(h, h), e = c + Eigen::Vector2d(-h, h);
  return {{a, b}, {b, d}, {d, e}, {e, a}};
}

Eigen::Vector2d personAt(int i) { return {3.0 + 0.11 * (i - 10), 5.0 - 0.0033 * (i - 10)}; }

}  // namespace

// People walking through the scans: the robot drives along the room while a person walks across
// its view, 2-4 m away. Tracking must not follow the person, and the person's path must not stay
// in the map as a wall.
TEST(LocalSlam, RobustToAPersonWalkingThrough) {
  LocalSlam slam(SlamOptions{});
  const auto room = synthetic::roomWalls();
  const Pose2 start(2.0, 1.0, 0.3);
  Pose2 last_truth, last_estimate;
  for (int i = 0; i < 80; ++i) {
    const Pose2 truth(2.0 + 0.06 * i, 1.0 + 0.025 * i, 0.3 + 0.004 * i);
    // The person walks from (3, 5) to (9.6, 4.8) at 1.1 m/s while the robot passes.
    const Eigen::Vector2d p = personAt(i);
    auto walls = room;
    if (i >= 10 && i < 70) {
      for (const auto& w : person(p)) walls.push_back(w);
    }
    sensors::LaserScan scan = synthetic::simulateScan(walls, truth, 30.0f);
    scan.timestamp = 0.1 * i;
    scan.has_odometry_pose = true;
    // Odometry that drifts: 3 % too long, turning slightly too much.
    const Pose2 rel = start.between(truth);
    scan.odometry_pose = Pose2(1.03 * rel.x(), 1.03 * rel.y(), 1.05 * rel.theta());
    const LocalSlamResult r = slam.addScan(scan);
    const Pose2 expected = start.between(truth);
    EXPECT_LT(r.local_pose.distanceTo(expected), 0.03) << i << " person " << (i >= 10 && i < 70);
    EXPECT_LT(std::abs(geometry::angleDiff(r.local_pose.theta(), expected.theta())), 0.01) << i;
  }
  // Where the person walked in the middle of the room, the map says free (or unknown), never
  // occupied; the room's walls are occupied.
  const auto submap = slam.activeSubmaps().matchingSubmap();
  ASSERT_TRUE(submap);
  const ProbabilityGrid& grid = submap->grid();
  const Pose2 T_local_map = start.inverse();
  int occupied_on_path = 0, checked = 0;
  for (int i = 10; i < 70; i += 3) {
    const Eigen::Vector2d p = personAt(i);
    const auto c = grid.cellIndex(T_local_map * p);
    if (!grid.isKnown(c)) continue;
    ++checked;
    if (grid.probability(c) > 0.5f) ++occupied_on_path;
  }
  EXPECT_GT(checked, 5);
  EXPECT_EQ(occupied_on_path, 0);
  const auto wall = grid.cellIndex(T_local_map * Eigen::Vector2d(4.5, 6.0311));  // top wall
  float best = 0.0f;  // the wall cell, give or take one cell of discretisation
  for (int dx = -1; dx <= 1; ++dx) {
    for (int dy = -1; dy <= 1; ++dy) best = std::max(best, grid.probability(wall + Eigen::Array2i(dx, dy)));
  }
  EXPECT_GT(best, 0.9f);
}

// The same defaults on a Hokuyo-class scanner (240 deg, 0.36 deg, 5.6 m): in the 10 m x 6 m room
// many beams see nothing, and the scans are more than twice as dense.
TEST(LocalSlam, HokuyoClassScannerWithTheSameDefaults) {
  LocalSlam slam(SlamOptions{});
  const auto room = synthetic::roomWalls();
  const Pose2 start(1.5, 1.2, 0.2);
  int no_return_scans = 0;
  for (int i = 0; i < 100; ++i) {
    const Pose2 truth(1.5 + 0.07 * i, 1.2 + 0.03 * i, 0.2 + 0.006 * i);
    sensors::LaserScan scan =
        synthetic::simulateScan(room, truth, 5.6f, 667, geometry::degToRad(240.0));
    scan.timestamp = 0.1 * i;
    scan.has_odometry_pose = true;
    const Pose2 rel = start.between(truth);
    scan.odometry_pose = Pose2(0.97 * rel.x(), 0.97 * rel.y(), 0.95 * rel.theta());
    no_return_scans += std::count_if(scan.ranges.begin(), scan.ranges.end(),
                                     [](float r) { return r > 5.6f; }) > 0;
    const LocalSlamResult r = slam.addScan(scan);
    EXPECT_LT(r.local_pose.distanceTo(rel), 0.03) << i;
    EXPECT_LT(std::abs(geometry::angleDiff(r.local_pose.theta(), rel.theta())), 0.01) << i;
  }
  EXPECT_GT(no_return_scans, 50);
  EXPECT_GT(slam.stats().input.no_return, 0u);
}
