// Walls from one line of returns: which gaps are doors.
#include <gtest/gtest.h>

#include "core/modeling/wall_builder.h"

using namespace cicerone;
using namespace cicerone::modeling;

namespace {

/// The south wall y = 0 from x = 0 to 8 with a 1.2 m door (x 3.0-4.2), a return every 1 cm
/// in each of 10 scans, and `blob`: returns on the line in the doorway (x from, to).
struct OneLine {
  PointStore store;
  std::vector<ScanSegment> segments;
  std::vector<LineCluster> lines{1};

  explicit OneLine(std::pair<double, double> blob = {0.0, 0.0}) {
    for (int scan = 0; scan < 10; ++scan) {
      ScanSegment piece;
      piece.scan = scan;
      auto add = [&](double x) {
        const Eigen::Vector2d p(x, 0.001 * ((scan % 3) - 1));
        piece.points.push_back(std::uint32_t(store.points.size()));
        store.points.push_back(p);
        store.scan.push_back(scan);
        piece.fit.add(p);
        lines[0].fit.add(p);
      };
      for (double x = 0.0; x <= 8.0 + 1e-9; x += 0.01)
        if (x < 3.0 || x > 4.2 || (x >= blob.first && x <= blob.second)) add(x);
      lines[0].segments.push_back(std::uint32_t(segments.size()));
      segments.push_back(piece);
    }
    lines[0].a = {0.0, 0.0};
    lines[0].b = {8.0, 0.0};
  }
};

/// A 5 cm grid: the wall occupied, the doorway and the room before it seen free.
slam::ProbabilityGrid gridWithDoor() {
  slam::ProbabilityGrid grid(0.05, {4.0, 0.0});
  grid.growToInclude({-1.0, -1.0});
  grid.growToInclude({9.0, 1.0});
  grid.beginUpdate();
  for (double x = 0.0; x <= 8.0; x += 0.02)
    for (double y = -0.5; y <= 0.5; y += 0.02)
      grid.applyLogOdds(grid.cellIndex({x, y}), slam::ProbabilityGrid::logOddsValue(
                                                    std::abs(y) < 0.03 && (x < 3.0 || x > 4.2) ? 0.9f : 0.2f));
  return grid;
}

}  // namespace

TEST(WallBuilder, ADoorSeenThroughSplitsTheWall) {
  const OneLine line;
  const auto grid = gridWithDoor();
  EXPECT_EQ(buildWalls(line.lines, line.segments, line.store, &grid, {}).size(), 2u);
}

// The museum's live map (session 12): a visitor had stood in a 1.1 m doorway long enough for a
// cell of her to be mapped, on the wall's line; split by it, the door's two halves were
// narrower than a door and were closed, and one wall ran 15 m across it. A leg-sized cluster
// alone in a gap the robot saw through no longer splits it.
TEST(WallBuilder, SomeoneWhoStoodInADoorwayDoesNotCloseIt) {
  const OneLine line({3.50, 3.58});
  const auto grid = gridWithDoor();
  const auto walls = buildWalls(line.lines, line.segments, line.store, &grid, {});
  ASSERT_EQ(walls.size(), 2u);
  EXPECT_NEAR(std::max(walls[0].a.x(), walls[0].b.x()), 3.0, 0.02);
  EXPECT_NEAR(std::min(walls[1].a.x(), walls[1].b.x()), 4.2, 0.02);
  // Without a grid nothing says the gap was seen through: the cluster splits it as before, and
  // two gaps narrower than a door are closed (an occlusion).
  EXPECT_EQ(buildWalls(line.lines, line.segments, line.store, nullptr, {}).size(), 1u);
  // A stretch of wall longer than a leg in the doorway is wall (a door half closed).
  const OneLine half_closed({3.3, 3.7});
  EXPECT_EQ(buildWalls(half_closed.lines, half_closed.segments, half_closed.store, &grid, {}).size(), 1u);
}
