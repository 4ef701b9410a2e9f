#pragma once

#include <Eigen/Core>
#include <vector>

namespace cicerone::modeling {

/// Computed walls get ids below this, walls that the curator creates (AddWall, SplitWall) get ids
/// from it up. The two ranges never meet, so a re-run of the extraction can hand out new ids
/// without ever taking one that an edit refers to.
inline constexpr int kFirstEditId = 1'000'000;

/// Which end of a wall.
enum class WallEnd { A, B };

/// One straight wall, seen from above: a segment in the map frame (metres).
struct Wall {
  int id = 0;  ///< stable across re-runs of the extraction (see reconcileIds)
  Eigen::Vector2d a = Eigen::Vector2d::Zero();
  Eigen::Vector2d b = Eigen::Vector2d::Zero();
  double height = 3.0;
  int support = 0;          ///< scan points that the wall was fitted to (0: drawn by the curator)
  double confidence = 0.0;  ///< in [0, 1]: how much of its length was observed, and how often

  double length() const { return (b - a).norm(); }
  const Eigen::Vector2d& end(WallEnd e) const { return e == WallEnd::A ? a : b; }
  Eigen::Vector2d& end(WallEnd e) { return e == WallEnd::A ? a : b; }
  /// Unit direction from a to b (x axis for a degenerate wall).
  Eigen::Vector2d direction() const;
};

/// Where wall ends meet: an L or T junction (or more walls).
struct Corner {
  int id = 0;  ///< derived from the lowest (wall id, end) that meets here, so stable with the walls
  Eigen::Vector2d position = Eigen::Vector2d::Zero();
  std::vector<int> walls;  ///< ids of the walls that end here or pass through (T junction)
};

/// A gap between two collinear walls that is wide enough to be a door or passage.
struct Opening {
  int wall_a = 0;                               ///< the wall on one side
  int wall_b = 0;                               ///< the wall on the other side
  Eigen::Vector2d a = Eigen::Vector2d::Zero();  ///< the end of wall_a at the gap
  Eigen::Vector2d b = Eigen::Vector2d::Zero();  ///< the end of wall_b at the gap
  double width() const { return (b - a).norm(); }
};

/// The floor plan: the walls are the truth; corners and openings are derived from them
/// (deriveTopology), so that an edit of a wall can never leave them out of date.
struct FloorPlan {
  std::vector<Wall> walls;
  std::vector<Corner> corners;
  std::vector<Opening> openings;

  const Wall* findWall(int id) const;
  Wall* findWall(int id);
  /// The lowest computed id that no wall uses yet (>= 1, < kFirstEditId).
  int nextComputedId() const;
};

/// How walls are joined when corners and openings are derived.
struct TopologyOptions {
  double corner_tolerance = 0.02;  ///< ends this close (or this close to a wall) meet there
  /// m: wider gaps between collinear walls are no opening (3 m joined rooms across Intel's
  /// corridors; double doors are under 2 m).
  double max_opening_width = 2.0;
  double collinear_angle = 0.087;  ///< rad (5 degrees)
  double collinear_offset = 0.08;  ///< m, distance of one wall's end from the other's line
};

/// Recomputes plan.corners and plan.openings from plan.walls.
void deriveTopology(FloorPlan& plan, const TopologyOptions& options = {});

}  // namespace cicerone::modeling
