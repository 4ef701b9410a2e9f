#include <gtest/gtest.h>

#include <cmath>

#include "core/modeling/snapping.h"
#include "plan_fixtures.h"

using namespace cicerone::modeling;

TEST(Snapping, ADraggedEndJoinsANearbyCorner) {
  const FloorPlan plan = fixtures::roomPlan();
  // Dragging the inner wall's lower end near the south-west corner.
  const SnapResult r = snapEndpoint(plan, 6, WallEnd::B, {0.1, 0.08});
  EXPECT_EQ(r.kind, SnapKind::Corner);
  EXPECT_EQ(r.position, Eigen::Vector2d(0, 0));
  // Out of reach: no corner.
  EXPECT_NE(snapEndpoint(plan, 6, WallEnd::B, {0.5, 0.5}).kind, SnapKind::Corner);
}

TEST(Snapping, ADraggedEndSnapsToARightAngleWithTheWallAtItsFixedEnd) {
  const FloorPlan plan = fixtures::roomPlan();
  // Wall 6 hangs from the north wall at (3, 4); dragging its free end to 3 degrees off vertical
  // puts it exactly vertical, keeping the dragged length.
  const double a = -M_PI / 2 + 0.05;
  const Eigen::Vector2d p = Eigen::Vector2d(3, 4) + 1.5 * Eigen::Vector2d(std::cos(a), std::sin(a));
  const SnapResult r = snapEndpoint(plan, 6, WallEnd::B, p);
  EXPECT_EQ(r.kind, SnapKind::RightAngle);
  EXPECT_NEAR(r.position.x(), 3.0, 1e-9);
  EXPECT_NEAR(r.position.y(), 4.0 - 1.5 * std::cos(0.05), 1e-9);
  // 20 degrees off: left alone.
  const double b = -M_PI / 2 + 0.35;
  const Eigen::Vector2d q = Eigen::Vector2d(3, 4) + 1.5 * Eigen::Vector2d(std::cos(b), std::sin(b));
  EXPECT_EQ(snapEndpoint(plan, 6, WallEnd::B, q).kind, SnapKind::None);
  EXPECT_EQ(snapEndpoint(plan, 6, WallEnd::B, q).position, q);
}

TEST(Snapping, StraightOnCountsToo) {
  const FloorPlan plan = fixtures::roomPlan();
  // Wall 1 meets wall 5 at (0, 0); its far end (a door jamb) dragged 1.6 degrees off the line
  // comes back onto it: a multiple of 90 degrees from wall 5.
  const SnapResult r = snapEndpoint(plan, 1, WallEnd::B, {2.5, 0.07});
  EXPECT_EQ(r.kind, SnapKind::RightAngle);
  EXPECT_NEAR(r.position.y(), 0.0, 1e-9);
  EXPECT_NEAR(r.position.x(), 2.5, 1e-9);
}

TEST(Snapping, UnknownWallLeavesThePointAlone) {
  EXPECT_EQ(snapEndpoint(fixtures::roomPlan(), 99, WallEnd::A, {1, 1}).kind, SnapKind::None);
}
