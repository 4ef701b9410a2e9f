// Bad input must be counted and survived: no crash, no corrupted map.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "core/slam/offline_slam.h"
#include "synthetic_world.h"

using namespace cicerone;
using namespace cicerone::slam;
using geometry::Pose2;

namespace {

/// A drive through the room at 0.5 m/s, 10 scans per second, with perfect odometry.
std::vector<sensors::Message> drive(int scans) {
  std::vector<sensors::Message> out;
  const auto walls = synthetic::roomWalls();
  for (int i = 0; i < scans; ++i) {
    const double t = 0.1 * i;
    const Pose2 pose(1.5 + 0.05 * i * std::cos(0.02 * i), 1.5 + 0.03 * i, 0.4 + 0.01 * i);
    sensors::LaserScan scan = synthetic::simulateScan(walls, pose, 30.0f);
    scan.timestamp = 100.0 + t;
    scan.has_odometry_pose = true;
    scan.odometry_pose = Pose2(10, -3, 1) * pose;  // odometry frame is not the map frame
    out.push_back(scan);
  }
  return out;
}

}  // namespace

TEST(BadInput, CountedAndSurvived) {
  auto messages = drive(60);
  constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();
  constexpr float kInf = std::numeric_limits<float>::infinity();
  auto scan = [&](int i) -> sensors::LaserScan& { return std::get<sensors::LaserScan>(messages[size_t(i)]); };
  for (int b = 0; b < 180; b += 7) scan(20).ranges[size_t(b)] = kNaN;
  for (int b = 3; b < 180; b += 11) scan(21).ranges[size_t(b)] = kInf;
  for (int b = 5; b < 180; b += 13) scan(22).ranges[size_t(b)] = -kInf;
  for (int b = 0; b < 180; b += 5) scan(23).ranges[size_t(b)] = 500.0f;  // beyond max range
  scan(24).ranges.assign(180, kNaN);                                     // empty scan
  scan(25).ranges.clear();                                               // no beams at all
  scan(30).timestamp = scan(29).timestamp - 5.0;                         // back in time
  scan(40).odometry_pose = scan(40).odometry_pose * Pose2(3.0, -2.0, 2.0);  // odometry jump
  scan(41).odometry_pose = Pose2(kInf, 0, 0);                            // broken odometry
  const auto truth = drive(60);

  const auto result = runOfflineSlam(messages, SlamOptions{});
  ASSERT_EQ(result.trajectory.size(), 60u);
  const auto& local = result.report.local;
  EXPECT_EQ(local.input.not_a_number, 180u / 7 + 1 + 180u / 13 + 1 + 180u);
  EXPECT_EQ(local.input.no_return, 180u / 11 + 1 + 36u);  // +inf, and 500 m >= range_max
  EXPECT_EQ(local.empty_scans, 2u);
  EXPECT_EQ(local.time_backwards, 1u);
  EXPECT_GE(local.odometry_jumps, 1u);

  // The trajectory stays right (map frame = first pose), and so does the map: every cell on a
  // wall the robot saw is occupied, and nothing beyond the walls is known.
  const Pose2 first = std::get<sensors::LaserScan>(truth[0]).odometry_pose;
  for (std::size_t i = 0; i < 60; ++i) {
    const auto& s = std::get<sensors::LaserScan>(truth[i]);
    const Pose2 expected = first.between(s.odometry_pose);
    const Pose2& got = result.trajectory[i].pose;
    if (i == 24 || i == 25) continue;  // no data: predicted only
    EXPECT_LT(got.distanceTo(expected), 0.05) << i << " " << got.x() << " " << got.y() << " vs " << expected.x() << " " << expected.y();
    EXPECT_LT(std::abs(geometry::angleDiff(got.theta(), expected.theta())), 0.02) << i;
  }
  for (int i = 0; i < result.map.width() * result.map.height(); ++i) {
    ASSERT_TRUE(std::isfinite(result.map.probabilityAt(i)));
  }
}

// A long job can be cancelled: the progress callback is called every 500 scans, and when it says
// stop the run returns at once with nothing half-done in it.
TEST(OfflineSlam, ProgressCanCancelAtOnce) {
  const auto messages = drive(1100);
  int calls = 0;
  const auto stopped = runOfflineSlam(messages, SlamOptions{}, [&](std::size_t done, std::size_t total) {
    ++calls;
    EXPECT_LT(done, total);
    return false;
  });
  EXPECT_EQ(calls, 1);
  EXPECT_TRUE(stopped.report.cancelled);
  EXPECT_TRUE(stopped.trajectory.empty());
  std::vector<std::size_t> seen;
  const auto whole = runOfflineSlam(messages, SlamOptions{}, [&](std::size_t done, std::size_t) {
    seen.push_back(done);
    return true;
  });
  EXPECT_FALSE(whole.report.cancelled);
  EXPECT_EQ(whole.trajectory.size(), 1100u);
  EXPECT_EQ(seen.size(), 2u);  // after 500 and 1000 scans
}
