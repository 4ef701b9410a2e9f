#pragma once

#include <cstddef>
#include <functional>
#include <vector>

#include "core/geometry/pose2.h"
#include "core/modeling/floor_plan.h"
#include "core/modeling/map_scan.h"
#include "core/slam/probability_grid.h"

namespace cicerone::slam {
struct SlamMapView;
}

namespace cicerone::modeling {

/// How a live session's SLAM map is turned into the extraction's input. A live snapshot holds the
/// optimised trajectory and the map's images, not the scans themselves: the scans are taken again
/// from the map, by casting beams from the trajectory's poses into the occupancy grid.
struct LiveScanOptions {
  double beam_increment = 0.00873;  ///< rad between cast beams (0.5 degrees)
  double max_range = 20.0;          ///< m, as ScanSelectionOptions::max_range
  double min_travel = 0.15;         ///< m: a pose is used after this much motion
  double min_turn = 0.15;           ///< rad
  float occupied = 0.65f;           ///< a beam stops at the first cell this sure of a wall
};

/// The SLAM map of a view as one grid: the composite of the finished submaps and the images of
/// the others, pasted at their map poses (a cell is a wall if any submap is sure of it, else the
/// clearest value seen). Unknown where no submap saw it.
slam::ProbabilityGrid gridFromSlamView(const slam::SlamMapView& view);

/// Called after each pose with (done, total); returning false cancels the casting.
using CastProgress = std::function<bool(std::size_t done, std::size_t total)>;

/// One virtual 360-degree scan per pose of `trajectory` (after the selection by motion): each beam
/// stops at the first occupied cell; its point is the middle of the band of occupied cells it
/// crosses there (at most 0.2 m), where a thin wall's true line lies whichever side it is seen
/// from. Beams that hit nothing within max_range give no point. Empty if cancelled.
std::vector<MapScan> castScans(const slam::ProbabilityGrid& grid,
                               const std::vector<geometry::Pose2>& trajectory,
                               const LiveScanOptions& options = {},
                               const CastProgress& progress = {});

/// Drops every wall whose two ends lie within `max_offset` of one longer wall: on a map cast from a
/// grid, short pieces of a wall oblique to the grid's axes come out a few degrees off, on the wall
/// itself. Corners and openings are derived again. Returns how many walls went.
std::size_t removeWallsOnLongerWalls(FloorPlan& plan, double max_offset = 0.04);

}  // namespace cicerone::modeling
