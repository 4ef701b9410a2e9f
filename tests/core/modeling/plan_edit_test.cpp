#include <gtest/gtest.h>

#include <chrono>
#include <cstdio>

#include "core/modeling/id_reconciliation.h"
#include "core/modeling/plan_edit.h"
#include "plan_fixtures.h"

using namespace cicerone::modeling;

TEST(PlanEdit, MovingACornerDragsTheOtherWallAlong) {
  const FloorPlan computed = fixtures::roomPlan();
  const FloorPlan plan = applyEdits(computed, {edit::MoveEndpoint{3, WallEnd::B, {6.5, 4.5}}});
  EXPECT_EQ(plan.findWall(3)->b, Eigen::Vector2d(6.5, 4.5));
  EXPECT_EQ(plan.findWall(4)->a, Eigen::Vector2d(6.5, 4.5));
  // Only that end: without with_connected the other wall stays and the corner comes apart.
  const FloorPlan alone =
      applyEdits(computed, {edit::MoveEndpoint{3, WallEnd::B, {6.5, 4.5}, false}});
  EXPECT_EQ(alone.findWall(4)->a, Eigen::Vector2d(6, 4));
  EXPECT_EQ(alone.corners.size(), computed.corners.size() - 1);
  // The computed plan itself is never changed.
  EXPECT_EQ(computed.findWall(3)->b, Eigen::Vector2d(6, 4));
}

TEST(PlanEdit, SplitMergeDeleteAddAndHeight) {
  const FloorPlan computed = fixtures::roomPlan();
  const int id = nextEditId({});
  std::vector<PlanEdit> edits{edit::SplitWall{3, {6.0, 1.0}, id, id + 1}};
  FloorPlan plan = applyEdits(computed, edits);
  ASSERT_EQ(plan.walls.size(), 7u);
  EXPECT_EQ(plan.findWall(3), nullptr);
  EXPECT_EQ(plan.findWall(id)->b, Eigen::Vector2d(6, 1));
  EXPECT_EQ(plan.findWall(id + 1)->a, Eigen::Vector2d(6, 1));
  EXPECT_EQ(plan.findWall(id)->support + plan.findWall(id + 1)->support, 100);
  EXPECT_EQ(nextEditId(edits), id + 2);

  edits.push_back(edit::MergeWalls{id, id + 1});
  plan = applyEdits(computed, edits);
  ASSERT_EQ(plan.walls.size(), 6u);
  EXPECT_EQ(plan.findWall(id)->a, Eigen::Vector2d(6, 0));
  EXPECT_EQ(plan.findWall(id)->b, Eigen::Vector2d(6, 4));

  edits.push_back(edit::DeleteWall{6});
  edits.push_back(edit::AddWall{nextEditId(edits), {1, 1}, {1, 3}, 2.5});
  edits.push_back(edit::SetHeight{4, 4.2});
  plan = applyEdits(computed, edits);
  EXPECT_EQ(plan.findWall(6), nullptr);
  ASSERT_NE(plan.findWall(id + 2), nullptr);
  EXPECT_EQ(plan.findWall(id + 2)->height, 2.5);
  EXPECT_EQ(plan.findWall(4)->height, 4.2);
  EXPECT_EQ(plan.corners.size(), 4u) << "the T junction went with wall 6";

  // Undo is dropping the last edit.
  edits.pop_back();
  EXPECT_EQ(applyEdits(computed, edits).findWall(4)->height, 3.0);
  edits.pop_back();
  EXPECT_EQ(applyEdits(computed, edits).findWall(id + 2), nullptr);
}

TEST(PlanEdit, EditsThatNoLongerApplyAreSkippedAndReported) {
  const FloorPlan computed = fixtures::roomPlan();
  std::vector<SkippedEdit> skipped;
  const FloorPlan plan =
      applyEdits(computed,
                 {edit::DeleteWall{42}, edit::SetHeight{1, -1.0},
                  edit::AddWall{2, {0, 0}, {1, 1}, 3.0}, edit::SetHeight{1, 3.5}},
                 &skipped);
  ASSERT_EQ(skipped.size(), 3u);
  EXPECT_EQ(skipped[0].index, 0u);
  EXPECT_EQ(skipped[2].reason, "id 2 is taken");
  EXPECT_EQ(plan.findWall(1)->height, 3.5) << "the others still apply";
}

