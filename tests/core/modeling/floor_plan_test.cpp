#include <gtest/gtest.h>

#include <algorithm>

#include "core/modeling/floor_plan.h"
#include "plan_fixtures.h"

using namespace cicerone::modeling;

TEST(FloorPlan, CornersAreWhereWallEndsMeetIncludingTJunctions) {
  const FloorPlan plan = fixtures::roomPlan();
  // (0,0), (6,0), (6,4), (0,4) and the T at (3,4); the door jambs are free ends, no corners.
  ASSERT_EQ(plan.corners.size(), 5u);
  auto at = [&](double x, double y) -> const Corner* {
    for (const auto& c : plan.corners)
      if ((c.position - Eigen::Vector2d(x, y)).norm() < 1e-9) return &c;
    return nullptr;
  };
  ASSERT_NE(at(0, 0), nullptr);
  EXPECT_EQ(at(0, 0)->walls, (std::vector<int>{1, 5}));
  ASSERT_NE(at(3, 4), nullptr);
  EXPECT_EQ(at(3, 4)->walls, (std::vector<int>{4, 6}));
  EXPECT_EQ(at(2, 0), nullptr);
  // Corner ids follow the lowest wall end that meets there, so they are stable with the walls.
  EXPECT_EQ(at(0, 0)->id, 2 * 1 + 0);
  EXPECT_EQ(at(3, 4)->id, 2 * 6 + 0);
}

TEST(FloorPlan, AnOpeningIsTheGapBetweenCollinearWalls) {
  const FloorPlan plan = fixtures::roomPlan();
  ASSERT_EQ(plan.openings.size(), 1u);
  const Opening& o = plan.openings[0];
  EXPECT_EQ(std::minmax(o.wall_a, o.wall_b), std::minmax(1, 2));
  EXPECT_DOUBLE_EQ(o.width(), 1.0);
}

TEST(FloorPlan, CollinearWallsTooFarApartOrOffsetAreNoOpening) {
  FloorPlan plan;
  plan.walls = {fixtures::wall(1, 0, 0, 2, 0), fixtures::wall(2, 4.5, 0, 8, 0),     // 2.5 m apart
                fixtures::wall(3, 0, 3, 2, 3), fixtures::wall(4, 3, 3.3, 5, 3.3)};  // 0.3 m offset
  deriveTopology(plan);
  EXPECT_TRUE(plan.openings.empty());
}

TEST(FloorPlan, NextComputedIdIgnoresEditIds) {
  FloorPlan plan = fixtures::roomPlan();
  plan.walls.push_back(fixtures::wall(kFirstEditId + 4, 1, 1, 2, 2));
  EXPECT_EQ(plan.nextComputedId(), 7);
}
