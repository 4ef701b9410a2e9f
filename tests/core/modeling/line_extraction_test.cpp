// The extraction on analytic scenes: exact walls scanned with 1 cm noise from known poses.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "core/modeling/floor_plan_extractor.h"
#include "core/modeling/id_reconciliation.h"
#include "core/modeling/plan_edit.h"
#include "synthetic_scene.h"

using namespace cicerone;
using namespace cicerone::modeling;
using fixtures::SyntheticScene;

namespace {

/// A walk through the room: 16 poses on a loop 1-1.5 m from the walls, with people walking
/// across (two legs each, moving 0.3 m between scans, so never twice in the same place).
std::vector<MapScan> walkThrough(const SyntheticScene& scene, double w, double h, unsigned seed,
                                 const std::vector<SyntheticScene::Circle>& standing = {}) {
  std::mt19937 rng(seed);
  std::vector<MapScan> scans;
  for (int k = 0; k < 16; ++k) {
    const double a = 2 * M_PI * k / 16;
    const Eigen::Vector2d origin(w / 2 + (w / 2 - 1.3) * std::cos(a),
                                 h / 2 + (h / 2 - 1.2) * std::sin(a));
    std::vector<SyntheticScene::Circle> legs = standing;
    for (int person = 0; person < 3; ++person) {
      const Eigen::Vector2d c(0.8 + 0.3 * k + 1.5 * person, 0.7 + 1.3 * person + 0.05 * k);
      if (c.x() > w - 0.3) continue;
      legs.push_back({c, 0.06});
      legs.push_back({c + Eigen::Vector2d(0.25, 0.05), 0.06});
    }
    scans.push_back(scene.scan(origin, legs, rng));
  }
  return scans;
}

double distanceToNearestEnd(const FloorPlan& plan, const Eigen::Vector2d& p) {
  double best = 1e9;
  for (const auto& wall : plan.walls)
    best = std::min({best, (wall.a - p).norm(), (wall.b - p).norm()});
  return best;
}

const Corner* cornerNear(const FloorPlan& plan, const Eigen::Vector2d& p, double radius) {
  for (const auto& c : plan.corners)
    if ((c.position - p).norm() < radius) return &c;
  return nullptr;
}

}  // namespace

TEST(LineExtraction, SquareRoomWithADoorGivesFiveWallsAndExactCorners) {
  const double w = 6.0, h = 5.0;
  const SyntheticScene scene = fixtures::roomWithGap(w, h, 2.0, 3.0);  // a 1.0 m door
  ExtractionReport report;
  const FloorPlan plan = extractFloorPlan(walkThrough(scene, w, h, 1), nullptr, {}, &report);
  ASSERT_EQ(plan.walls.size(), 5u) << report.toString();
  for (const Eigen::Vector2d& c : {Eigen::Vector2d(0, 0), Eigen::Vector2d(w, 0),
                                   Eigen::Vector2d(w, h), Eigen::Vector2d(0, h)}) {
    const Corner* corner = cornerNear(plan, c, 0.05);
    ASSERT_NE(corner, nullptr) << "no corner at " << c.transpose();
    EXPECT_LT((corner->position - c).norm(), 0.005) << "corner at " << corner->position.transpose();
    EXPECT_EQ(corner->walls.size(), 2u);
  }
  // The door's jambs: wall ends, 1 cm noise and 0.5 degree beams 2-4 m away.
  EXPECT_LT(distanceToNearestEnd(plan, {2.0, 0.0}), 0.03);
  EXPECT_LT(distanceToNearestEnd(plan, {3.0, 0.0}), 0.03);
  ASSERT_EQ(plan.openings.size(), 1u);
  EXPECT_NEAR(plan.openings[0].width(), 1.0, 0.05);
  for (const auto& wall : plan.walls) {
    EXPECT_GT(wall.support, 100);
    EXPECT_GT(wall.confidence, 0.5);
    EXPECT_EQ(wall.height, 3.0);
  }
  EXPECT_EQ(report.walls, 5u);
}

