#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <mutex>
#include <numbers>
#include <thread>

#include "core/pipeline/engine.h"
#include "core/pipeline/odometry_map_builder.h"

using namespace cicerone;
using namespace std::chrono_literals;

namespace {

sensors::LaserScan wallScan(double t, const geometry::Pose2& odom) {
  // A laser 1 m in front of a wall that is perpendicular to its x axis.
  sensors::LaserScan s;
  s.timestamp = t;
  s.angle_min = -float(std::numbers::pi / 4);
  s.angle_increment = float(std::numbers::pi / 180);
  s.range_max = 30.0f;
  for (int i = 0; i <= 90; ++i) s.ranges.push_back(float(1.0 / std::cos(s.angle(size_t(i)))));
  s.has_odometry_pose = true;
  s.odometry_pose = odom;
  return s;
}

}  // namespace

TEST(OdometryMapBuilder, PutsScanPointsWhereTheWallIs) {
  pipeline::OdometryMapBuilder b;
  const geometry::Pose2 odom(2.0, 3.0, std::numbers::pi / 2);  // facing +y
  b.addScan(wallScan(1.0, odom));
  ASSERT_GT(b.points().size(), 20u);
  b.points().view().forEach([](const Eigen::Vector2f& p) {
    EXPECT_NEAR(p.y(), 4.0f, 1e-4f);  // wall at y = 3 + 1
    EXPECT_LE(std::abs(p.x() - 2.0f), 1.0f + 1e-4f);
  });
  // The same scan again adds no new cells.
  const auto n = b.points().size();
  b.addScan(wallScan(1.1, odom));
  EXPECT_EQ(b.points().size(), n);
}

TEST(OdometryMapBuilder, SkipsInvalidBeams) {
  pipeline::OdometryMapBuilder b;
  auto s = wallScan(1.0, {});
  for (auto& r : s.ranges) r = std::numeric_limits<float>::quiet_NaN();
  s.ranges[10] = std::numeric_limits<float>::infinity();
  s.ranges[11] = 80.0f;  // beyond range_max
  b.addScan(s);
  EXPECT_EQ(b.points().size(), 0u);
}

TEST(Engine, ProcessesEverythingAndPublishesSnapshots) {
  pipeline::Engine engine;
  std::atomic<int> snapshots{0};
  engine.setSnapshotListener([&](pipeline::SnapshotPtr) { ++snapshots; });
  engine.start();
  for (int i = 0; i < 500; ++i) {
    const double t = 100.0 + 0.02 * i;
    const geometry::Pose2 pose(0.01 * i, 0.0, 0.0);
    engine.push(sensors::Odometry{t, pose, 0.5, 0.0});
    if (i % 5 == 0) engine.push(wallScan(t, pose));
  }
  engine.flush();
  const auto snap = engine.latestSnapshot();
  ASSERT_TRUE(snap);
  EXPECT_EQ(snap->stats.topics[0].count, 100u);
  EXPECT_EQ(snap->stats.topics[1].count, 500u);
  EXPECT_NEAR(snap->stats.topics[0].rate_hz, 10.0, 0.2);
  EXPECT_NEAR(snap->odometry_pose.x(), 4.99, 1e-9);
  EXPECT_GT(snap->map_points.size(), 100u);
  EXPECT_GT(snap->trajectory.size(), 200u);
  ASSERT_TRUE(snap->scan);
  EXPECT_DOUBLE_EQ(snap->scan->timestamp, 100.0 + 0.02 * 495);
  EXPECT_EQ(snap->stats.queues[0].dropped, 0u);
  engine.stop();
  EXPECT_GE(snapshots.load(), 1);
}

TEST(Engine, RejectsAndCountsInvalidMessages) {
  pipeline::Engine engine;
  engine.start();
  const double nan = std::numeric_limits<double>::quiet_NaN();
  engine.push(sensors::Odometry{1.0, geometry::Pose2(nan, 0.0, 0.0), 0.0, 0.0});
  engine.push(sensors::Odometry{nan, geometry::Pose2(), 0.0, 0.0});
  sensors::LaserScan empty;
  empty.timestamp = 1.0;
  engine.push(empty);
  engine.push(sensors::Odometry{1.0, geometry::Pose2(1, 2, 3), 0.0, 0.0});
  engine.flush();
  const auto st = engine.stats();
  EXPECT_EQ(st.messages, 4u);
  EXPECT_EQ(st.invalid_messages, 3u);
  EXPECT_NEAR(engine.latestSnapshot()->odometry_pose.x(), 1.0, 1e-12);
}

TEST(Engine, TeleopIsLimitedAndStopsWhenLetGoOrEmergency) {
  pipeline::EngineOptions opt;
  opt.limits.max_linear = 0.5;
  opt.limits.max_linear_accel = 100.0;
  opt.teleop_timeout_seconds = 0.2;
  pipeline::Engine engine(opt);
  std::mutex m;
  std::vector<sensors::VelocityCommand> cmds;
  engine.setCommandListener([&](const sensors::VelocityCommand& c) {
    std::lock_guard l(m);
    cmds.push_back(c);
  });
  engine.start();
  auto last = [&] {
    std::lock_guard l(m);
    return cmds.empty() ? sensors::VelocityCommand{} : cmds.back();
  };
  double t = 0.0;
  auto tick = [&] {
    engine.push(sensors::Odometry{t += 0.05, geometry::Pose2(), 0.0, 0.0});
    engine.flush();
  };
  engine.setTeleop(2.0, 0.0);
  tick();
  tick();
  EXPECT_DOUBLE_EQ(last().linear, 0.5);  // clamped to the limit
  std::this_thread::sleep_for(300ms);    // the curator let go of the key: request goes stale
  tick();
  EXPECT_DOUBLE_EQ(last().linear, 0.0);
  engine.setTeleop(0.3, 0.0);
  tick();
  tick();
  EXPECT_DOUBLE_EQ(last().linear, 0.3);
  engine.setEmergencyStop(true);
  EXPECT_DOUBLE_EQ(last().linear, 0.0);  // at once, before any new message
  engine.setTeleop(0.3, 0.0);
  tick();
  tick();
  EXPECT_DOUBLE_EQ(last().linear, 0.0);  // latched
  engine.setEmergencyStop(false);
  engine.setTeleop(0.3, 0.0);
  tick();
  tick();
  EXPECT_DOUBLE_EQ(last().linear, 0.3);
  engine.stop();
}

TEST(Engine, WatchdogStopsTheBaseWhenTheSourceGoesQuiet) {
  pipeline::EngineOptions opt;
  opt.limits.max_linear_accel = 100.0;
  opt.teleop_timeout_seconds = 10.0;
  pipeline::Engine engine(opt);
  std::mutex m;
  sensors::VelocityCommand lastc;
  engine.setCommandListener([&](const sensors::VelocityCommand& c) {
    std::lock_guard l(m);
    lastc = c;
  });
  engine.start();
  engine.setTeleop(0.4, 0.0);
  engine.push(sensors::Odometry{0.0, geometry::Pose2(), 0.0, 0.0});
  engine.push(sensors::Odometry{0.1, geometry::Pose2(), 0.0, 0.0});
  engine.flush();
  {
    std::lock_guard l(m);
    EXPECT_DOUBLE_EQ(lastc.linear, 0.4);
  }
  std::this_thread::sleep_for(800ms);
  std::lock_guard l(m);
  EXPECT_DOUBLE_EQ(lastc.linear, 0.0);
  engine.stop();
}
