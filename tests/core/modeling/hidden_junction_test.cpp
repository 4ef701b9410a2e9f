// The second corner pass: a wall whose last part the lidar never saw is joined to the wall it
// meets, and one that stops short of a passage the robot saw through is not.
#include <gtest/gtest.h>

#include "core/modeling/corner_joiner.h"

using namespace cicerone;
using namespace cicerone::modeling;

namespace {

WallCandidate wall(Eigen::Vector2d a, Eigen::Vector2d b) {
  WallCandidate w;
  w.a = a;
  w.b = b;
  w.support = 200;
  w.scans = 20;
  w.coverage = 1.0;
  return w;
}

/// A corridor wall along y = 0 and a room wall coming up from the south that ends `short_by`
/// metres below it.
std::vector<WallCandidate> tJunction(double short_by) {
  return {wall({0, 0}, {10, 0}), wall({5, -3}, {5, -short_by})};
}

/// A 5 cm grid over the scene: every cell on the walls occupied, the rest unknown.
slam::ProbabilityGrid gridOf(const std::vector<WallCandidate>& walls) {
  slam::ProbabilityGrid grid(0.05, {5, -1.5});
  for (const auto& w : walls)  // a metre round every wall: every cell written is inside
    for (const Eigen::Vector2d& p : {w.a, w.b}) {
      grid.growToInclude(p - Eigen::Vector2d(1, 1));
      grid.growToInclude(p + Eigen::Vector2d(1, 1));
    }
  grid.beginUpdate();
  for (const auto& w : walls)
    for (double s = 0; s <= 1.0; s += 0.005)
      grid.applyLogOdds(grid.cellIndex(w.a + s * (w.b - w.a)),
                        slam::ProbabilityGrid::logOddsValue(0.9f));
  return grid;
}

void markFree(slam::ProbabilityGrid& grid, Eigen::Vector2d from, Eigen::Vector2d to) {
  grid.beginUpdate();
  for (double s = 0; s <= 1.0; s += 0.01)
    grid.applyLogOdds(grid.cellIndex(from + s * (to - from)),
                      slam::ProbabilityGrid::logOddsValue(0.2f));
}

}  // namespace

TEST(HiddenJunction, TheFirstPassLeavesAnEndHalfAMetreShortWhereItIs) {
  auto walls = tJunction(0.5);
  joinCorners(walls, CornerOptions{});
  EXPECT_NEAR(walls[1].b.y(), -0.5, 1e-12) << "0.5 m > corners.max_extension (0.35 m)";
}

TEST(HiddenJunction, AWallWhoseLastPartWasNeverSeenMeetsTheWallBehindIt) {
  auto walls = tJunction(0.5);
  const slam::ProbabilityGrid grid = gridOf(walls);
  joinCorners(walls, CornerOptions{});
  joinHiddenJunctions(walls, grid, CornerOptions{}, 0.5, 0.02);
  EXPECT_NEAR(walls[1].b.x(), 5.0, 1e-9);
  EXPECT_NEAR(walls[1].b.y(), 0.0, 1e-9) << "a T on the corridor wall";
  EXPECT_NEAR(walls[1].a.y(), -3.0, 1e-12) << "the other end stays";
  EXPECT_EQ(walls[0].a, Eigen::Vector2d(0, 0));
  EXPECT_EQ(walls[0].b, Eigen::Vector2d(10, 0)) << "the corridor wall does not move";
}

TEST(HiddenJunction, AGapTheRobotSawThroughStaysOpen) {
  auto walls = tJunction(0.5);
  slam::ProbabilityGrid grid = gridOf(walls);
  markFree(grid, {5, -0.45}, {5, -0.05});
  joinHiddenJunctions(walls, grid, CornerOptions{}, 0.5, 0.02);
  EXPECT_NEAR(walls[1].b.y(), -0.5, 1e-12);
}

TEST(HiddenJunction, AGapWiderThanTheSettingStaysOpenEvenUnseen) {
  auto walls = tJunction(0.8);  // could be a door the robot never looked through
  const slam::ProbabilityGrid grid = gridOf(walls);
  joinHiddenJunctions(walls, grid, CornerOptions{}, 0.5, 0.02);
  EXPECT_NEAR(walls[1].b.y(), -0.8, 1e-12);
  CornerOptions wider;
  wider.max_unseen_extension = 0.9;
  joinHiddenJunctions(walls, grid, wider, 0.5, 0.02);
  EXPECT_NEAR(walls[1].b.y(), 0.0, 1e-9);
}

TEST(HiddenJunction, AnUnseenLCornerJoinsBothWalls) {
  // Two walls of a room corner, each ending 0.45 m before the corner at (4, 3).
  std::vector<WallCandidate> walls{wall({0, 3}, {3.55, 3}), wall({4, 0}, {4, 2.55})};
  const slam::ProbabilityGrid grid = gridOf(walls);
  joinCorners(walls, CornerOptions{});
  EXPECT_NEAR(walls[0].b.x(), 3.55, 1e-12);
  joinHiddenJunctions(walls, grid, CornerOptions{}, 0.5, 0.02);
  EXPECT_NEAR((walls[0].b - Eigen::Vector2d(4, 3)).norm(), 0.0, 1e-9);
  EXPECT_NEAR((walls[1].b - Eigen::Vector2d(4, 3)).norm(), 0.0, 1e-9);
}

TEST(HiddenJunction, EndsAlreadyAtACornerAndInwardMovesAreLeftAlone) {
  // An L already joined at (0, 0), and a third wall whose line crosses the first one 0.5 m
  // beyond the L's end: the L's end must not be pulled away from its corner.
  std::vector<WallCandidate> walls{wall({0, 0}, {4, 0}), wall({0, 0}, {0, 4}),
                                   wall({-0.5, -3}, {-0.5, -0.6})};
  const slam::ProbabilityGrid grid = gridOf(walls);
  joinHiddenJunctions(walls, grid, CornerOptions{}, 0.5, 0.02);
  EXPECT_EQ(walls[0].a, Eigen::Vector2d(0, 0));
  EXPECT_EQ(walls[1].a, Eigen::Vector2d(0, 0));
  EXPECT_NEAR(walls[2].b.y(), -0.6, 1e-12) << "its crossing is off the end of wall 0";
  // A wall that overshoots the corridor wall by 0.5 m is not trimmed back by this pass.
  std::vector<WallCandidate> over{wall({0, 0}, {10, 0}), wall({5, -3}, {5, 0.5})};
  const slam::ProbabilityGrid grid2 = gridOf(over);
  joinHiddenJunctions(over, grid2, CornerOptions{}, 0.5, 0.02);
  EXPECT_NEAR(over[1].b.y(), 0.5, 1e-12);
}
