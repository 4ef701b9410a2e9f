// R-node placement on analytic paths: straight stretches, sharp turns, turns in place.
#include <gtest/gtest.h>

#include <cmath>

#include "core/topology/dump_recorder.h"
#include "core/topology/r_node_planner.h"

using namespace cicerone;
using namespace cicerone::topology;

namespace {

/// Drives a polyline of (x, y) corners with the heading along each leg, turning in place at
/// the corners, and returns the dump points a DumpRecorder takes (0.3 m / 10°).
std::vector<DumpPoint> drive(const std::vector<Eigen::Vector2d>& corners) {
  DumpRecorder recorder;
  double t = 0.0;
  double heading = std::atan2(corners[1].y() - corners[0].y(), corners[1].x() - corners[0].x());
  for (size_t c = 0; c + 1 < corners.size(); ++c) {
    const Eigen::Vector2d a = corners[c], b = corners[c + 1];
    const double target = std::atan2(b.y() - a.y(), b.x() - a.x());
    // Turn in place in 2° steps.
    while (std::abs(geometry::wrapAngle(target - heading)) > 1e-9) {
      const double step = std::clamp(geometry::wrapAngle(target - heading), -0.035, 0.035);
      heading = geometry::wrapAngle(heading + step);
      recorder.offer(t += 0.1, geometry::Pose2(a.x(), a.y(), heading));
    }
    const double length = (b - a).norm();
    for (double s = 0.0; s <= length + 1e-9; s += 0.05) {
      const Eigen::Vector2d p = a + (b - a) * (std::min(s, length) / length);
      recorder.offer(t += 0.1, geometry::Pose2(p.x(), p.y(), heading));
    }
  }
  const auto& last = corners.back();
  recorder.dumpNow(t + 0.1, geometry::Pose2(last.x(), last.y(), heading));
  return recorder.dumps();
}

std::vector<double> spacings(const std::vector<DumpPoint>& path, const std::vector<int>& nodes) {
  std::vector<double> out;
  double previous = path.front().path_length;
  for (int k : nodes) {
    out.push_back(path[k].path_length - previous);
    previous = path[k].path_length;
  }
  out.push_back(path.back().path_length - previous);
  return out;
}

}  // namespace

TEST(DumpRecorder, DumpsEveryThirtyCentimetresAndTenDegrees) {
  const auto dumps = drive({{0, 0}, {3, 0}});
  // 3 m straight: a dump at the start, then every 0.30 m (within one 5 cm step), and the end.
  ASSERT_GE(dumps.size(), 10u);
  for (size_t i = 1; i + 1 < dumps.size(); ++i) {
    const double d = dumps[i].path_length - dumps[i - 1].path_length;
    EXPECT_GE(d, 0.3 - 1e-9);
    EXPECT_LT(d, 0.35 + 1e-9);
  }
  // A 90° turn in place in 2° steps: a dump at every 10° of it, so 8 at the corner (at 10°,
  // 20°, ... 80°; the last 10° end with the first 5 cm north, a dump by turn there too).
  const auto turn = drive({{0, 0}, {1, 0}, {1, 1}});
  int at_corner = 0;
  for (const auto& d : turn)
    if (d.odometry_pose.x() == 1.0 && d.odometry_pose.y() == 0.0 && d.odometry_pose.theta() > 0.0) ++at_corner;
  EXPECT_EQ(at_corner, 8);
}

TEST(DumpRecorder, TurningOnTheSpotAddsNoPath) {
  // A full turn in place with odometry's slip jitter (a few millimetres of x, y per message,
  // as the simulator's and a real base's odometry give): summed message to message it made
  // over a metre of path, and R-nodes were spaced by path the robot never drove.
  DumpRecorder recorder;
  std::uint32_t noise = 12345;
  auto jitter = [&] {
    noise = noise * 1664525u + 1013904223u;
    return 0.004 * (double(noise >> 8) / double(1u << 24) - 0.5);
  };
  for (int k = 0; k <= 600; ++k) {
    recorder.offer(0.02 * k, geometry::Pose2(1.0 + jitter(), 2.0 + jitter(), 6.2832 * k / 600.0));
  }
  ASSERT_FALSE(recorder.dumps().empty());
  EXPECT_LT(recorder.dumps().back().path_length, 0.05);
  // And a straight drive still measures its length.
  for (int k = 1; k <= 300; ++k) recorder.offer(12.0 + 0.02 * k, geometry::Pose2(1.0 + 0.01 * k, 2.0, 0.0));
  const DumpPoint& last = recorder.dumps().back();
  EXPECT_GT(last.odometry_pose.x(), 3.5);
  EXPECT_NEAR(last.path_length, last.odometry_pose.x() - 1.0, 0.03);
}

