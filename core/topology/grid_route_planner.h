#pragma once

#include <Eigen/Core>
#include <optional>
#include <vector>

#include "core/slam/probability_grid.h"

namespace cicerone::topology {

struct GridRouteOptions {
  /// m: cells nearer than this to an occupied one are not driven: the base's radius (0.28 m)
  /// and 8 cm for the map's cells and the driver's tracking error.
  double min_clearance = 0.36;
  /// m: nearer than this to anything costs extra, so routes keep to the middle of doors and
  /// corridors (a 1.2 m door leaves 0.6 m either side).
  double comfort_clearance = 0.7;
  double clearance_weight = 4.0;  ///< extra cost per metre at zero margin, growing linearly
  float occupied = 0.65f;         ///< P(occupied) from which a cell is an obstacle
  /// P(occupied) below which a cell was seen free; unknown cells are never driven into.
  float seen_free = 0.5f;
  /// m: a start or goal in a cell too near an obstacle (the robot stood beside a wall) is
  /// joined to the nearest drivable cell within this distance.
  double escape = 0.5;
};

/// Shortest routes through the SLAM map's free space for the robot alone (map completion), by
/// A* on the grid's cells: only cells seen free, at least `min_clearance` from every occupied
/// cell, with a cost that keeps away from obstacles. Written here rather than taken from a
/// library: the few dozen lines of A* over a distance map need no planning framework (OMPL,
/// Nav2), which would bring ROS-sized dependencies for one function.
class GridRoutePlanner {
 public:
  GridRoutePlanner(const slam::ProbabilityGrid& grid, GridRouteOptions options = {});

  /// Cell centres from `from` to `to` (both included), or nullopt when no drivable way joins
  /// them.
  std::optional<std::vector<Eigen::Vector2d>> route(const Eigen::Vector2d& from,
                                                    const Eigen::Vector2d& to) const;
  /// m to the nearest occupied cell (a large value where there is none near).
  double clearance(const Eigen::Vector2d& p) const;

 private:
  int index(int x, int y) const { return y * width_ + x; }
  bool drivable(int i) const {
    return free_[std::size_t(i)] && clearance_[std::size_t(i)] >= options_.min_clearance;
  }
  /// The nearest drivable cell within `escape` of cell c, or -1.
  int nearestDrivable(const Eigen::Array2i& c) const;

  GridRouteOptions options_;
  double resolution_;
  Eigen::Vector2d origin_;
  int width_, height_;
  std::vector<std::uint8_t> free_;  ///< seen free
  std::vector<float> clearance_;    ///< m to the nearest occupied cell (chamfer distance)
};

}  // namespace cicerone::topology
