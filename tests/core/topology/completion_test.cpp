// Map completion: routes through the SLAM grid, the plan back to the R-nodes, the driver that
// follows it past obstacles, and the R-node that hangs on where the robot arrived.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "core/geometry/segment.h"
#include "core/topology/completion_planner.h"
#include "core/topology/grid_route_planner.h"
#include "core/topology/hybrid_map_json.h"
#include "core/topology/route_driver.h"

using namespace cicerone;
using namespace cicerone::topology;

namespace {

/// Two 4 x 4 m rooms side by side ([0, 8] x [0, 4]) split by a wall at x = 4 with a door
/// y in [door_from, door_to] (none if equal); every cell inside seen free, walls occupied, the
/// rest unknown.
slam::ProbabilityGrid twoRooms(double door_from, double door_to) {
  slam::ProbabilityGrid grid(0.05, {4, 2});
  grid.growToInclude({-0.5, -0.5});
  grid.growToInclude({8.5, 4.5});
  grid.beginUpdate();
  const float occupied = 0.9f, free = 0.2f;
  for (double y = 0.025; y < 4.0; y += 0.05)
    for (double x = 0.025; x < 8.0; x += 0.05) {
      const bool outer = x < 0.05 || x > 7.95 || y < 0.05 || y > 3.95;
      const bool inner = std::abs(x - 4.0) < 0.05 && !(y > door_from && y < door_to);
      grid.applyLogOdds(grid.cellIndex({x, y}),
                        slam::ProbabilityGrid::logOddsValue(outer || inner ? occupied : free));
    }
  return grid;
}

std::vector<geometry::Segment2> twoRoomWalls(double door_from, double door_to) {
  std::vector<geometry::Segment2> w{
      {{0, 0}, {8, 0}}, {{8, 0}, {8, 4}}, {{8, 4}, {0, 4}}, {{0, 4}, {0, 0}}};
  w.push_back({{4, 0}, {4, door_from}});
  w.push_back({{4, door_to}, {4, 4}});
  return w;
}

/// A 180-degree scan (1 degree) of segments and round obstacles from a robot pose.
sensors::LaserScan scanAt(const geometry::Pose2& robot,
                          const std::vector<geometry::Segment2>& walls,
                          const std::vector<std::pair<Eigen::Vector2d, double>>& posts = {}) {
  sensors::LaserScan scan;
  scan.angle_min = float(-M_PI / 2);
  scan.angle_increment = float(M_PI / 180);
  scan.range_min = 0.02f;
  scan.range_max = 20.0f;
  for (int i = 0; i <= 180; ++i) {
    const double a = robot.theta() + scan.angle_min + i * scan.angle_increment;
    const Eigen::Vector2d o = robot.translation(), d(std::cos(a), std::sin(a));
    double best = 30.0;
    for (const auto& w : walls) {
      const Eigen::Vector2d e = w.b - w.a;
      const double den = d.x() * e.y() - d.y() * e.x();
      if (std::abs(den) < 1e-12) continue;
      const Eigen::Vector2d r = w.a - o;
      const double t = (r.x() * e.y() - r.y() * e.x()) / den,
                   u = (r.x() * d.y() - r.y() * d.x()) / den;
      if (t > 0 && u >= 0 && u <= 1) best = std::min(best, t);
    }
    for (const auto& [c, radius] : posts) {
      const Eigen::Vector2d oc = o - c;
      const double b = oc.dot(d), disc = b * b - (oc.squaredNorm() - radius * radius);
      if (disc >= 0 && -b - std::sqrt(disc) > 0) best = std::min(best, -b - std::sqrt(disc));
    }
    scan.ranges.push_back(float(best));
  }
  return scan;
}

struct DriveResult {
  bool arrived = false;
  double min_clearance = 1e9;  ///< m from the base's edge to the nearest obstacle
  double min_linear = 0.0;
  DriveState last = DriveState::Idle;
  double time = 0.0;
  Eigen::Vector2d end = Eigen::Vector2d::Zero();
  double min_x = 1e9;  ///< m, the westmost the base centre came
};

/// Drives a perfect unicycle with the driver's commands (20 Hz) until it arrives or gives up.
DriveResult drive(RouteDriver& driver, geometry::Pose2 robot,
                  const std::vector<geometry::Segment2>& walls,
                  const std::vector<std::pair<Eigen::Vector2d, double>>& posts,
                  double limit = 120.0) {
  DriveResult r;
  const double dt = 0.05, radius = 0.28;
  for (double t = 0; t < limit; t += dt) {
    const sensors::LaserScan scan = scanAt(robot, walls, posts);
    const sensors::VelocityCommand c = driver.update(t, robot, &scan);
    r.min_linear = std::min(r.min_linear, c.linear);
    r.last = driver.state();
    r.time = t;
    r.end = robot.translation();
    if (!driver.active()) break;
    const double th = robot.theta() + c.angular * dt;
    robot = geometry::Pose2(robot.x() + c.linear * dt * std::cos(th),
                            robot.y() + c.linear * dt * std::sin(th), th);
    r.min_x = std::min(r.min_x, robot.x());
    for (const auto& w : walls)
      r.min_clearance = std::min(r.min_clearance, w.distanceTo(robot.translation()) - radius);
    for (const auto& [c0, rad] : posts)
      r.min_clearance = std::min(r.min_clearance, (robot.translation() - c0).norm() - rad - radius);
  }
  r.arrived = r.last == DriveState::Arrived;
  return r;
}

}  // namespace