TEST(RNodePlanner, PartsKeepStretchesBetweenTwoAndThreeMetres) {
  EXPECT_EQ(partsFor(1.5), 1);   // too short for a node
  EXPECT_EQ(partsFor(2.5), 1);
  EXPECT_EQ(partsFor(5.0), 2);   // 2.5 + 2.5
  EXPECT_EQ(partsFor(6.0), 2);   // 3 + 3 (or 3 × 2): inside the band either way
  EXPECT_EQ(partsFor(10.0), 4);  // 2.5 each
  for (double length = 4.0; length < 40.0; length += 0.37) {
    const double part = length / partsFor(length);
    EXPECT_GE(part, 2.0 - 1e-9) << length;
    EXPECT_LE(part, 3.0 + 1e-9) << length;
  }
  // 3–4 m cannot be split into 2–3 m parts: the nearest is chosen (3.5 → one part of 3.5 m
  // misses by 0.5, two of 1.75 m by 0.25).
  EXPECT_EQ(partsFor(3.5), 2);
}

TEST(RNodePlanner, StraightPathIsDividedEqually) {
  const auto path = drive({{0, 0}, {10, 0}});
  EXPECT_TRUE(findTurns(path).empty());
  const auto nodes = placeRobotNodes(path);
  ASSERT_EQ(nodes.size(), 3u);  // 10 m in four parts of 2.5 m
  for (double s : spacings(path, nodes)) EXPECT_NEAR(s, 2.5, 0.2);
}

TEST(RNodePlanner, ANodeAtEverySharpTurnAndNoneAtGentleOnes) {
  // An L: 6 m east, turn 90° left, 6 m north. Then a 15° kink that is no turn.
  const auto path = drive({{0, 0}, {6, 0}, {6, 6}, {6 + 6 * std::sin(0.26), 6 + 6 * std::cos(0.26)}});
  const auto turns = findTurns(path);
  ASSERT_EQ(turns.size(), 1u);
  EXPECT_NEAR(path[turns[0]].odometry_pose.x(), 6.0, 0.05);
  EXPECT_NEAR(path[turns[0]].odometry_pose.y(), 0.0, 0.05);
  const auto nodes = placeRobotNodes(path);
  EXPECT_NE(std::find(nodes.begin(), nodes.end(), turns[0]), nodes.end());
  for (double s : spacings(path, nodes)) {
    EXPECT_GE(s, 2.0 - 0.2);
    EXPECT_LE(s, 3.0 + 0.2);
  }
}

TEST(RNodePlanner, ShortPathGetsNoNode) {
  const auto path = drive({{0, 0}, {1.5, 0}});
  EXPECT_TRUE(placeRobotNodes(path).empty());
}

// Odometry's heading slips in a bend: it says the path turned 24° where the SLAM trajectory
// says 16°. On the map poses there is no turn node; on odometry there would be one.
TEST(RNodePlanner, TurnsAreJudgedOnTheSlamTrajectoryWhenThereIsOne) {
  // A straight 4 m drive east; odometry's heading creeps up by 24° over the middle metre, the
  // trajectory's by 16°. Each dump hangs on its own trajectory key, relative pose identity.
  std::vector<DumpPoint> path;
  std::vector<geometry::Pose2> trajectory;
  for (int k = 0; k <= 40; ++k) {
    const double x = 0.1 * k;
    const double bend = std::clamp((x - 1.5) / 1.0, 0.0, 1.0);
    DumpPoint d;
    d.index = k;
    d.timestamp = 0.1 * k;
    d.path_length = x;
    d.odometry_pose = geometry::Pose2(x, 0.0, bend * 24.0 * M_PI / 180.0);
    d.anchor.key = k;
    trajectory.emplace_back(x, 0.0, bend * 16.0 * M_PI / 180.0);
    path.push_back(d);
  }
  EXPECT_EQ(findTurns(path).size(), 1u) << "odometry's 24 degrees";
  // The newest dumps are not on the published trajectory yet: they follow odometry from the
  // last one that is.
  resolveMapPoses(path, [&](int key) -> std::optional<geometry::Pose2> {
    if (key > 35) return std::nullopt;
    return trajectory[size_t(key)];
  });
  for (const auto& d : path) ASSERT_TRUE(d.map_pose);
  EXPECT_NEAR(path[38].map_pose->theta(), 16.0 * M_PI / 180.0, 1e-9);
  // Odometry's 0.3 m from dump 35 to 38 (straight east, while its heading already read 24°)
  // seen from the trajectory's pose at 35 (16°): 8° right of east.
  EXPECT_NEAR(path[38].map_pose->x(), 3.5 + 0.3 * std::cos(8.0 * M_PI / 180.0), 1e-9);
  EXPECT_NEAR(path[38].map_pose->y(), -0.3 * std::sin(8.0 * M_PI / 180.0), 1e-9);
  EXPECT_TRUE(findTurns(path).empty()) << "the trajectory's 16 degrees";
  // Without any trajectory (no SLAM yet) nothing changes.
  std::vector<DumpPoint> plain = path;
  for (auto& d : plain) d.map_pose.reset();
  resolveMapPoses(plain, [](int) -> std::optional<geometry::Pose2> { return std::nullopt; });
  for (const auto& d : plain) EXPECT_FALSE(d.map_pose);
}
