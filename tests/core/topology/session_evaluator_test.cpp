#include <gtest/gtest.h>

#include <cmath>

#include "core/topology/session_evaluator.h"

using namespace cicerone;
using namespace cicerone::topology;

namespace {

// The robot drives 6 m east at 0.5 m/s, turns 90° left in place, then 4 m north; the curator
// walks 1.5 m ahead of it. The world frame is the map frame moved by (1, 2).
const geometry::Pose2 kWorldFromMap(1.0, 2.0, 0.0);
constexpr double kTurnStart = 12.0, kTurnEnd = 12.0 + M_PI / 2 / 0.5, kEnd = kTurnEnd + 8.0;

geometry::Pose2 robotInWorld(double t) {
  if (t <= kTurnStart) return {1.0 + 0.5 * t, 2.0, 0.0};
  if (t <= kTurnEnd) return {7.0, 2.0, 0.5 * (t - kTurnStart)};
  return {7.0, 2.0 + 0.5 * (t - kTurnEnd), M_PI / 2};
}

sensors::GroundTruth truthAt(double t) {
  sensors::GroundTruth g;
  g.timestamp = t;
  g.robot = robotInWorld(t);
  sensors::GroundTruth::Person curator;
  curator.is_curator = true;
  curator.position = g.robot * Eigen::Vector2d(1.5, 0.0);
  g.people.push_back(curator);
  return g;
}

Node nodeAt(NodeType type, double t, const geometry::Pose2& error = {}, bool at_curator = false) {
  Node n;
  n.type = type;
  n.created = t;
  geometry::Pose2 world = robotInWorld(t);
  if (at_curator) {
    n.offset = geometry::Pose2(1.5, 0.0, 0.0);
    world = world * n.offset;
  }
  n.pose = kWorldFromMap.inverse() * world * error;
  return n;
}

SessionEvaluator evaluatorOverTheDrive() {
  SessionEvaluator e(kWorldFromMap);
  for (double t = 0.0; t < kEnd; t += 0.1) e.add(truthAt(t));
  e.add(truthAt(kEnd));
  return e;
}

}  // namespace

TEST(SessionEvaluator, ErrorsSpacingAndTurnsAgainstAnAnalyticDrive) {
  const SessionEvaluator e = evaluatorOverTheDrive();
  HybridMap map;
  map.addNode(nodeAt(NodeType::User, 0.0, {0.03, 0.0, 0.0}));
  map.addNode(nodeAt(NodeType::Robot, 6.0));                      // 3 m along
  map.addNode(nodeAt(NodeType::Robot, (kTurnStart + kTurnEnd) / 2));  // the corner, 3 m on
  map.addNode(nodeAt(NodeType::User, kEnd, {0.0, 0.05, 0.0}, true));  // 4 m on, at her
  const SessionEvaluation ev = e.evaluate(map);

  ASSERT_EQ(ev.nodes.size(), 4u);
  EXPECT_EQ(ev.u_nodes, 2);
  EXPECT_EQ(ev.r_nodes, 2);
  EXPECT_NEAR(ev.nodes[0].position_error, 0.03, 1e-6);
  EXPECT_NEAR(ev.nodes[3].position_error, 0.05, 1e-6);
  EXPECT_TRUE(ev.nodes[3].at_curator);
  // Her true position, not the robot's, is the HERE node's truth.
  EXPECT_NEAR(ev.nodes[3].truth.x(), 7.0, 1e-6);
  EXPECT_NEAR(ev.nodes[3].truth.y(), 2.0 + 4.0 + 1.5, 1e-6);
  EXPECT_NEAR(ev.u_mean_error, 0.04, 1e-6);
  EXPECT_NEAR(ev.u_max_error, 0.05, 1e-6);
  EXPECT_NEAR(ev.r_max_error, 0.0, 1e-6);
  EXPECT_TRUE(ev.nodes[2].turn);
  EXPECT_FALSE(ev.nodes[1].turn);

  ASSERT_EQ(ev.spacings.size(), 3u);
  EXPECT_NEAR(ev.spacings[0].length, 3.0, 0.01);
  EXPECT_NEAR(ev.spacings[1].length, 3.0, 0.01);
  EXPECT_NEAR(ev.spacings[2].length, 4.0, 0.01);
  // 4 m from the corner to the last U-node could have been split in two 2 m parts: a violation.
  EXPECT_FALSE(ev.spacings[2].within);
  EXPECT_TRUE(ev.spacings[2].excuse.empty());
  EXPECT_EQ(ev.spacing_violations, 1);

  ASSERT_EQ(ev.turns.size(), 1u);
  EXPECT_NEAR(ev.turns[0].angle, M_PI / 2, 0.05);
  EXPECT_EQ(ev.turns[0].node, ev.nodes[2].id);
  EXPECT_EQ(ev.turns_missed, 0);
}

TEST(SessionEvaluator, ATurnWithoutANodeAndShortStretchesAreTold) {
  const SessionEvaluator e = evaluatorOverTheDrive();
  HybridMap map;
  map.addNode(nodeAt(NodeType::User, 0.0));
  map.addNode(nodeAt(NodeType::User, 3.0));  // 1.5 m on: U-nodes close together are her choice
  map.addNode(nodeAt(NodeType::User, kEnd));
  const SessionEvaluation ev = e.evaluate(map);
  ASSERT_EQ(ev.spacings.size(), 2u);
  EXPECT_FALSE(ev.spacings[0].within);
  EXPECT_EQ(ev.spacings[0].excuse, "stretch between fixed nodes shorter than 2 m");
  EXPECT_EQ(ev.spacing_violations, 1);  // 8.5 m with no node in between
  ASSERT_EQ(ev.turns.size(), 1u);
  EXPECT_EQ(ev.turns[0].node, 0);
  EXPECT_EQ(ev.turns_missed, 1);
}

TEST(SessionEvaluator, TruthIsInterpolatedBetweenSamples) {
  const SessionEvaluator e = evaluatorOverTheDrive();
  const auto p = e.robotAt(3.05);
  ASSERT_TRUE(p);
  EXPECT_NEAR(p->x(), 1.0 + 0.5 * 3.05, 1e-9);
  EXPECT_FALSE(e.robotAt(-1.0));
  EXPECT_FALSE(e.robotAt(kEnd + 5.0));
}