TEST(GridRoutePlanner, GoesThroughTheMiddleOfTheDoor) {
  const auto grid = twoRooms(1.4, 2.6);  // a 1.2 m door
  const GridRoutePlanner planner(grid);
  const auto route = planner.route({1.0, 0.8}, {7.0, 3.2});
  ASSERT_TRUE(route);
  EXPECT_EQ(route->front(), Eigen::Vector2d(1.0, 0.8));
  EXPECT_EQ(route->back(), Eigen::Vector2d(7.0, 3.2));
  for (const auto& p : *route)
    EXPECT_GE(planner.clearance(p), GridRouteOptions{}.min_clearance - 1e-6);
  // Where it crosses x = 4: near the door's middle (y = 2), not at a jamb.
  for (std::size_t k = 1; k < route->size(); ++k)
    if (((*route)[k - 1].x() - 4.0) * ((*route)[k].x() - 4.0) <= 0.0) {
      EXPECT_NEAR((*route)[k].y(), 2.0, 0.1);
    }
  double length = 0;
  for (std::size_t k = 1; k < route->size(); ++k) length += ((*route)[k] - (*route)[k - 1]).norm();
  EXPECT_LT(length, 1.25 * (std::hypot(3.0, 1.2) + std::hypot(3.0, 1.2)));
}

TEST(GridRoutePlanner, ADoorTooNarrowForTheBaseOrNoDoorGivesNoRoute) {
  EXPECT_FALSE(GridRoutePlanner(twoRooms(1.8, 2.4)).route({1.0, 2.0}, {7.0, 2.0})) << "0.6 m door";
  EXPECT_FALSE(GridRoutePlanner(twoRooms(2.0, 2.0)).route({1.0, 2.0}, {7.0, 2.0})) << "no door";
  EXPECT_TRUE(GridRoutePlanner(twoRooms(1.5, 2.5)).route({1.0, 2.0}, {7.0, 2.0})) << "1.0 m door";
}

TEST(GridRoutePlanner, NeverDrivesIntoTheUnknown) {
  auto grid = twoRooms(1.4, 2.6);
  // The far room was never seen: a fresh grid knows only the near room.
  slam::ProbabilityGrid half(0.05, {4, 2});
  half.growToInclude({-0.5, -0.5});
  half.growToInclude({8.5, 4.5});
  half.beginUpdate();
  for (int y = 0; y < grid.height(); ++y)
    for (int x = 0; x < grid.width(); ++x)
      if (grid.isKnown({x, y}) && grid.cellCenter({x, y}).x() < 4.2)
        half.applyLogOdds({x, y}, slam::ProbabilityGrid::logOddsValue(grid.probability({x, y})));
  EXPECT_FALSE(GridRoutePlanner(half).route({1.0, 2.0}, {7.0, 2.0}));
  EXPECT_TRUE(GridRoutePlanner(half).route({1.0, 2.0}, {3.0, 3.0}));
}

TEST(GridRoutePlanner, AStartBesideAWallIsJoinedToTheFreeSpace) {
  const GridRoutePlanner planner(twoRooms(1.4, 2.6));
  EXPECT_LT(planner.clearance({0.3, 2.0}), GridRouteOptions{}.min_clearance);
  EXPECT_TRUE(planner.route({0.3, 2.0}, {3.0, 2.0})) << "0.3 m from the wall: within the escape";
}

