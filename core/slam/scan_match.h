#pragma once

#include <Eigen/Core>
#include <vector>

#include "core/geometry/pose2.h"
#include "core/slam/probability_grid.h"

namespace cicerone::slam {

/// The result of a scan matcher: the pose of the scan in the grid's frame and its score, the
/// mean occupancy probability at the transformed points (0.1 ... 0.97).
struct ScanMatch {
  geometry::Pose2 pose;
  double score = 0.0;
};

/// Mean probability of `points` (scan frame) placed at `pose` in `grid`.
double scoreScan(const ProbabilityGrid& grid, const geometry::Pose2& pose,
                 const std::vector<Eigen::Vector2f>& points);

/// The angular step at which the farthest point moves by about one cell.
double angularSearchStep(double resolution, const std::vector<Eigen::Vector2f>& points);

}  // namespace cicerone::slam
