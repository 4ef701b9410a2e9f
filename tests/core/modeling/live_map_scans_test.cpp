// The live path: a SLAM map view (submap images) turned back into scans by casting beams from the
// trajectory, then the usual extraction.
#include <gtest/gtest.h>

#include <cmath>

#include "core/modeling/floor_plan_extractor.h"
#include "core/modeling/live_map_scans.h"
#include "core/slam/map_compositor.h"
#include "core/slam/slam_map_view.h"

using namespace cicerone;
using modeling::FloorPlan;

namespace {

constexpr double kRes = 0.05;
constexpr int kSide = 320;

/// An 8 x 6 m room with corners (0, 0) and (8, 6), a 1.2 m door in the south wall from x = 3 to
/// 4.2 (seen through: free), walls 2 cells thick centred on the lines, unknown outside. One
/// submap image, 16 m square, whose grid frame is turned by `angle` about the room's centre.
slam::SubmapImage roomImage(double angle) {
  slam::SubmapImage image;
  image.resolution = kRes;
  image.width = image.height = kSide;  // 16 m: the room in any turn
  image.T_map_grid = geometry::Pose2(4.0, 3.0, angle) * geometry::Pose2(-8.0, -8.0, 0.0);
  auto pixels =
      std::make_shared<std::vector<std::uint8_t>>(kSide * kSide, slam::SubmapImage::kUnknownPixel);
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x) {
      const Eigen::Vector2d p =
          image.T_map_grid * Eigen::Vector2d((x + 0.5) * kRes, (y + 0.5) * kRes);
      const double d = std::min(
          {std::abs(p.x()), std::abs(p.x() - 8.0), std::abs(p.y()), std::abs(p.y() - 6.0)});
      const bool inside = p.x() > -0.05 && p.x() < 8.05 && p.y() > -0.05 && p.y() < 6.05;
      if (!inside) continue;
      const bool door = std::abs(p.y()) < 0.06 && p.x() > 3.0 && p.x() < 4.2;
      (*pixels)[std::size_t(y) * kSide + std::size_t(x)] = (d < 0.05 && !door) ? 0 : 254;
    }
  image.pixels = pixels;
  return image;
}

std::vector<geometry::Pose2> path() {
  std::vector<geometry::Pose2> poses;
  for (int i = 0; i <= 60; ++i) poses.emplace_back(1.0 + 0.1 * i, 2.0 + 0.03 * i, 0.1 * i);
  return poses;
}

const modeling::Wall* wallNear(const FloorPlan& plan, const Eigen::Vector2d& a,
                               const Eigen::Vector2d& b) {
  for (const auto& w : plan.walls)
    if (((w.a - a).norm() < 0.08 && (w.b - b).norm() < 0.08) ||
        ((w.a - b).norm() < 0.08 && (w.b - a).norm() < 0.08))
      return &w;
  return nullptr;
}

}  // namespace

TEST(LiveMapScans, TheRoomOfALiveMapComesBackAsItsWalls) {
  for (double angle : {0.0, 0.3}) {
    slam::SlamMapView view;
    view.submaps.push_back(roomImage(angle));
    view.trajectory = path();
    const slam::ProbabilityGrid grid = modeling::gridFromSlamView(view);
    const auto scans = modeling::castScans(grid, view.trajectory);
    ASSERT_GT(scans.size(), 20u);
    ASSERT_GT(scans.front().points.size(), 600u);  // 720 beams, a few through the door
    modeling::ExtractionReport report;
    FloorPlan plan = modeling::extractFloorPlan(scans, &grid, {}, &report);
    SCOPED_TRACE(report.toString());
    // A wall oblique to the grid is a staircase of cells: short pieces of it come out a few
    // degrees off, lying on the wall itself. They go.
    const std::size_t extracted = plan.walls.size();
    const std::size_t dropped = modeling::removeWallsOnLongerWalls(plan);
    EXPECT_EQ(extracted - dropped, plan.walls.size());
    if (angle == 0.0) {
      EXPECT_EQ(dropped, 0u);
    }
    // Straight: exactly the 5 walls. Turned 0.3 rad: the 5 walls and at most one short
    // piece left of the staircase, under 1 m.
    if (angle == 0.0) {
      ASSERT_EQ(plan.walls.size(), 5u);
    } else {
      ASSERT_GE(plan.walls.size(), 5u);
      ASSERT_LE(plan.walls.size(), 6u);
      std::size_t short_pieces = 0;
      for (const auto& w : plan.walls) short_pieces += w.length() < 1.0;
      EXPECT_EQ(short_pieces, plan.walls.size() - 5);
    }
    // The walls' faces, within a few cm: the beams stop in the first wall cell.
    EXPECT_TRUE(wallNear(plan, {0, 0}, {3.0, 0}));
    EXPECT_TRUE(wallNear(plan, {4.2, 0}, {8, 0}));
    EXPECT_TRUE(wallNear(plan, {8, 0}, {8, 6}));
    EXPECT_TRUE(wallNear(plan, {8, 6}, {0, 6}));
    EXPECT_TRUE(wallNear(plan, {0, 6}, {0, 0}));
    if (angle == 0.0) {
      EXPECT_EQ(plan.corners.size(), 4u);
      EXPECT_EQ(plan.openings.size(), 1u);
    }
  }
}

TEST(LiveMapScans, TheCompositeAndTheLiveSubmapsAreOneMap) {
  // The same room as a finished composite (axis-aligned) plus nothing live: the same walls.
  const slam::SubmapImage image = roomImage(0.0);
  slam::SlamMapView view;
  auto composite = std::make_shared<slam::CompositeImage>(slam::compositeSubmaps({image}, kRes));
  view.composite = composite;
  slam::SubmapImage finished = image;
  finished.pixels = nullptr;  // already in the composite
  finished.finished = true;
  view.submaps.push_back(finished);
  view.trajectory = path();
  const slam::ProbabilityGrid grid = modeling::gridFromSlamView(view);
  const FloorPlan plan =
      modeling::extractFloorPlan(modeling::castScans(grid, view.trajectory), &grid);
  EXPECT_EQ(plan.walls.size(), 5u);
}

TEST(LiveMapScans, CastingCanBeCancelled) {
  slam::SlamMapView view;
  view.submaps.push_back(roomImage(0.0));
  const slam::ProbabilityGrid grid = modeling::gridFromSlamView(view);
  std::size_t calls = 0;
  const auto scans = modeling::castScans(grid, path(), {}, [&](std::size_t done, std::size_t) {
    ++calls;
    return done < 3;
  });
  EXPECT_TRUE(scans.empty());
  EXPECT_EQ(calls, 3u);
  // An empty view gives an empty grid and no scans, not a crash.
  const slam::ProbabilityGrid empty = modeling::gridFromSlamView(slam::SlamMapView{});
  EXPECT_TRUE(modeling::castScans(empty, path()).empty() ||
              modeling::castScans(empty, path()).front().points.empty());
}