namespace {

/// A straight path east along y = 0 with R-nodes every 2 m and a U-node at 5 m.
HybridMap straightSession(std::vector<geometry::Pose2>& trajectory) {
  trajectory.clear();
  for (int k = 0; k <= 100; ++k) trajectory.emplace_back(0.1 * k, 0.0, 0.0);
  HybridMap map;
  for (int key : {0, 20, 40, 50, 60, 80}) {
    Node n;
    n.type = key == 50 ? NodeType::User : NodeType::Robot;
    n.anchor.key = key;
    n.created = key;
    map.addNode(n);
  }
  map.updatePoses(
      [&](int key) -> std::optional<geometry::Pose2> { return trajectory[std::size_t(key)]; });
  return map;
}

}  // namespace

TEST(CompletionPlanner, VisitsTheRNodesWithoutViewsNearestFirstAndNeverAUNode) {
  std::vector<geometry::Pose2> trajectory;
  HybridMap map = straightSession(trajectory);
  // The R-node at 4 m already has its look-around.
  auto views = std::make_shared<NodeViews>();
  views->complete = true;
  ASSERT_TRUE(map.setViews(3, views));
  const CompletionPlan plan = planCompletion(map, trajectory, nullptr);
  std::vector<int> order;
  for (const auto& s : plan.stops) order.push_back(s.node_id);
  EXPECT_EQ(order, (std::vector<int>{6, 5, 2, 1})) << "8 m, 6 m, 2 m, 0 m: back along the path";
  for (const auto& s : plan.stops) {
    EXPECT_FALSE(s.on_grid);
    EXPECT_EQ(s.route.back(), map.find(s.node_id)->pose.translation());
    EXPECT_EQ(s.route.size(), 1u) << "a straight path simplifies to its end";
  }
  EXPECT_NEAR(plan.stops[0].length, 2.0, 1e-9);
  EXPECT_NEAR(plan.length, 10.0, 1e-9);
}

TEST(CompletionPlanner, WithAGridTheLegsArePlannedThroughTheRooms) {
  const auto grid = twoRooms(1.4, 2.6);
  // The robot went from the left room to the right one the long way (a loop), and stands at
  // (7, 1); one R-node was made at (1, 1).
  std::vector<geometry::Pose2> trajectory{{1, 1, 0}, {2, 3, 0}, {4, 2, 0}, {6, 3.2, 0}, {7, 1, 0}};
  HybridMap map;
  Node n;
  n.type = NodeType::Robot;
  n.anchor.key = 0;
  map.addNode(n);
  map.updatePoses(
      [&](int key) -> std::optional<geometry::Pose2> { return trajectory[std::size_t(key)]; });
  const CompletionPlan plan = planCompletion(map, trajectory, &grid);
  ASSERT_EQ(plan.stops.size(), 1u);
  EXPECT_TRUE(plan.stops[0].on_grid);
  EXPECT_LT(plan.stops[0].length, 7.5) << "through the door, not back along the loop";
  EXPECT_EQ(plan.stops[0].route.back(), Eigen::Vector2d(1, 1));
}

TEST(SimplifyPolyline, KeepsTheCornersAndDropsTheRest) {
  std::vector<Eigen::Vector2d> p;
  for (int k = 0; k <= 10; ++k) p.emplace_back(0.1 * k, 0.0);
  for (int k = 1; k <= 10; ++k) p.emplace_back(1.0, 0.1 * k);
  const auto s = simplifyPolyline(p, 0.01);
  ASSERT_EQ(s.size(), 3u);
  EXPECT_EQ(s[1], Eigen::Vector2d(1.0, 0.0));
}

TEST(RouteDriver, FollowsARouteThroughADoorAndStopsOnTheGoal) {
  const auto walls = twoRoomWalls(1.4, 2.6);
  const GridRoutePlanner planner(twoRooms(1.4, 2.6));
  const auto route = planner.route({1.0, 0.8}, {7.0, 3.2});
  ASSERT_TRUE(route);
  RouteDriver driver;
  driver.start({1.0, 0.8}, *route, 0.0);
  const DriveResult r = drive(driver, {1.0, 0.8, 0.0}, walls, {});
  EXPECT_TRUE(r.arrived) << driveStateName(r.last) << " at t " << r.time;
  EXPECT_GT(r.min_clearance, 0.05);
  EXPECT_GE(r.min_linear, 0.0) << "never reverses";
}

