#include <gtest/gtest.h>

#include <cmath>

#include "sim_test_util.h"

using namespace cicerone;
using namespace cicerone::sim;
using namespace cicerone::sim::testing;

namespace {

World openSpace() {
  // A wall far away so that the lidar has something; the robot drives in open space.
  return handBuiltWorld({straightWall("w", {200, -10}, {200, 10})}, {}, {-30.0, 0.0});
}

}  // namespace

TEST(Robot, SpeedIsClampedAndAccelerationLimited) {
  SimulatorOptions o = exactOptions();
  Simulator sim(openSpace(), o);
  sim.setCommand({0.0, 5.0, 0.0});
  runFor(sim, 0.5);
  // Accelerating at 0.6 m/s^2 for 0.5 s covers 0.075 m (within one step of discretisation).
  EXPECT_NEAR(sim.groundTruth().robot.x(), 0.5 * 0.6 * 0.25, 0.004);
  runFor(sim, 4.5);
  const double x0 = sim.groundTruth().robot.x();
  runFor(sim, 1.0);
  EXPECT_NEAR(sim.groundTruth().robot.x() - x0, o.robot.max_linear, 1e-6);
  // Turning: clamped to max_angular.
  sim.setCommand({0.0, 0.0, 10.0});
  runFor(sim, 3.0);
  const double th0 = sim.groundTruth().robot.theta();
  runFor(sim, 0.5);
  EXPECT_NEAR(geometry::angleDiff(sim.groundTruth().robot.theta(), th0), 0.5 * o.robot.max_angular,
              1e-6);
}

TEST(Robot, StopsAtAWallAndReportsCollision) {
  World w = handBuiltWorld({straightWall("w", {2, -5}, {2, 5})});
  Simulator sim(w, exactOptions());
  sim.setCommand({0.0, 0.5, 0.0});
  const auto msgs = runFor(sim, 10.0);
  const auto truth = sim.groundTruth();
  EXPECT_TRUE(truth.robot_in_collision);
  EXPECT_LE(truth.robot.x(), 2.0 - 0.28 + 1e-9);
  EXPECT_GT(truth.robot.x(), 2.0 - 0.28 - 0.01);
  bool earlier_free = false;
  for (const auto& g : messagesOf<sensors::GroundTruth>(msgs))
    earlier_free |= !g.robot_in_collision;
  EXPECT_TRUE(earlier_free);
  // Backing away is allowed and clears the flag.
  sim.setCommand({0.0, -0.3, 0.0});
  runFor(sim, 2.0);
  EXPECT_FALSE(sim.groundTruth().robot_in_collision);
  EXPECT_LT(sim.groundTruth().robot.x(), 1.5);
}

TEST(Robot, StopsBeforeAPerson) {
  World w = handBuiltWorld({straightWall("w", {20, -5}, {20, 5})}, {}, {3.0, 0.0});
  Simulator sim(w, exactOptions());
  sim.setCommand({0.0, 0.5, 0.0});
  runFor(sim, 10.0);
  const auto truth = sim.groundTruth();
  EXPECT_TRUE(truth.robot_in_collision);
  const double gap = (truth.people.front().position - truth.robot.translation()).norm();
  EXPECT_GT(gap, 0.28 + 0.17);
  EXPECT_LT(gap, 0.28 + 0.23 + 0.01);
}

TEST(Robot, OdometryIsExactWithoutErrors) {
  World w = openSpace();
  w.robot_start = {1.0, 2.0, 0.7};
  Simulator sim(w, exactOptions());
  std::vector<sensors::Message> msgs;
  for (int k = 0; k < 10; ++k) {
    sim.setCommand({0.0, 0.6, 0.8 * ((k % 3) - 1)});
    auto part = runFor(sim, 1.0);
    msgs.insert(msgs.end(), part.begin(), part.end());
  }
  const auto odo = messagesOf<sensors::Odometry>(msgs);
  ASSERT_EQ(odo.size(), 500u);
  EXPECT_NEAR(odo.front().timestamp, 0.02, 1e-9);
  const geometry::Pose2 expected = w.robot_start.inverse() * sim.groundTruth().robot;
  EXPECT_NEAR(odo.back().pose.x(), expected.x(), 1e-9);
  EXPECT_NEAR(odo.back().pose.y(), expected.y(), 1e-9);
  EXPECT_NEAR(geometry::angleDiff(odo.back().pose.theta(), expected.theta()), 0.0, 1e-9);
  EXPECT_NEAR(odo.back().linear_velocity, 0.6, 1e-6);
}

TEST(Robot, OdometryErrorGrowsWithDistance) {
  SimulatorOptions o = exactOptions();
  o.odometry_error = OdometryErrorModel{};  // the default: systematic and random
  double err1 = 0.0, err8 = 0.0;
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    o.seed = seed;
    Simulator sim(openSpace(), o);
    sim.setCommand({0.0, 0.5, 0.0});
    auto msgs = runFor(sim, 2.0 + 0.6);  // about 1 m after the ramp
    auto odo = messagesOf<sensors::Odometry>(msgs).back();
    err1 += (odo.pose.translation() - sim.groundTruth().robot.translation()).norm();
    msgs = runFor(sim, 14.0);  // about 8 m in all
    odo = messagesOf<sensors::Odometry>(msgs).back();
    err8 += (odo.pose.translation() - sim.groundTruth().robot.translation()).norm();
    EXPECT_GT(std::abs(geometry::angleDiff(odo.pose.theta(), sim.groundTruth().robot.theta())),
              0.0);
  }
  EXPECT_GT(err1, 0.0);
  EXPECT_GT(err8, 3.0 * err1);
}

TEST(Robot, PeopleWaitInsteadOfWalkingThroughItThenWalkAround) {
  World w = handBuiltWorld({straightWall("w", {20, -5}, {20, 5})}, {}, {3.0, 0.0});
  Walk tour;
  tour.name = "towards the robot";
  tour.waypoints = {{{-3.0, 0.0}, 1.0, 0.0, {}}};
  w.tours.push_back(tour);
  Simulator sim(w, exactOptions());
  runFor(sim, 3.2);  // she reaches the robot after about 2.4 s and waits
  auto truth = sim.groundTruth();
  double gap = (truth.people.front().position - truth.robot.translation()).norm();
  EXPECT_GT(gap, 0.28 + 0.18);
  EXPECT_LT(gap, 1.0);
  // After a moment's patience she walks around it, never touching it, and goes on.
  double closest = 1e9;
  for (int k = 0; k < 150; ++k) {
    runFor(sim, 0.1);
    truth = sim.groundTruth();
    if (truth.people.empty()) break;
    closest = std::min(closest, (truth.people.front().position - truth.robot.translation()).norm());
  }
  EXPECT_GT(closest, 0.28 + 0.18);
  EXPECT_TRUE(sim.tourFinished());
}
