// Closing a loop of the revised map: the pose graph and the matching of two local maps, against
// hand-made expectations.
#include <gtest/gtest.h>

#include <cmath>

#include "core/topology/local_map_matcher.h"
#include "core/topology/pose_graph_2d.h"

using namespace cicerone;
using namespace cicerone::topology;
using geometry::Pose2;

TEST(PoseGraph2d, ConsistentSquareIsRecoveredFromABadStart) {
  // Four nodes on a 4 x 4 m square, facing along it; exact edges and the closing edge.
  const std::vector<Pose2> truth = {{0, 0, 0}, {4, 0, M_PI / 2}, {4, 4, M_PI}, {0, 4, -M_PI / 2}};
  std::vector<PoseConstraint> constraints;
  for (int k = 0; k < 4; ++k)
    constraints.push_back({k, (k + 1) % 4, truth[size_t(k)].between(truth[size_t((k + 1) % 4)])});
  std::vector<Pose2> start = truth;
  start[1] = Pose2(4.3, 0.4, 1.4);
  start[2] = Pose2(3.5, 4.6, 2.9);
  start[3] = Pose2(0.5, 3.2, -1.2);
  const auto result = optimisePoseGraph(start, constraints);
  for (int k = 0; k < 4; ++k) {
    EXPECT_NEAR(result[size_t(k)].x(), truth[size_t(k)].x(), 1e-6);
    EXPECT_NEAR(result[size_t(k)].y(), truth[size_t(k)].y(), 1e-6);
    EXPECT_NEAR(geometry::angleDiff(result[size_t(k)].theta(), truth[size_t(k)].theta()), 0.0,
                1e-6);
  }
}

TEST(PoseGraph2d, MisclosureIsSpreadOverEqualEdges) {
  // A straight chain 0-1-2-3 of 1 m edges, and a closing edge saying 3 is 2.7 m from 0 (not 3):
  // with equal weights, each of the four edges gives up an equal share: the chain shrinks to
  // 3 - 0.3 * 3/4 m.
  std::vector<PoseConstraint> constraints;
  for (int k = 0; k < 3; ++k) constraints.push_back({k, k + 1, Pose2(1, 0, 0)});
  constraints.push_back({0, 3, Pose2(2.7, 0, 0)});
  const auto result = optimisePoseGraph({{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {3, 0, 0}}, constraints);
  EXPECT_NEAR(result[0].x(), 0.0, 1e-12);  // held
  EXPECT_NEAR(result[3].x(), 3.0 - 0.3 * 0.75, 1e-6);
  EXPECT_NEAR(result[1].x(), 1.0 - 0.3 * 0.25, 1e-6);
}

TEST(LocalMapMatcher, FindsANodeTurnedAndShiftedAtTheSamePlace) {
  // An L-shaped room corner seen all round; the second node stands 0.25 m off, turned by -90°.
  std::vector<Eigen::Vector2d> room;
  for (int k = 0; k <= 300; ++k) {
    room.emplace_back(-1.0 + 0.02 * k, -1.0);              // south wall, 6 m
    room.emplace_back(-1.0, -1.0 + 0.01 * k);              // west wall, 3 m
    if (k <= 100) room.emplace_back(1.0 + 0.01 * k, 0.5);  // a 1 m shelf
  }
  const LikelihoodField field(room);
  const Pose2 truth(0.2, -0.15, -M_PI / 2);  // the second node in the first one's frame
  std::vector<Eigen::Vector2d> seen;
  for (const auto& p : room) seen.push_back(truth.inverse() * p);
  const auto match = matchLocalMaps(field, seen);
  EXPECT_LT(match.pose.distanceTo(truth), 0.02);
  EXPECT_LT(std::abs(geometry::angleDiff(match.pose.theta(), truth.theta())), 0.01);
}