TEST(RouteDriver, GoesRoundAPostStandingOnTheRoute) {
  const auto walls = twoRoomWalls(1.4, 2.6);
  const std::vector<std::pair<Eigen::Vector2d, double>> post{{{2.0, 2.0}, 0.15}};
  RouteDriver driver;
  driver.start({0.8, 2.0}, {{3.4, 2.0}}, 0.0);  // straight through the post
  const DriveResult r = drive(driver, {0.8, 2.0, 0.0}, walls, post);
  EXPECT_TRUE(r.arrived) << driveStateName(r.last) << " at t " << r.time << " at "
                         << r.end.transpose();
  EXPECT_GT(r.min_clearance, 0.05) << "the post is passed, not touched";
}

TEST(RouteDriver, StandsBeforeABlockedWayAndGivesUpAfterTheTimeout) {
  const auto walls = twoRoomWalls(2.0, 2.0);  // no door
  RouteDriverOptions options;
  options.blocked_timeout = 5.0;
  options.no_progress_timeout = 10.0;  // it slides along the wall looking for a way
  RouteDriver driver(options);
  driver.start({3.0, 2.0}, {{5.0, 2.0}}, 0.0);
  const DriveResult r = drive(driver, {3.0, 2.0, 0.0}, walls, {}, 30.0);
  EXPECT_EQ(r.last, DriveState::GaveUp);
  EXPECT_GT(r.min_clearance, 0.1) << "stopped short of the wall";
  EXPECT_GT(r.time, 5.0);
  EXPECT_LT(r.time, 20.0) << "10 s without progress (sliding along the wall), 5 s blocked";
}

namespace {

/// The route from (0.8, 2) east to (3.4, 2) in the two rooms, past a visitor standing beside it
/// whose legs the scan sees. The driver is handed `told` (map frame) as the people round it,
/// or nothing. The closest the base (0.28 m) came to her body, a disc of `body` round `her`.
double closestToHerBody(const Eigen::Vector2d& her, double body,
                        const std::vector<std::pair<Eigen::Vector2d, double>>& legs,
                        const std::vector<Eigen::Vector2d>& told) {
  const auto walls = twoRoomWalls(1.4, 2.6);
  RouteDriver driver;
  driver.start({0.8, 2.0}, {{3.4, 2.0}}, 0.0);
  double closest = 1e9;
  geometry::Pose2 robot(0.8, 2.0, 0.0);
  const double dt = 0.05;
  for (double t = 0.0; t < 60.0 && driver.state() != DriveState::Arrived; t += dt) {
    const auto scan = scanAt(robot, walls, legs);
    if (!told.empty()) {
      std::vector<Eigen::Vector2d> in_base;
      for (const auto& p : told) in_base.push_back(robot.inverse() * p);
      driver.setPeople(std::move(in_base));
    }
    const auto c = driver.update(t, robot, &scan);
    if (!driver.active()) break;
    const double th = robot.theta() + c.angular * dt;
    robot = geometry::Pose2(robot.x() + c.linear * dt * std::cos(th), robot.y() + c.linear * dt * std::sin(th), th);
    closest = std::min(closest, (robot.translation() - her).norm() - 0.28 - body);
  }
  EXPECT_EQ(driver.state(), DriveState::Arrived);
  return closest;
}

}  // namespace

// A visitor stands beside the route: the laser sees her legs (two 6 cm posts 0.2 m apart),
// not her body. With her centre handed over, the robot keeps her body out of its way; the legs
// alone would let it pass her body within a few centimetres.
TEST(RouteDriver, KeepsClearOfAPersonsBodyNotOnlyHerLegs) {
  const Eigen::Vector2d her(2.0, 2.42);  // her body reaches 2.17: 0.17 m beside the route
  const std::vector<std::pair<Eigen::Vector2d, double>> legs{{{2.0, 2.32}, 0.06}, {{2.0, 2.52}, 0.06}};
  const double legs_only = closestToHerBody(her, 0.25, legs, {}),
               with_body = closestToHerBody(her, 0.25, legs, {her});
  std::printf("closest to her body: %.3f m from the legs alone, %.3f m told where she is\n", legs_only, with_body);
  EXPECT_GT(with_body, 0.05);
  EXPECT_LT(legs_only, with_body);
}

