// A curator whom the robot stopped following walks back to stand in front of it and presses
// FOLLOW again; nobody ever steps onto the robot.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>

#include "sim_test_util.h"

using namespace cicerone;
using namespace cicerone::sim;
using namespace cicerone::sim::testing;

namespace {

constexpr double kTouching = 0.28 + 0.2;  // robot radius + body radius

/// The robot stands at the origin facing +x; her tour leads away from it along +x.
World aTourAwayFromTheRobot(Eigen::Vector2d curator_start) {
  World w = handBuiltWorld({straightWall("w", {30, -10}, {30, 10})}, {}, curator_start);
  Walk tour;
  tour.name = "away";
  tour.waypoints = {{{8.0, 0.0}, 1.0, 0.0, {}}, {{12.0, 0.0}, 1.0, 0.0, {}}};
  w.tours.push_back(tour);
  return w;
}

/// A wall along y = 0 with a door from x = 0.2 to 1.4; the robot in the room above it, beside
/// the door, facing +x. Her tour goes through the door and back west under the robot, behind
/// the wall.
World throughTheDoor() {
  World w = handBuiltWorld({straightWall("west", {-10, 0}, {0.2, 0}), straightWall("east", {1.4, 0}, {10, 0})},
                           geometry::Pose2(-0.3, 0.6, 0.0), {0.6, 0.6});
  Walk tour;
  tour.name = "through the door";
  tour.waypoints = {{{0.8, 0.6}, 0.8, 0.0, {}}, {{0.8, -0.6}, 0.8, 0.0, {}},
                    {{-3.0, -0.6}, 0.8, 0.0, {}}, {{-8.0, -0.6}, 0.8, 0.0, {}}};
  w.tours.push_back(tour);
  return w;
}

SimulatorOptions waitingCurator(double returns_after) {
  SimulatorOptions o = exactOptions();
  o.curator_waits_beyond = 2.3;
  o.curator_returns_after = returns_after;
  return o;
}

struct Outcome {
  double said_at = -1.0;
  Eigen::Vector2d where_said = Eigen::Vector2d::Zero();
  double closest = 1e9;  ///< her centre to the robot's, over the run
};

Outcome standStill(Simulator& sim, double seconds) {
  Outcome r;
  while (sim.time() < seconds) {
    runFor(sim, 0.01);
    const auto truth = sim.groundTruth();
    const auto& her = *std::find_if(truth.people.begin(), truth.people.end(), [](const auto& p) { return p.is_curator; });
    r.closest = std::min(r.closest, (her.position - truth.robot.translation()).norm());
    for (const auto& c : sim.takeCuratorCommands())
      if (c.kind == CuratorCommand::Kind::Follow && r.said_at < 0) r.said_at = sim.time(), r.where_said = her.position;
  }
  return r;
}

}  // namespace

TEST(CuratorComesBack, SheWaitsThenStandsInFrontOfTheRobotAndPressesFollow) {
  Simulator sim(aTourAwayFromTheRobot({1.2, 0.0}), waitingCurator(5.0));
  const Outcome r = standStill(sim, 40.0);
  // She walks 1.1 m to 2.3 m ahead (about 2 s), waits 5 s, and walks back 1.3 m.
  ASSERT_GT(r.said_at, 7.0);
  EXPECT_LT(r.said_at, 14.0);
  // The robot never moves here, so she leads on, waits and comes back again (each ~13 s).
  EXPECT_EQ(sim.curatorComebacks(), 3);
  // In front of it, 0.7 m from its edge: where FOLLOW finds the person to follow.
  EXPECT_LT((r.where_said - Eigen::Vector2d(0.28 + 0.7, 0.0)).norm(), 0.15) << r.where_said.transpose();
  EXPECT_GE(r.closest, kTouching - 1e-9);
}

TEST(CuratorComesBack, NotWithoutTheOption) {
  Simulator sim(aTourAwayFromTheRobot({1.2, 0.0}), waitingCurator(0.0));
  const Outcome r = standStill(sim, 40.0);
  EXPECT_LT(r.said_at, 0.0);
  EXPECT_EQ(sim.curatorComebacks(), 0);
}

TEST(CuratorComesBack, FromBehindTheRobotSheWalksRoundItNotThroughIt) {
  // She starts behind it; her tour leads past it, so she is kept waiting in its way and then
  // walks round it to its front.
  World w = aTourAwayFromTheRobot({-0.9, 0.05});
  Simulator sim(w, waitingCurator(5.0));
  const Outcome r = standStill(sim, 60.0);
  EXPECT_GE(r.closest, kTouching - 1e-9);
  ASSERT_GT(r.said_at, 0.0);
  EXPECT_LT((r.where_said - Eigen::Vector2d(0.28 + 0.7, 0.0)).norm(), 0.3) << r.where_said.transpose();
}

