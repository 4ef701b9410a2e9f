#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "core/modeling/extraction_options.h"
#include "core/modeling/floor_plan.h"
#include "core/modeling/map_scan.h"
#include "core/slam/probability_grid.h"

namespace cicerone::modeling {

/// What the extraction did, for the command line and the docs.
struct ExtractionReport {
  std::size_t scans = 0;
  std::size_t points = 0;
  std::size_t unconfirmed = 0;  ///< rejected by the occupancy grid (moving people)
  std::size_t outliers = 0;     ///< rejected by the statistical filter
  std::size_t scan_segments = 0;
  std::size_t lines = 0;
  std::size_t candidates = 0;  ///< walls before furniture groups were dropped
  std::size_t furniture = 0;   ///< walls dropped as small groups
  std::size_t walls = 0;
  double seconds = 0.0;
  double filter_seconds = 0.0, segment_seconds = 0.0, merge_seconds = 0.0, wall_seconds = 0.0;
  std::string toString() const;
};

/// The floor plan of scans placed in the map frame: filters (occupancy-grid confirmation if a
/// grid is given, statistical outliers), split-and-merge per scan, merging across scans with a
/// total-least-squares refit, gaps closed or kept open, corners joined, furniture dropped.
/// Wall ids are 1..n in a deterministic order (give them the previous run's ids with
/// reconcileIds). Deterministic for a given input.
FloorPlan extractFloorPlan(const std::vector<MapScan>& scans, const slam::ProbabilityGrid* grid,
                           const ExtractionOptions& options = {},
                           ExtractionReport* report = nullptr);

}  // namespace cicerone::modeling