// The tracker's estimate of someone standing against the base can be far off (session 18: 0.65 m
// in a guided tour's completion drive) while her legs are in the scan. The engine hands the
// driver every leg that is not clutter as well: a visitor standing sideways beside the route,
// her body 2 cm into the way the base sweeps, her legs outside it (so the scan alone lets the
// base drive into her body), is kept clear of when only her legs are handed over.
TEST(RouteDriver, HandedOnlyHerLegsItStillKeepsClearOfHerBody) {
  const Eigen::Vector2d her(2.0, 1.54);  // body radius 0.2: reaches y 1.74, the base's side 1.72
  const std::vector<std::pair<Eigen::Vector2d, double>> legs{{{1.9, 1.54}, 0.06}, {{2.1, 1.54}, 0.06}};
  const double scan_only = closestToHerBody(her, 0.2, legs, {}),
               legs_told = closestToHerBody(her, 0.2, legs, {legs[0].first, legs[1].first});
  std::printf("closest to her body: %.3f m from the scan alone, %.3f m told where her legs are\n", scan_only,
              legs_told);
  EXPECT_LT(scan_only, 0.0) << "the scan alone: it drives into her body";
  EXPECT_GT(legs_told, 0.05);
}

// The museum's guided tour, seed 1 (session 16): after a look-around in the door between
// rooms A and B the robot faced back into room A, with the way on behind it, into room B and
// round the jamb. The widest detour (143 degrees) off that unseen way was free, so it drove
// off into room A along the wall, the route's nearest point sliding along beside it behind
// the wall, and stuck in room A's corner. A way behind the robot is turned to first.
TEST(RouteDriver, TurnsToAWayBehindItBeforeDrivingOff) {
  const auto walls = twoRoomWalls(1.4, 2.6);
  // In the door, facing the west room at headings round west; the way on is east, then round
  // the south jamb into the east room.
  for (double y : {1.95, 2.05, 2.2})
    for (double heading = 2.2; heading <= 4.1; heading += 0.1) {
      RouteDriver driver;
      const geometry::Pose2 start(4.01, y, heading);
      driver.start(start.translation(), {{4.3, 2.0}, {4.55, 1.75}, {4.6, 1.3}, {4.8, 1.05}, {5.6, 1.0}}, 0.0);
      const DriveResult r = drive(driver, start, walls, {});
      EXPECT_TRUE(r.arrived) << "from y " << y << " heading " << heading << ": "
                             << driveStateName(r.last) << " at t " << r.time << " at " << r.end.transpose();
      EXPECT_GT(r.min_x, 3.85) << "from y " << y << " heading " << heading << ": drove into the west room";
      EXPECT_GT(r.min_clearance, 0.05);
    }
}

TEST(RouteDriver, BlindItStands) {
  RouteDriver driver;
  driver.start({0, 0}, {{2, 0}}, 0.0);
  const auto c = driver.update(0.0, {0, 0, 0}, nullptr);
  EXPECT_EQ(c.linear, 0.0);
  EXPECT_EQ(c.angular, 0.0);
}

TEST(CompletionNodes, OnlyARNodeIsReanchoredAndTheVisitSurvivesJson) {
  std::vector<geometry::Pose2> trajectory;
  HybridMap map = straightSession(trajectory);
  EXPECT_FALSE(map.reanchorRobotNode(4, {7, {}}, 123.0)) << "node 4 is the curator's U-node";
  ASSERT_TRUE(map.reanchorRobotNode(2, {23, geometry::Pose2(0.01, 0.02, 0.1)}, 123.0));
  map.updatePoses(
      [&](int key) -> std::optional<geometry::Pose2> { return trajectory[std::size_t(key)]; });
  const Node* n = map.find(2);
  EXPECT_NEAR(n->pose.x(), 2.31, 1e-9);
  EXPECT_NEAR(n->pose.y(), 0.02, 1e-9);
  ASSERT_TRUE(n->revisited);
  EXPECT_EQ(*n->revisited, 123.0);
  auto back = hybridMapFromJson(hybridMapToJson(map), "test.json");
  ASSERT_TRUE(back) << back.error().message;
  ASSERT_TRUE(back->map.find(2)->revisited);
  EXPECT_EQ(*back->map.find(2)->revisited, 123.0);
  EXPECT_FALSE(back->map.find(1)->revisited);
}
