#include <gtest/gtest.h>

#include <cmath>

#include "core/sim/person_walker.h"
#include "sim_test_util.h"

using namespace cicerone;
using namespace cicerone::sim;
using namespace cicerone::sim::testing;

namespace {

/// Scan points (map frame) within `radius` of c.
std::vector<Eigen::Vector2d> pointsNear(const sensors::LaserScan& s,
                                        const geometry::Pose2& T_map_base, const Eigen::Vector2d& c,
                                        double radius) {
  std::vector<Eigen::Vector2d> out;
  const geometry::Pose2 T_map_laser = T_map_base * s.T_base_laser;
  for (size_t i = 0; i < s.ranges.size(); ++i) {
    if (!s.isValid(i)) continue;
    const Eigen::Vector2d p = T_map_laser * Eigen::Vector2d(s.point(i).cast<double>());
    if ((p - c).norm() < radius) out.push_back(p);
  }
  return out;
}

double chordWidth(const std::vector<Eigen::Vector2d>& pts) {
  double w = 0.0;
  for (const auto& a : pts) {
    for (const auto& b : pts) w = std::max(w, (a - b).norm());
  }
  return w;
}

}  // namespace

TEST(Legs, StandingPersonShowsTwoLegArcs) {
  // The curator stands 2 m ahead with no tour, facing away: her legs side by side across the view.
  World w = handBuiltWorld({straightWall("w", {8, -10}, {8, 10})}, {}, {2.15, 0.0});
  SimulatorOptions o = exactOptions();
  o.lidar.range_noise_sigma = 0.005;
  for (std::uint64_t seed : {1u, 2u, 3u}) {
    o.seed = seed;
    Simulator sim(w, o);
    const auto scans = messagesOf<sensors::LaserScan>(runFor(sim, 1.0));
    ASSERT_FALSE(scans.empty());
    const auto truth = sim.groundTruth();
    ASSERT_EQ(truth.people.size(), 1u);
    const auto& person = truth.people.front();
    EXPECT_TRUE(person.is_curator);
    const double separation = (person.left_leg - person.right_leg).norm();
    EXPECT_GE(separation, 0.19);
    EXPECT_LE(separation, 0.31);
    std::vector<Eigen::Vector2d> centroids;
    for (const Eigen::Vector2d& leg : {person.left_leg, person.right_leg}) {
      const auto pts = pointsNear(scans.back(), truth.robot, leg, 0.1);
      ASSERT_GE(pts.size(), 4u) << "seed " << seed;
      const double width = chordWidth(pts);
      // The visible half of a 0.10-0.14 m leg, less up to one beam spacing (1.7 cm at 2 m).
      EXPECT_GE(width, 0.075) << "seed " << seed;
      EXPECT_LE(width, 0.15) << "seed " << seed;
      Eigen::Vector2d c = Eigen::Vector2d::Zero();
      for (const auto& p : pts) {
        EXPECT_GE((p - leg).norm(), 0.035);  // on the surface, not at the centre
        EXPECT_LE((p - leg).norm(), 0.09);
        c += p;
      }
      centroids.push_back(c / double(pts.size()));
    }
    EXPECT_NEAR((centroids[0] - centroids[1]).norm(), separation, 0.04);
    // Nothing else between the robot and the wall.
    EXPECT_EQ(pointsNear(scans.back(), truth.robot, {2.15, 0.0}, 0.6).size(),
              pointsNear(scans.back(), truth.robot, person.left_leg, 0.1).size() +
                  pointsNear(scans.back(), truth.robot, person.right_leg, 0.1).size());
  }
}

TEST(Legs, WalkingGaitKeepsOneLegPlanted) {
  World w = handBuiltWorld({straightWall("w", {30, -10}, {30, 10})}, {}, {1.0, 3.0});
  Walk tour;
  tour.name = "line";
  tour.waypoints = {{{20.0, 3.0}, 1.0, 0.0, {}}};
  w.tours.push_back(tour);
  Simulator sim(w, exactOptions());
  runFor(sim, 3.0);  // up to speed
  auto prev = sim.groundTruth().people.front();
  int planted = 0, samples = 0;
  double max_spread = 0.0;
  for (int k = 0; k < 600; ++k) {
    runFor(sim, 0.02);
    const auto now = sim.groundTruth().people.front();
    const double dl = (now.left_leg - prev.left_leg).norm(),
                 dr = (now.right_leg - prev.right_leg).norm();
    if (std::min(dl, dr) < 1e-3) ++planted;
    ++samples;
    max_spread = std::max(max_spread, std::abs(now.left_leg.x() - now.right_leg.x()));
    EXPECT_NEAR(now.velocity.norm(), 1.0, 0.05);
    prev = now;
    if (now.position.x() > 18.0) break;
  }
  EXPECT_GT(planted, samples * 85 / 100);  // one leg stands still but for the swap instants
  EXPECT_GT(max_spread, 0.55);             // step length 0.6-0.7 m at 1 m/s
  EXPECT_LT(max_spread, 0.80);
}

