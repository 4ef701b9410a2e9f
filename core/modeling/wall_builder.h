#pragma once

#include <Eigen/Core>
#include <vector>

#include "core/modeling/extraction_options.h"
#include "core/modeling/point_store.h"
#include "core/modeling/segment_merger.h"
#include "core/slam/probability_grid.h"

namespace cicerone::modeling {

/// A wall as the extraction found it, before corners are joined and ids are given.
struct WallCandidate {
  Eigen::Vector2d a = Eigen::Vector2d::Zero();
  Eigen::Vector2d b = Eigen::Vector2d::Zero();
  int support = 0;        ///< inlier points
  int scans = 0;          ///< distinct scans among them
  double coverage = 0.0;  ///< fraction of its length with returns on it
  double length() const { return (b - a).norm(); }
};

/// Turns each line into walls: refits the line over the points near it (total least squares
/// over inliers, twice), finds the observed parts along it, closes gaps narrower than
/// close_gap (and, given a grid, wider gaps that were never seen through), splits at the others
/// (doors), and keeps the walls with enough length, points and scans.
std::vector<WallCandidate> buildWalls(const std::vector<LineCluster>& lines,
                                      const std::vector<ScanSegment>& segments,
                                      const PointStore& store, const slam::ProbabilityGrid* grid,
                                      const WallOptions& options);

}  // namespace cicerone::modeling