// The museum's guided tour, seed 5 (session 16): the robot stood on a corner of her way, in
// the mouth of a door; she walked round it to reach that point, found it still covered, and
// walked round again, for ever. A point of her way that the robot covers is passed by.
TEST(CuratorComesBack, SheWalksOnPastAPointOfHerWayThatTheRobotCovers) {
  // Her way turns at (0.2, 0.1), where the robot stands (at the origin), and goes on to +y.
  World w = handBuiltWorld({straightWall("w", {30, -10}, {30, 10})}, {}, {-2.0, 0.0});
  Walk tour;
  tour.name = "round the corner";
  tour.waypoints = {{{0.2, 0.1}, 0.8, 0.0, {}}, {{0.2, 4.0}, 0.8, 0.0, {}}};
  w.tours.push_back(tour);
  Simulator sim(w, waitingCurator(0.0));  // she leads the robot; it stands
  double closest = 1e9, past = -1.0;
  while (sim.time() < 60.0 && past < 0.0) {
    runFor(sim, 0.01);
    const auto truth = sim.groundTruth();
    const auto& her = *std::find_if(truth.people.begin(), truth.people.end(), [](const auto& p) { return p.is_curator; });
    closest = std::min(closest, (her.position - truth.robot.translation()).norm());
    if (her.position.y() > 1.5) past = sim.time();  // round the corner, on her way to +y
  }
  std::printf("she was round the corner at %.2f s, %.3f m from the robot at the closest\n", past, closest);
  ASSERT_GT(past, 0.0) << "she never got past the robot";
  EXPECT_LT(past, 12.0);  // 4 m at 0.8 m/s and a step round it
  EXPECT_GE(closest, kTouching - 1e-9);
}

// The museum's guided tour, seed 4 (session 16): she went through a door and round its jamb,
// and the robot lost her there; her straight way back to its front crossed the wall, so she
// waited behind it for ever. She walks back the way she came, to where she can go straight.
TEST(CuratorComesBack, RoundACornerSheWalksBackTheWaySheCame) {
  // She walks through the door and back west under the robot, behind the wall, until she is
  // 2.3 m from it: out of its sight, and the straight way back crosses the wall.
  const World w = throughTheDoor();
  Simulator sim(w, waitingCurator(5.0));
  const Outcome r = standStill(sim, 60.0);
  ASSERT_GT(r.said_at, 0.0) << "she never came back";
  EXPECT_LT(r.said_at, 30.0);
  // In front of it, 0.7 m from its edge.
  EXPECT_LT((r.where_said - Eigen::Vector2d(-0.3 + 0.28 + 0.7, 0.6)).norm(), 0.3) << r.where_said.transpose();
  EXPECT_GE(r.closest, kTouching - 1e-9);
}

// The museum's guided tour, seed 3 (session 16): the robot had stopped facing pedestal B1,
// whose face lay where she stands to be found (0.7 m in front of it), so she never came back.
// She stands a little to a side instead, still where FOLLOW takes a person.
TEST(CuratorComesBack, WithSomethingInFrontOfTheRobotSheStandsBesideIt) {
  World w = aTourAwayFromTheRobot({0.9, -0.9});
  Obstacle pedestal;
  pedestal.kind = Obstacle::Kind::Pedestal;
  pedestal.id = "pedestal";
  pedestal.pose = geometry::Pose2(0.85, 0.0, 0.0);  // x 0.6-1.1: over the point 0.98 m ahead
  pedestal.size = {0.5, 0.5};
  w.obstacles.push_back(pedestal);
  w.tours.front().waypoints = {{{8.0, -0.9}, 1.0, 0.0, {}}, {{12.0, -0.9}, 1.0, 0.0, {}}};
  Simulator sim(w, waitingCurator(5.0));
  const Outcome r = standStill(sim, 40.0);
  ASSERT_GT(r.said_at, 0.0) << "she never came back";
  const double bearing = std::atan2(r.where_said.y(), r.where_said.x());
  EXPECT_LE(r.where_said.norm() - 0.28, 1.0) << r.where_said.transpose();  // FOLLOW's reach
  EXPECT_LE(std::abs(bearing), 1.05) << r.where_said.transpose();
  const Eigen::Vector2d off = (r.where_said - Eigen::Vector2d(0.85, 0.0)).cwiseAbs() - Eigen::Vector2d(0.25, 0.25);
  EXPECT_GT(off.cwiseMax(0.0).norm(), 0.2) << "she stands clear of the pedestal";
  EXPECT_GE(r.closest, kTouching - 1e-9);
}

