#pragma once

#include <Eigen/Core>
#include <vector>

#include "core/geometry/pose2.h"
#include "core/slam/probability_grid.h"
#include "core/topology/grid_route_planner.h"
#include "core/topology/hybrid_map.h"

namespace cicerone::topology {

struct CompletionOptions {
  /// m: the route is the robot's own driven path, simplified so that it stays this close to it
  /// (the path is known to be free; a chord that cuts a corner by more might not be).
  double simplify_tolerance = 0.03;
  GridRouteOptions grid;
};

/// One R-node to revisit, and the way there from the previous stop (map frame; the last point
/// is the node).
struct CompletionStop {
  int node_id = 0;
  std::vector<Eigen::Vector2d> route;
  double length = 0.0;  ///< m along the route
  /// Planned through the SLAM map's free space (A*); false: along the driven path, where the
  /// grid had no way (or there was no grid).
  bool on_grid = false;
};

struct CompletionPlan {
  std::vector<CompletionStop> stops;
  double length = 0.0;  ///< m, the whole drive
};

/// Map completion (Human Augmented Mapping): R-nodes have only a front image; this plan takes
/// the robot back to each R-node without a complete look-around (8 views), in the order they
/// lie along its path from where it stands (the nearest first, so the path is driven once,
/// backwards). Each leg is planned through the SLAM map's free space (`grid`, A* keeping away
/// from walls and through the middle of doors); where the grid has no way, or without a grid,
/// the leg follows the optimised trajectory the robot drove while following the curator (that
/// way was free when it passed). `trajectory` is the SLAM trajectory by anchor key (oldest
/// first, the robot's pose last). U-nodes are never in the plan: they are the curator's.
CompletionPlan planCompletion(const HybridMap& map, const std::vector<geometry::Pose2>& trajectory,
                              const slam::ProbabilityGrid* grid,
                              const CompletionOptions& options = {});

/// Douglas-Peucker on a polyline: the fewest points that keep every dropped point within
/// `tolerance` of the simplified line. The ends always stay.
std::vector<Eigen::Vector2d> simplifyPolyline(const std::vector<Eigen::Vector2d>& points,
                                              double tolerance);

}  // namespace cicerone::topology