TEST(Legs, TourEndsAndCuratorStandsWithLegsTogether) {
  World w = handBuiltWorld({straightWall("w", {30, -10}, {30, 10})}, {}, {1.0, 3.0});
  Walk tour;
  tour.name = "short";
  tour.waypoints = {{{4.0, 3.0}, 1.0, 1.0, {}}, {{4.0, 5.0}, 0.8, 0.0, {}}};
  w.tours.push_back(tour);
  Simulator sim(w, exactOptions());
  EXPECT_FALSE(sim.tourFinished());
  runFor(sim, 15.0);
  EXPECT_TRUE(sim.tourFinished());
  const auto p = sim.groundTruth().people.front();
  EXPECT_NEAR(p.position.x(), 4.0, 1e-6);
  EXPECT_NEAR(p.position.y(), 5.0, 1e-6);
  const double sep = (p.left_leg - p.right_leg).norm();
  EXPECT_GE(sep, 0.19);
  EXPECT_LE(sep, 0.31);
  // Facing her last walking direction (+y): legs side by side along x.
  EXPECT_LT(std::abs(p.left_leg.y() - p.right_leg.y()), 0.02);
}

TEST(Legs, AtASharpCornerBothFeetStayUnderHer) {
  // West, then south at a right angle, without a pause: the turn the curator makes at every
  // door. A foot planted along her old way must not stay behind while she walks the new one
  // (a 0.7 m split that a leg tracker takes for two people).
  World w = handBuiltWorld({straightWall("w", {30, -10}, {30, 10})}, {}, {8.0, 3.0});
  Walk tour;
  tour.name = "corner";
  tour.waypoints = {{{4.0, 3.0}, 0.8, 0.0, {}}, {{4.0, -1.0}, 0.8, 0.0, {}}};
  w.tours.push_back(tour);
  Simulator sim(w, exactOptions());
  double farthest_foot = 0.0, slowest_at_corner = 1e9;
  for (int k = 0; k < 700; ++k) {
    runFor(sim, 0.02);
    const auto p = sim.groundTruth().people.front();
    for (const Eigen::Vector2d& leg : {p.left_leg, p.right_leg}) {
      farthest_foot = std::max(farthest_foot, (leg - p.position).norm());
    }
    if ((p.position - Eigen::Vector2d(4.0, 3.0)).norm() < 0.05) {
      slowest_at_corner = std::min(slowest_at_corner, p.velocity.norm());
    }
  }
  ASSERT_LT(sim.groundTruth().people.front().position.y(), 0.0);  // she went round the corner
  RecordProperty("farthest_foot", std::to_string(farthest_foot));
  EXPECT_LE(farthest_foot, 0.42);  // walking straight: half a step and half the stance, 0.33 m
  EXPECT_LT(slowest_at_corner, 0.1);  // she stopped to turn
}

TEST(Legs, StopAndGoKeepsBothFeetUnderHer) {
  // A curator leading the robot stops whenever it falls behind and walks on when it catches
  // up: stops of 0.1-0.6 s, too short to bring the feet together, and slow steps in between.
  Walk walk;
  walk.name = "stop and go";
  walk.waypoints = {{{0.0, 10.0}, 0.9, 0.0, {}}};
  PersonWalker her(walk, {0.0, 0.0}, PersonBody{}, false);
  double t = 0.0, farthest_foot = 0.0, split = 0.0;
  for (int k = 0; k < 6000 && her.position().y() < 9.0; ++k) {
    t += 0.01;
    const int cycle = int(t / 0.8);
    const bool blocked = std::fmod(t, 0.8) < 0.1 + 0.1 * (cycle % 5);  // 0.1-0.5 s of every 0.8 s
    her.update(t, 0.01, blocked);
    for (const Eigen::Vector2d& leg : {her.leftLeg(), her.rightLeg()}) {
      farthest_foot = std::max(farthest_foot, (leg - her.position()).norm());
    }
    split = std::max(split, (her.leftLeg() - her.rightLeg()).norm());
  }
  EXPECT_GT(her.position().y(), 9.0);
  EXPECT_LE(farthest_foot, 0.42);
  EXPECT_LE(split, 0.70);  // a step at 0.9 m/s is 0.6 m
}

TEST(Legs, CreepingInchByInchKeepsBothFeetUnderHer) {
  // A visitor held up by someone ahead moves a centimetre, stands a step, moves again: her speed
  // flickers between 0 and 0.07 m/s from one 10 ms step to the next. A foot must not stay
  // planted where she stood while she creeps away from it: the tracker would see her 0.3 m off.
  Walk walk;
  walk.name = "creep";
  walk.waypoints = {{{0.0, 10.0}, 0.9, 0.0, {}}};
  PersonWalker her(walk, {0.0, 0.0}, PersonBody{}, false);
  double t = 0.0, farthest_foot = 0.0, midpoint_off = 0.0, midpoint_off_sum = 0.0;
  int samples = 0;
  for (int k = 0; k < 3000; ++k) {
    t += 0.01;
    her.update(t, 0.01, k % 5 >= 3);  // three steps walking, two held
    for (const Eigen::Vector2d& leg : {her.leftLeg(), her.rightLeg()}) {
      farthest_foot = std::max(farthest_foot, (leg - her.position()).norm());
    }
    const double off = (0.5 * (her.leftLeg() + her.rightLeg()) - her.position()).norm();
    midpoint_off = std::max(midpoint_off, off);
    midpoint_off_sum += off;
    ++samples;
  }
  ASSERT_GT(her.position().y(), 0.5);  // she did creep on
  EXPECT_LE(farthest_foot, 0.35);
  EXPECT_LE(midpoint_off, 0.10);
  EXPECT_LE(midpoint_off_sum / samples, 0.05);
  RecordProperty("farthest_foot", std::to_string(farthest_foot));
  RecordProperty("midpoint_off_max", std::to_string(midpoint_off));
  RecordProperty("midpoint_off_mean", std::to_string(midpoint_off_sum / samples));
}
