#include <gtest/gtest.h>

#include <cmath>

#include "core/modeling/plan_evaluator.h"
#include "plan_fixtures.h"

using namespace cicerone;
using namespace cicerone::modeling;

namespace {

/// The true walls: a 4 m x 4 m square, corners at (0,0), (4,0), (4,4), (0,4).
std::vector<geometry::Segment2> square() {
  return {{{0, 0}, {4, 0}}, {{4, 0}, {4, 4}}, {{4, 4}, {0, 4}}, {{0, 4}, {0, 0}}};
}

}  // namespace

TEST(PlanEvaluator, APlanShiftedByThreeCentimetres) {
  FloorPlan plan;
  plan.walls = {fixtures::wall(1, 0.03, 0, 4.03, 0), fixtures::wall(2, 4.03, 0, 4.03, 4),
                fixtures::wall(3, 4.03, 4, 0.03, 4), fixtures::wall(4, 0.03, 4, 0.03, 0)};
  const PlanEvaluation e = evaluatePlan(plan, square());
  EXPECT_EQ(e.true_vertices, 4);
  EXPECT_EQ(e.missed_vertices, 0);
  EXPECT_NEAR(e.median_vertex_error, 0.03, 1e-9);
  EXPECT_NEAR(e.p95_vertex_error, 0.03, 1e-9);
  // The best rigid fit undoes the shift exactly.
  EXPECT_NEAR(e.best_alignment.x(), -0.03, 1e-9);
  EXPECT_NEAR(e.best_alignment.y(), 0.0, 1e-9);
  EXPECT_NEAR(e.best_alignment.theta(), 0.0, 1e-9);
  EXPECT_NEAR(e.aligned_median_vertex_error, 0.0, 1e-9);
  ASSERT_EQ(e.recovery.size(), 4u);
  // The south and north walls slide along themselves: 3 cm of their 4 m are not covered.
  EXPECT_NEAR(e.recovery[0].fraction, 3.97 / 4.0, 0.003);
  EXPECT_NEAR(e.recovery[1].fraction, 1.0, 1e-9) << "3 cm across is within 10 cm";
  EXPECT_NEAR(e.worst_recovery, 3.97 / 4.0, 0.003);
  EXPECT_TRUE(e.spurious_walls.empty());
  EXPECT_NEAR(e.spurious_length, 0.06, 0.005) << "the 3 cm overhangs";
}

TEST(PlanEvaluator, MissingPartsSpuriousWallsAndWrongAngles) {
  FloorPlan plan;
  plan.walls = {fixtures::wall(1, 0, 0, 3, 0),  // 1 m of the south wall missing
                fixtures::wall(2, 4, 0, 4, 4), fixtures::wall(3, 4, 4, 0, 4),
                fixtures::wall(4, 0, 4, 0, 0),
                fixtures::wall(5, 1, 1, 2, 2),        // 1.41 m in the middle of the room: spurious
                fixtures::wall(6, 2, 2.5, 2.3, 2.5),  // 0.3 m: too short to count
                // Along the east wall but 20 degrees off: does not recover it, and is spurious.
                fixtures::wall(7, 3.9, 0.5, 3.9 + 2 * std::sin(0.35), 0.5 + 2 * std::cos(0.35))};
  const PlanEvaluation e = evaluatePlan(plan, square());
  EXPECT_NEAR(e.recovery[0].fraction, 0.75, 0.003);
  EXPECT_NEAR(e.total_recovery, 15.0 / 16.0, 0.003);
  EXPECT_EQ(e.spurious_walls, (std::vector<int>{5, 7}));
  // (4, 0) is 1 m from the nearest plan end on the south wall, but wall 2 ends there.
  EXPECT_EQ(e.missed_vertices, 0);
  EXPECT_NEAR(e.median_vertex_error, 0.0, 1e-9);
}

TEST(PlanEvaluator, TheBestRigidFitUndoesATurnedMapFrame) {
  FloorPlan truth_plan;
  truth_plan.walls = {fixtures::wall(1, 0, 0, 4, 0), fixtures::wall(2, 4, 0, 4, 4),
                      fixtures::wall(3, 4, 4, 0, 4), fixtures::wall(4, 0, 4, 0, 0)};
  // SLAM put the map frame 1 degree and (2, -1) cm off.
  const geometry::Pose2 off(0.02, -0.01, 0.01745);
  const PlanEvaluation e = evaluatePlan(transformPlan(truth_plan, off), square());
  EXPECT_GT(e.median_vertex_error, 0.02);
  EXPECT_NEAR(e.aligned_median_vertex_error, 0.0, 1e-9);
  EXPECT_NEAR(e.best_alignment.theta(), -0.01745, 1e-9);
}

// A perfect plan in a map frame turned by 3 degrees: at 4 m from the origin its walls are
// 0.2 m off the truth, partly unrecovered and spurious; once fitted, all recovered, none spurious.
TEST(PlanEvaluator, WallFiguresAreAlsoGivenAfterTheBestRigidFit) {
  FloorPlan truth_plan;
  truth_plan.walls = {fixtures::wall(1, 0, 0, 4, 0), fixtures::wall(2, 4, 0, 4, 4),
                      fixtures::wall(3, 4, 4, 0, 4), fixtures::wall(4, 0, 4, 0, 0)};
  const PlanEvaluation e = evaluatePlan(transformPlan(truth_plan, geometry::Pose2(0.0, 0.0, 0.0524)), square());
  EXPECT_LT(e.worst_recovery, 0.9);
  EXPECT_GT(e.spurious_walls.size(), 0u);
  EXPECT_NEAR(e.aligned_worst_recovery, 1.0, 1e-9);
  EXPECT_NEAR(e.aligned_total_recovery, 1.0, 1e-9);
  EXPECT_EQ(e.aligned_spurious_walls, 0u);
  EXPECT_NEAR(e.aligned_spurious_length, 0.0, 1e-9);
}

TEST(PlanEvaluator, TransformPlanMovesIntoTheWorldFrame) {
  FloorPlan plan;
  plan.walls = {fixtures::wall(1, 0, 0, 1, 0)};
  const FloorPlan world = transformPlan(plan, geometry::Pose2(2, 3, M_PI / 2));
  EXPECT_NEAR((world.walls[0].a - Eigen::Vector2d(2, 3)).norm(), 0, 1e-12);
  EXPECT_NEAR((world.walls[0].b - Eigen::Vector2d(2, 4)).norm(), 0, 1e-12);
}

TEST(PlanEvaluator, Quantiles) {
  EXPECT_DOUBLE_EQ(quantile({}, 0.5), 0.0);
  EXPECT_DOUBLE_EQ(quantile({3, 1, 2}, 0.5), 2.0);
  EXPECT_DOUBLE_EQ(quantile({0, 10}, 0.95), 9.5);
}