TEST(LineExtraction, AGapNarrowerThanTheSettingIsClosed) {
  const double w = 6.0, h = 5.0;
  const SyntheticScene scene = fixtures::roomWithGap(w, h, 2.0, 2.5);  // 0.5 m < 0.7 m
  const FloorPlan plan = extractFloorPlan(walkThrough(scene, w, h, 2), nullptr);
  ASSERT_EQ(plan.walls.size(), 4u);
  EXPECT_TRUE(plan.openings.empty());
  // The south wall runs from corner to corner.
  bool found = false;
  for (const auto& wall : plan.walls)
    if (std::abs(wall.a.y()) < 0.01 && std::abs(wall.b.y()) < 0.01) {
      found = true;
      EXPECT_NEAR(std::min(wall.a.x(), wall.b.x()), 0.0, 0.005);
      EXPECT_NEAR(std::max(wall.a.x(), wall.b.x()), w, 0.005);
    }
  EXPECT_TRUE(found);
}

TEST(LineExtraction, TheDoorWidthSettingDecides) {
  const double w = 6.0, h = 5.0;
  const SyntheticScene scene = fixtures::roomWithGap(w, h, 2.0, 2.9);  // 0.9 m
  const auto scans = walkThrough(scene, w, h, 3);
  EXPECT_EQ(extractFloorPlan(scans, nullptr).walls.size(), 5u) << "0.9 m > 0.7 m: a door";
  ExtractionOptions wide;
  wide.walls.close_gap = 1.0;
  EXPECT_EQ(extractFloorPlan(scans, nullptr, wide).walls.size(), 4u) << "0.9 m < 1.0 m: closed";
}

TEST(LineExtraction, PeopleAndFurnitureDoNotBecomeWalls) {
  const double w = 8.0, h = 6.0;
  SyntheticScene scene = fixtures::roomWithGap(w, h, 3.0, 4.2);
  // A table, 1.2 m x 0.7 m: four straight sides, but furniture.
  const Eigen::Vector2d t0(5.0, 3.5), t1(6.2, 4.2);
  scene.walls.push_back({{t0.x(), t0.y()}, {t1.x(), t0.y()}});
  scene.walls.push_back({{t1.x(), t0.y()}, {t1.x(), t1.y()}});
  scene.walls.push_back({{t1.x(), t1.y()}, {t0.x(), t1.y()}});
  scene.walls.push_back({{t0.x(), t1.y()}, {t0.x(), t0.y()}});
  // Someone standing still through the whole walk, besides the people walking.
  const std::vector<SyntheticScene::Circle> standing{{{2.5, 2.0}, 0.07}, {{2.75, 2.05}, 0.07}};
  ExtractionReport report;
  const FloorPlan plan =
      extractFloorPlan(walkThrough(scene, w, h, 4, standing), nullptr, {}, &report);
  EXPECT_EQ(plan.walls.size(), 5u) << report.toString();
  for (const auto& wall : plan.walls) {
    // Every wall lies on the room's outline.
    const bool on_outline = (std::abs(wall.a.x()) < 0.02 && std::abs(wall.b.x()) < 0.02) ||
                            (std::abs(wall.a.x() - w) < 0.02 && std::abs(wall.b.x() - w) < 0.02) ||
                            (std::abs(wall.a.y()) < 0.02 && std::abs(wall.b.y()) < 0.02) ||
                            (std::abs(wall.a.y() - h) < 0.02 && std::abs(wall.b.y() - h) < 0.02);
    EXPECT_TRUE(on_outline) << "wall " << wall.id << ": " << wall.a.transpose() << " -> "
                            << wall.b.transpose();
  }
  EXPECT_GE(report.furniture, 3u) << "the table's sides";
}

TEST(LineExtraction, TheSameInputGivesTheSamePlan) {
  const SyntheticScene scene = fixtures::roomWithGap(6, 5, 2.0, 3.0);
  const auto scans = walkThrough(scene, 6, 5, 5);
  const FloorPlan p1 = extractFloorPlan(scans, nullptr), p2 = extractFloorPlan(scans, nullptr);
  ASSERT_EQ(p1.walls.size(), p2.walls.size());
  for (std::size_t i = 0; i < p1.walls.size(); ++i) {
    EXPECT_EQ(p1.walls[i].id, p2.walls[i].id);
    EXPECT_EQ(p1.walls[i].a, p2.walls[i].a);
    EXPECT_EQ(p1.walls[i].b, p2.walls[i].b);
  }
}

