#include <gtest/gtest.h>

#include <cmath>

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
