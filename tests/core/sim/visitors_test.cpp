// Simulated visitors and the curator among each other and the robot (core/sim/giving_way,
// person_walker's detours): nobody walks through anybody, and nobody waits for ever.
#include <gtest/gtest.h>

#include <cmath>

#include "core/sim/person_walker.h"
#include "sim_test_util.h"

using namespace cicerone;
using namespace cicerone::sim;
using namespace cicerone::sim::testing;

namespace {

/// A 6 m wide hall along x (walls y = ±3), the robot parked out of the way at its east end, the
/// curator walking `tour`, one visitor walking `walk`.
World hallway(const Walk& tour, const Walk& walk, Eigen::Vector2d curator_start) {
  World w = handBuiltWorld({straightWall("n", {-10, 3}, {30, 3}), straightWall("s", {-10, -3}, {30, -3})},
                           geometry::Pose2(25.0, 2.4, 0.0), curator_start);
  w.tours.push_back(tour);
  w.visitors.push_back(walk);
  return w;
}

SimulatorOptions withVisitors() {
  SimulatorOptions o = exactOptions();
  o.visitors = true;
  return o;
}

/// The closest the two people's centres come over `seconds` in the hallway.
double closestApproach(const Walk& tour, const Walk& walk, double seconds) {
  Simulator sim(hallway(tour, walk, tour.waypoints.front().position), withVisitors());
  double closest = 1e9;
  for (double t = 0.0; t < seconds; t += 0.05) {
    runFor(sim, 0.05);
    const auto people = sim.groundTruth().people;
    if (people.size() == 2) closest = std::min(closest, (people[0].position - people[1].position).norm());
  }
  return closest;
}

Walk line(const std::string& name, Eigen::Vector2d a, Eigen::Vector2d b, double speed) {
  Walk walk;
  walk.name = name;
  walk.waypoints = {{a, speed, 0.0, {}}, {b, speed, 0.0, {}}};
  return walk;
}

}  // namespace

TEST(Visitors, AVisitorComingTheOtherWayPassesBesideHer) {
  // The museum's room E: the curator walks west along y = 0, a visitor east along y = 0.2. Before
  // visitors gave way, they walked through each other and the tracker swapped their identities.
  const double closest = closestApproach(line("tour", {0, 0}, {12, 0}, 0.8),
                                         line("visitor", {12, 0.2}, {0, 0.2}, 0.7), 20.0);
  EXPECT_GT(closest, 0.6);
}

TEST(Visitors, AVisitorCrossingHerWayWaitsForHer) {
  // The visitor crosses her way from the south, timed (by its start) to meet her there.
  for (const double delay : {2.6, 2.8, 3.0, 3.2, 3.4}) {
    Walk crossing = line("visitor", {4.8, -2.5}, {4.8, 2.5}, 0.8);
    crossing.start_delay = delay;
    EXPECT_GT(closestApproach(line("tour", {0, 0}, {12, 0}, 0.8), crossing, 20.0), 0.6)
        << "visitor starting at " << delay << " s";
  }
}

TEST(Visitors, ADetourIsWalkedOnceNotAddedToTheLoop) {
  Walk walk;
  walk.name = "square";
  walk.loop = true;
  walk.waypoints = {{{4.0, 0.0}, 1.0, 0.0, {}}, {{4.0, 4.0}, 1.0, 0.0, {}},
                    {{0.0, 4.0}, 1.0, 0.0, {}}, {{0.0, 0.0}, 1.0, 0.0, {}}};
  PersonWalker visitor(walk, {0.0, 0.0}, PersonBody{}, false);
  double t = 0.0, lowest_first_lap = 0.0, lowest_later = 0.0;
  bool detoured = false;
  for (int k = 0; k < 6000; ++k) {
    t += 0.01;
    if (!detoured && t > 1.0) {
      // Stepping aside of someone, twice: the second replaces what is left of the first.
      visitor.detour({{1.5, -0.6}, {2.5, -0.6}});
      visitor.detour({{1.8, -0.8}, {2.8, -0.8}});
      detoured = true;
    }
    visitor.update(t, 0.01);
    double& lowest = t < 15.0 ? lowest_first_lap : lowest_later;
    lowest = std::min(lowest, visitor.position().y());
  }
  EXPECT_NEAR(lowest_first_lap, -0.8, 0.02);  // the second detour, not the first
  EXPECT_GT(lowest_later, -0.05);             // later laps keep to the square
}

TEST(Visitors, AVisitorWaitsItsTurnAtAPaintingSheStandsAt) {
  // She stands 8 s at a painting; a visitor comes to look at the same place (0.3 m from her) and
  // waits a little way off until she has gone, then takes its turn there.
  Walk tour;
  tour.name = "tour";
  tour.waypoints = {{{5.0, 0.0}, 0.8, 8.0, {}}, {{0.0, 0.0}, 0.8, 0.0, {}}};
  Walk visitor;
  visitor.name = "visitor";
  visitor.start_delay = 6.0;
  visitor.waypoints = {{{9.0, -0.5}, 0.8, 0.0, {}}, {{5.2, -0.2}, 0.8, 4.0, {}}, {{9.0, -2.0}, 0.8, 0.0, {}}};
  Simulator sim(hallway(tour, visitor, {2.0, 0.0}), withVisitors());
  double closest = 1e9, nearest_to_the_painting = 1e9;
  for (double t = 0.0; t < 40.0; t += 0.05) {
    runFor(sim, 0.05);
    const auto people = sim.groundTruth().people;
    if (people.size() != 2) continue;
    if (people[0].velocity.norm() < 0.05) {  // while she stands there
      closest = std::min(closest, (people[0].position - people[1].position).norm());
    }
    nearest_to_the_painting =
        std::min(nearest_to_the_painting, (people[1].position - Eigen::Vector2d(5.2, -0.2)).norm());
  }
  EXPECT_GT(closest, 0.9);
  EXPECT_LT(nearest_to_the_painting, 0.01);  // its turn came
}