// The curator's edits on a real re-run: new scans (other noise, other people) of the same room,
// in which a partition has appeared, so the new extraction numbers its walls differently.
TEST(LineExtraction, TheCuratorsEditsSurviveARealReExtraction) {
  const double w = 6.0, h = 5.0;
  const SyntheticScene before = fixtures::roomWithGap(w, h, 2.0, 3.0);
  SyntheticScene after = before;
  after.walls.push_back({{1.0, 5.0}, {1.0, 3.8}});  // a partition hanging from the north wall
  const FloorPlan first = extractFloorPlan(walkThrough(before, w, h, 10), nullptr);
  ASSERT_EQ(first.walls.size(), 5u);
  auto find = [](const FloorPlan& plan, auto&& pred) -> const Wall* {
    for (const auto& wall : plan.walls)
      if (pred(wall)) return &wall;
    return nullptr;
  };
  auto east = [&](const Wall& x) {
    return std::abs(x.a.x() - w) < 0.02 && std::abs(x.b.x() - w) < 0.02;
  };
  auto north = [&](const Wall& x) {
    return std::abs(x.a.y() - h) < 0.02 && std::abs(x.b.y() - h) < 0.02;
  };
  auto west = [&](const Wall& x) { return std::abs(x.a.x()) < 0.02 && std::abs(x.b.x()) < 0.02; };
  auto south_left = [&](const Wall& x) {
    return std::abs(x.a.y()) < 0.02 && std::abs(x.b.y()) < 0.02 && std::max(x.a.x(), x.b.x()) < 2.1;
  };
  const Wall* north_wall = find(first, north);
  ASSERT_NE(north_wall, nullptr);
  const WallEnd north_west_end = north_wall->a.x() < north_wall->b.x() ? WallEnd::A : WallEnd::B;
  const std::vector<PlanEdit> edits{edit::SetHeight{find(first, east)->id, 4.5},
                                    edit::DeleteWall{find(first, south_left)->id},
                                    edit::MoveEndpoint{north_wall->id, north_west_end, {-0.3, 5.0}},
                                    edit::AddWall{kFirstEditId, {4.0, 1.0}, {4.0, 2.0}, 2.0}};

  FloorPlan second = extractFloorPlan(walkThrough(after, w, h, 11), nullptr);
  ASSERT_EQ(second.walls.size(), 6u);
  const FloorPlan unreconciled = applyEdits(second, edits);
  EXPECT_NE(find(unreconciled, east)->height, 4.5) << "without reconciled ids the edit misses";
  EXPECT_EQ(reconcileIds(first, second), 5);
  std::vector<SkippedEdit> skipped;
  const FloorPlan seen = applyEdits(second, edits, &skipped);
  EXPECT_TRUE(skipped.empty());
  EXPECT_EQ(find(seen, east)->height, 4.5);
  EXPECT_EQ(find(seen, south_left), nullptr) << "the deleted wall stays deleted";
  EXPECT_EQ(seen.walls.size(), 6u) << "6 found, one deleted, one drawn";
  const Wall* west_wall = find(seen, [](const Wall& x) {
    return x.a == Eigen::Vector2d(-0.3, 5.0) || x.b == Eigen::Vector2d(-0.3, 5.0);
  });
  ASSERT_NE(west_wall, nullptr);
  EXPECT_FALSE(west(*west_wall)) << "the west wall's end went along with the dragged corner";
  ASSERT_NE(seen.findWall(kFirstEditId), nullptr);
  const Wall* partition = find(seen, [](const Wall& x) {
    return std::abs(x.a.x() - 1.0) < 0.02 && std::abs(x.b.x() - 1.0) < 0.02;
  });
  ASSERT_NE(partition, nullptr);
  EXPECT_EQ(partition->id, first.nextComputedId()) << "the new wall gets a new id";
}