// The survey tour with the lone-leg model (session 17): she came back for the robot into the
// room beside the corridor and then set out for her tour's next point, in the next room, in a
// straight line: through the wall between them (here, without a way on, she never got on).
// Back on her way, she goes the way she came, through the door.
TEST(CuratorComesBack, AfterComingBackSheGoesOnThroughTheDoorNotTheWall) {
  // The corner world of RoundACornerSheWalksBackTheWaySheCame.
  const World w = throughTheDoor();
  Simulator sim(w, waitingCurator(5.0));
  int said = 0, crossings = 0;
  Eigen::Vector2d was(0.6, 0.6);
  double below_after_said = 0.0;
  while (sim.time() < 90.0) {
    runFor(sim, 0.01);
    const auto truth = sim.groundTruth();
    const auto& her = *std::find_if(truth.people.begin(), truth.people.end(), [](const auto& p) { return p.is_curator; });
    for (const auto& c : sim.takeCuratorCommands()) said += c.kind == CuratorCommand::Kind::Follow;
    const Eigen::Vector2d now = her.position;
    if ((was.y() > 0.0) != (now.y() > 0.0)) {
      ++crossings;
      const double x = was.x() + (now.x() - was.x()) * was.y() / (was.y() - now.y());
      EXPECT_TRUE(x > 0.2 && x < 1.4) << "t " << sim.time() << ": she crossed the wall at x " << x;
    }
    if (said > 0 && now.y() < 0.0) below_after_said += 0.01;
    was = now;
  }
  ASSERT_GT(said, 0) << "she never came back";
  EXPECT_GE(crossings, 3);  // out, back to the robot, out again
  EXPECT_GT(below_after_said, 5.0) << "she went on with her tour";
}

// The survey tour with the lone-leg model (session 17): the robot had stopped facing the
// corridor's wall, half a metre from it; none of the places she stands to be found was clear
// of the wall, so she never came back. She stands nearer then, still in FOLLOW's reach.
TEST(CuratorComesBack, WithAWallJustInFrontOfTheRobotSheStandsNearerAndToASide) {
  World w = handBuiltWorld({straightWall("wall", {0.8, -10}, {0.8, 10})}, geometry::Pose2(0, 0, 0), {0.2, -0.9});
  Walk tour;
  tour.name = "along the wall";
  tour.waypoints = {{{0.2, -6.0}, 1.0, 0.0, {}}, {{0.2, -9.0}, 1.0, 0.0, {}}};
  w.tours.push_back(tour);
  Simulator sim(w, waitingCurator(5.0));
  const Outcome r = standStill(sim, 40.0);
  ASSERT_GT(r.said_at, 0.0) << "she never came back";
  const Eigen::Vector2d from_front = r.where_said - Eigen::Vector2d(0.28, 0.0);
  EXPECT_LE(from_front.norm(), 1.0) << r.where_said.transpose();  // FOLLOW's reach
  EXPECT_LE(std::abs(std::atan2(r.where_said.y(), r.where_said.x())), 1.05) << r.where_said.transpose();
  EXPECT_LT(r.where_said.x(), 0.8 - 0.2) << "clear of the wall";
  EXPECT_GE(r.closest, kTouching - 1e-9);
}

// The survey tour, seed 23 (session 20): the robot, having lost her, stood in a doorway facing
// away from her, and no place in front of it was one she could walk to; she waited behind it
// for the rest of the 1,800 s. She turns it towards her with the drive pad instead (on the
// spot, a rate the test applies as the engine would), then presses FOLLOW.
TEST(CuratorComesBack, BehindARobotInADoorwaySheTurnsItWithTheDrivePad) {
  // A wall along x = 0 with a 0.9 m door; the robot in the door facing +x, she in the room
  // behind it; her tour leads out through the door.
  World w = handBuiltWorld({straightWall("south", {0, -10}, {0, -0.45}), straightWall("north", {0, 0.45}, {0, 10})},
                           geometry::Pose2(0.0, 0.0, 0.0), {-1.2, 0.3});
  Walk tour;
  tour.name = "out through the door";
  tour.waypoints = {{{4.0, 0.0}, 1.0, 0.0, {}}, {{8.0, 0.0}, 1.0, 0.0, {}}};
  w.tours.push_back(tour);
  Simulator sim(w, waitingCurator(5.0));
  int turning = 0, said = 0;
  double turn_rate = 0.0, closest = 1e9, facing_her_when_said = 9.0;
  while (sim.time() < 60.0 && said == 0) {
    sim.setCommand({sim.time(), 0.0, turn_rate});
    runFor(sim, 0.1);
    turn_rate = 0.0;  // a held pad is said again every step
    const auto truth = sim.groundTruth();
    const auto& her = *std::find_if(truth.people.begin(), truth.people.end(), [](const auto& p) { return p.is_curator; });
    closest = std::min(closest, (her.position - truth.robot.translation()).norm());
    for (const auto& c : sim.takeCuratorCommands()) {
      if (c.kind == CuratorCommand::Kind::TurnRobot) ++turning, turn_rate = c.turn_rate;
      if (c.kind == CuratorCommand::Kind::Follow) {
        ++said;
        const Eigen::Vector2d to_her = her.position - truth.robot.translation();
        facing_her_when_said = std::abs(geometry::angleDiff(std::atan2(to_her.y(), to_her.x()), truth.robot.theta()));
      }
    }
  }
  EXPECT_GT(turning, 0) << "she never held the drive pad";
  ASSERT_EQ(said, 1) << "she never pressed FOLLOW";
  EXPECT_LT(facing_her_when_said, 0.35) << "the robot faces her when she presses FOLLOW";
  EXPECT_GE(closest, kTouching - 1e-9);
  EXPECT_GE(sim.curatorComebacks(), 1);
}