TEST(Visitors, AVisitorTheRobotBlocksInADoorwayStepsBackOutOfItsWay) {
  // The robot stands in a 1.2 m doorway (wall y = 0, door x 0-1.2); a visitor walks through
  // the door towards it. There is no way round it, so the visitor must not stand at its front
  // for ever (the robot, stopped by the visitor in its safety radius, would wait as long).
  World w = handBuiltWorld({straightWall("w", {-10, 0}, {0, 0}), straightWall("e", {1.2, 0}, {10, 0})},
                           geometry::Pose2(0.6, 0.0, 1.5708), {-8.0, -5.0});
  Walk visitor = line("visitor", {0.6, -3.0}, {0.6, 3.0}, 0.8);
  visitor.loop = true;
  w.visitors.push_back(visitor);
  Simulator sim(w, withVisitors());
  double near_for = 0.0, longest = 0.0;
  for (double t = 0.0; t < 60.0; t += 0.05) {
    runFor(sim, 0.05);
    const auto truth = sim.groundTruth();
    for (const auto& p : truth.people) {
      if (p.is_curator) continue;
      near_for = (p.position - truth.robot.translation()).norm() < 0.75 ? near_for + 0.05 : 0.0;
      longest = std::max(longest, near_for);
    }
  }
  EXPECT_LT(longest, 4.0);
}

// Session 16: people walked up to a robot standing in their way, stood 0.6 m from it for the
// 1.5 s of patience, and only then went round it; the turn-back tours' curator was nearer than
// 1 m to the robot for 6.6 s at each turn. A standing robot is steered round from afar, as
// people steer round a pillar, without stopping; the berth is as wide as the room allows.
TEST(Visitors, APersonSteersRoundAStandingRobotWithoutStopping) {
  // A 2 m corridor (y 0-2), the robot standing in its middle; she walks along the middle at it.
  World w = handBuiltWorld({straightWall("n", {-10, 2}, {30, 2}), straightWall("s", {-10, 0}, {30, 0})},
                           geometry::Pose2(5.0, 1.0, 3.14159), {1.0, 1.0});
  Walk tour = line("towards it", {1.0, 1.0}, {10.0, 1.0}, 0.8);
  w.tours.push_back(tour);
  Simulator sim(w, exactOptions());
  double closest = 1e9, stood = 0.0, walked_past = -1.0;
  for (double t = 0.0; t < 30.0 && walked_past < 0.0; t += 0.05) {
    runFor(sim, 0.05);
    const auto truth = sim.groundTruth();
    const auto& her = truth.people.front();
    const double d = (her.position - truth.robot.translation()).norm();
    closest = std::min(closest, d);
    if (d < 1.5 && her.velocity.norm() < 0.05) stood += 0.05;
    if (her.position.x() > 6.0) walked_past = t;
  }
  ASSERT_GT(walked_past, 0.0) << "she never got past the robot";
  EXPECT_LT(stood, 0.2) << "she stood in front of it";
  EXPECT_GT(closest, 0.28 + 0.2 + 0.12) << "the berth is wider than touching";
}

// Session 21: a side step is planned round one person and used to be walked blind; two
// visitors stepping aside at once walked through each other (guided tour seed 5: centres
// 0.09 m apart), and one stepping round a waiting curator through her (seed 9). On 8 of the 10
// guided tours two people's centres came within 0.3 m.
TEST(Visitors, NobodyOnASideStepWalksIntoSomeoneElse) {
  // The curator stands at a painting in the hall's middle; visitor A walks east at her and
  // steps aside of her, to her left; visitor B stands looking at something just there, beside
  // A's way but on its side step. (Before: centres 0.02, 0.20 and 0.38 m apart for B at x =
  // 2.9, 3.1, 3.3.)
  Walk tour;
  tour.name = "tour";
  tour.waypoints = {{{5.0, 0.0}, 0.8, 30.0, {}}, {{-5.0, 0.0}, 0.8, 0.0, {}}};
  for (const double x : {2.9, 3.1, 3.3, 3.5, 3.7}) {
    World w = hallway(tour, line("A", {0.0, 0.0}, {10.0, 0.0}, 0.7), {4.9, 0.0});
    Walk b;
    b.name = "B";
    b.waypoints = {{{x, 0.9}, 0.7, 0.0, {}}, {{x, 0.8}, 0.7, 30.0, {}}, {{x, 2.5}, 0.7, 0.0, {}}};
    w.visitors.push_back(b);
    Simulator sim(w, withVisitors());
    double closest = 1e9;
    bool a_got_past = false;
    for (double t = 0.0; t < 25.0; t += 0.05) {
      runFor(sim, 0.05);
      const auto people = sim.groundTruth().people;
      for (size_t i = 0; i < people.size(); ++i) {
        if (!people[i].is_curator && people[i].position.x() > 6.0) a_got_past = true;
        for (size_t j = i + 1; j < people.size(); ++j)
          closest = std::min(closest, (people[i].position - people[j].position).norm());
      }
    }
    // Two bodies of 0.2 m radius touch at 0.4 m.
    EXPECT_GT(closest, 0.4) << "B standing at x = " << x;
    EXPECT_TRUE(a_got_past) << "B standing at x = " << x;
  }
}