TEST(PlanEdit, TheCuratorsEditsSurviveAReRunOfTheExtraction) {
  const FloorPlan first_run = fixtures::roomPlan();
  // She deletes the inner wall, raises the east wall, drags the north-east corner, draws a
  // wall the extraction missed and splits the north wall.
  const std::vector<PlanEdit> edits{
      edit::DeleteWall{6}, edit::SetHeight{3, 4.0}, edit::MoveEndpoint{3, WallEnd::B, {6.2, 4.0}},
      edit::AddWall{kFirstEditId, {4, 1}, {5, 1}, 3.0},
      edit::SplitWall{4, {1.0, 4.0}, kFirstEditId + 1, kFirstEditId + 2}};
  const FloorPlan seen_then = applyEdits(first_run, edits);

  // The re-run sees the same walls a little differently: other ids and order, some walls turned
  // round, 1-2 cm off, and one new wall (a partition found this time).
  // Corners come out shared (the extraction joins ends exactly), just elsewhere.
  FloorPlan second_run;
  const double c00[] = {0.01, 0.0}, c60[] = {6.0, 0.01}, c64[] = {6.01, 4.01}, c04[] = {0.0, 3.99};
  second_run.walls = {fixtures::wall(1, c64[0], c64[1], c04[0], c04[1]),
                      fixtures::wall(2, c00[0], c00[1], 1.98, 0.0),
                      fixtures::wall(3, c60[0], c60[1], 3.02, 0.005),
                      fixtures::wall(4, 3.0, 2.03, 3.01, 4.0),
                      fixtures::wall(5, c64[0], c64[1], c60[0], c60[1]),
                      fixtures::wall(6, c04[0], c04[1], c00[0], c00[1]),
                      fixtures::wall(7, 1.0, 2.0, 2.0, 2.0)};
  const int kept = reconcileIds(first_run, second_run);
  EXPECT_EQ(kept, 6);
  const Wall* partition = nullptr;
  for (const auto& w : second_run.walls)
    if (w.a.y() == 2.0 && w.b.y() == 2.0) partition = &w;
  ASSERT_NE(partition, nullptr);
  EXPECT_EQ(partition->id, 7) << "a new wall gets an id above every old one";

  std::vector<SkippedEdit> skipped;
  const FloorPlan seen_now = applyEdits(second_run, edits, &skipped);
  EXPECT_TRUE(skipped.empty());
  EXPECT_EQ(seen_now.walls.size(), seen_then.walls.size() + 1);
  for (const auto& then : seen_then.walls) {
    const Wall* now = seen_now.findWall(then.id);
    ASSERT_NE(now, nullptr) << "wall " << then.id;
    EXPECT_LT((now->a - then.a).norm(), 0.03) << "wall " << then.id;
    EXPECT_LT((now->b - then.b).norm(), 0.03) << "wall " << then.id;
    EXPECT_EQ(now->height, then.height);
  }
  EXPECT_EQ(seen_now.findWall(3)->b, Eigen::Vector2d(6.2, 4.0))
      << "the dragged end is where she put it";
}

TEST(PlanEdit, DescribeNamesTheWall) {
  EXPECT_EQ(describe(edit::DeleteWall{7}), "delete wall 7");
  EXPECT_EQ(describe(edit::SplitWall{3, {1, 2}, 10, 11}),
            "split wall 3 at (1.00, 2.00) into 10 and 11");
}

// The 3D view will follow edits live (issue #6: under 100 ms after an edit for a 200-wall plan),
// and it re-applies the whole list each time: that must stay a small part of the budget.
TEST(PlanEdit, ReApplyingFiftyEditsToA200WallPlanIsFast) {
  FloorPlan computed;
  for (int i = 0; i < 200; ++i) {  // a grid of rooms: 100 horizontal and 100 vertical walls
    const double k = i % 100;
    computed.walls.push_back(i < 100 ? fixtures::wall(i + 1, 0, k * 0.5, 10, k * 0.5)
                                     : fixtures::wall(i + 1, k * 0.5, 0, k * 0.5, 10));
  }
  deriveTopology(computed);
  std::vector<PlanEdit> edits;
  for (int i = 0; i < 50; ++i) {
    edits.push_back(edit::SetHeight{i + 1, 3.5});
    if (i % 5 == 0)
      edits.push_back(edit::MoveEndpoint{120 + i, WallEnd::B, {10.0 + 0.1 * i, 10.2}});
  }
  const auto t0 = std::chrono::steady_clock::now();
  const FloorPlan plan = applyEdits(computed, edits);
  const double ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  EXPECT_EQ(plan.walls.size(), 200u);
  EXPECT_LT(ms, 30.0);
  std::printf("200 walls, %zu edits: %.2f ms\n", edits.size(), ms);
}
