// The shipped worlds' walks must keep people clear of walls and furniture. The footprints here are
// computed from each obstacle's pose and size alone (the full extent, not the legs), independently
// of the simulator's own geometry.
#include <gtest/gtest.h>

#include <cmath>

#include "core/geometry/segment.h"
#include "sim_test_util.h"

using namespace cicerone;
using namespace cicerone::sim;
using namespace cicerone::sim::testing;

namespace {

constexpr double kClearance = 0.25;

double obstacleDistance(const Obstacle& o, const Eigen::Vector2d& p) {
  const Eigen::Vector2d local = o.pose.inverse() * p;
  if (o.kind == Obstacle::Kind::Pillar) return local.norm() - 0.5 * o.size.x();
  const Eigen::Vector2d q = (local.cwiseAbs() - 0.5 * o.size).cwiseMax(0.0);
  return q.norm();
}

double worldDistance(const World& w, const Eigen::Vector2d& p) {
  double d = 1e9;
  for (const Wall& wall : w.walls) {
    for (size_t i = 0; i + 1 < wall.polyline.size(); ++i) {
      d = std::min(d, geometry::Segment2{wall.polyline[i], wall.polyline[i + 1]}.distanceTo(p));
    }
  }
  for (const Obstacle& o : w.obstacles) d = std::min(d, obstacleDistance(o, p));
  return d;
}

void checkWalk(const World& w, const std::string& label, std::vector<Eigen::Vector2d> pts,
               bool loop) {
  if (loop) pts.push_back(pts.front());
  for (size_t i = 0; i + 1 < pts.size(); ++i) {
    const double len = (pts[i + 1] - pts[i]).norm();
    const int n = std::max(1, int(std::ceil(len / 0.02)));
    double worst = 1e9;
    for (int k = 0; k <= n; ++k) {
      worst = std::min(worst, worldDistance(w, pts[i] + (pts[i + 1] - pts[i]) * (double(k) / n)));
    }
    EXPECT_GE(worst, kClearance) << w.name << ": " << label << " segment " << i;
  }
}

void checkWorld(const std::string& file) {
  const auto r = loadWorld(worldPath(file));
  ASSERT_TRUE(r.ok()) << r.error().message;
  const World& w = r.value();
  for (const Walk& t : w.tours) {
    std::vector<Eigen::Vector2d> pts{w.curator_start};
    for (const Waypoint& wp : t.waypoints) pts.push_back(wp.position);
    checkWalk(w, "tour " + t.name, pts, t.loop);
  }
  for (const Walk& v : w.visitors) {
    std::vector<Eigen::Vector2d> pts;
    for (const Waypoint& wp : v.waypoints) pts.push_back(wp.position);
    checkWalk(w, "visitor " + v.name, pts, v.loop);
  }
  // The robot starts in free space with the curator about 0.9 m in front of it: inside the 1 m
  // zone in front of the robot where FOLLOW picks up the person to follow.
  const RobotModel robot;
  EXPECT_GE(worldDistance(w, w.robot_start.translation()), robot.radius + 0.2);
  const Eigen::Vector2d ahead = w.robot_start * Eigen::Vector2d(0.9, 0.0);
  EXPECT_LT((w.curator_start - ahead).norm(), 0.3);
}

}  // namespace

TEST(TourClearance, MuseumWalksKeepClearOfWallsAndObstacles) { checkWorld("museum.json"); }
TEST(TourClearance, CorridorWalksKeepClearOfWalls) { checkWorld("corridor.json"); }
TEST(TourClearance, LoopWalksKeepClearOfWallsAndObstacles) { checkWorld("loop.json"); }

TEST(TourClearance, PeopleNeverEnterWallsWhileWalking) {
  // The walkers themselves (legs included) over the main tour and the visitors' loops.
  auto r = loadWorld(worldPath("museum.json"));
  ASSERT_TRUE(r.ok());
  const World world = r.value();
  SimulatorOptions o;
  o.camera.enabled = false;
  o.lidar.rate_hz = 0.0;
  Simulator sim(std::move(r.value()), o);
  double worst = 1e9;
  for (int k = 0; k < 3000 && !sim.tourFinished(); ++k) {
    runFor(sim, 0.1);
    for (const auto& p : sim.groundTruth().people) {
      for (const Eigen::Vector2d& leg : {p.left_leg, p.right_leg}) {
        const double gap = worldDistance(world, leg) - 0.07;
        EXPECT_GT(gap, 0.0) << "person " << p.id << " at (" << p.position.x() << ", "
                            << p.position.y() << "), t = " << sim.time() << " s";
        worst = std::min(worst, gap);
      }
    }
  }
  EXPECT_TRUE(sim.tourFinished()) << "the curator at (" << sim.groundTruth().people.front().position.x()
                                 << ", " << sim.groundTruth().people.front().position.y() << ")";
  EXPECT_GT(worst, 0.0);
}
