#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "sim_test_util.h"

using namespace cicerone;
using namespace cicerone::sim;
using namespace cicerone::sim::testing;

namespace {

sensors::LaserScan firstScan(World world, SimulatorOptions options) {
  Simulator sim(std::move(world), options);
  auto scans = messagesOf<sensors::LaserScan>(runFor(sim, 0.2));
  EXPECT_FALSE(scans.empty());
  return scans.empty() ? sensors::LaserScan{} : scans.front();
}

/// Index of the beam nearest to angle a (radians, laser frame).
size_t beamAt(const sensors::LaserScan& s, double a) {
  return size_t(std::lround((a - s.angle_min) / s.angle_increment));
}

}  // namespace

TEST(Lidar, ModelsHaveTheDocumentedBeams) {
  EXPECT_EQ(LidarModel::sickLms200().beamCount(), 361);
  EXPECT_EQ(LidarModel::hokuyoUrg04lx().beamCount(), 683);
  EXPECT_DOUBLE_EQ(LidarModel::sickLms200(8.0).max_range, 8.0);
  EXPECT_DOUBLE_EQ(LidarModel::hokuyoUrg04lx().max_range, 5.6);
}

TEST(Lidar, ScanMetadataFollowsTheModel) {
  const auto s = firstScan(handBuiltWorld({straightWall("w", {3, -10}, {3, 10})}), exactOptions());
  ASSERT_EQ(s.ranges.size(), 361u);
  EXPECT_NEAR(s.angle_min, -std::numbers::pi / 2, 1e-6);
  EXPECT_NEAR(s.angle_increment, std::numbers::pi / 360, 1e-7);
  EXPECT_FLOAT_EQ(s.range_max, 80.0f);
  EXPECT_TRUE(s.has_odometry_pose);
  EXPECT_NEAR(s.T_base_laser.x(), 0.15, 1e-12);
  EXPECT_NEAR(s.timestamp, 0.1, 1e-9);
}

TEST(Lidar, BeamsMeetAWallAtTheAnalyticDistance) {
  // Wall x = 3; the laser sits 0.15 m ahead of the base, so the wall is 2.85 m from it at yaw 0.
  for (double yaw : {0.0, 0.3}) {
    SimulatorOptions o = exactOptions();
    o.lidar.range_noise_sigma = 0.01;  // realistic noise: check within 5 sigma
    const auto s = firstScan(
        handBuiltWorld({straightWall("w", {3, -40}, {3, 40})}, geometry::Pose2{0, 0, yaw}), o);
    const double perpendicular = 3.0 - 0.15 * std::cos(yaw);
    for (double a : {0.0, 0.5, -0.5, 1.0, -1.0, 1.1}) {
      const size_t i = beamAt(s, a);
      const double beam = s.angle(i);
      const double expected = perpendicular / std::cos(beam + yaw);
      EXPECT_NEAR(s.ranges[i], expected, 0.05) << "yaw " << yaw << " beam " << beam;
      EXPECT_TRUE(s.isValid(i));
    }
  }
}

TEST(Lidar, NoHitReadsRangeMax) {
  SimulatorOptions o = exactOptions();
  o.lidar = LidarModel::sickLms200(8.0);
  o.lidar.range_noise_sigma = 0.0;
  o.lidar.dropout_probability = 0.0;
  const auto s = firstScan(handBuiltWorld({straightWall("w", {3, -1}, {3, 1})}), o);
  const size_t side = beamAt(s, 1.5);
  EXPECT_EQ(s.ranges[side], s.range_max);
  EXPECT_FALSE(s.isValid(side));
  EXPECT_NEAR(s.ranges[beamAt(s, 0.0)], 2.85, 1e-5);
}

TEST(Lidar, SeesTableLegsButNotTheTopNorLowThings) {
  World w = handBuiltWorld({straightWall("w", {5, -10}, {5, 10})});
  Obstacle table;
  table.kind = Obstacle::Kind::Table;
  table.pose = {2.0, 0.0, 0.0};
  table.size = {0.8, 1.2};
  table.height = 0.75;
  w.obstacles.push_back(table);
  Obstacle low;  // lower than the 0.3 m scan plane
  low.kind = Obstacle::Kind::Box;
  low.pose = {2.0, -2.5, 0.0};
  low.size = {0.5, 0.5};
  low.height = 0.2;
  w.obstacles.push_back(low);
  const auto s = firstScan(w, exactOptions());
  // Straight ahead passes between the legs, under the top: the wall at 4.85 m.
  EXPECT_NEAR(s.ranges[beamAt(s, 0.0)], 4.85, 1e-5);
  // A leg's front face: legs at x = 2 -+ 0.34, y = -+ 0.54, 5 cm square.
  const Eigen::Vector2d leg(2.0 - 0.34 - 0.025 - 0.15, 0.54);
  const size_t i = beamAt(s, std::atan2(leg.y(), leg.x()));
  EXPECT_NEAR(s.ranges[i], leg.norm(), 0.03);
  // The low box is invisible: that beam reaches the wall.
  const size_t j = beamAt(s, std::atan2(-2.5, 1.85));
  EXPECT_GT(s.ranges[j], 4.0);
}
