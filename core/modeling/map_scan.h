#pragma once

#include <Eigen/Core>
#include <vector>

#include "core/sensors/message.h"
#include "core/slam/offline_slam.h"

namespace cicerone::modeling {

/// One laser scan placed in the map frame by its optimised pose: what the extraction reads.
struct MapScan {
  Eigen::Vector2d origin = Eigen::Vector2d::Zero();  ///< the laser's position
  std::vector<Eigen::Vector2d> points;  ///< valid returns in beam order (no-returns left out)
  double angle_increment = 0.0;         ///< rad between neighbouring beams
};

/// Which scans of a run are used, and which returns.
struct ScanSelectionOptions {
  /// A scan is used once the robot has moved or turned this much since the last used scan, so a
  /// robot that stands still (and the people walking past it) does not outweigh the walls.
  double min_travel = 0.15;  ///< m
  double min_turn = 0.15;    ///< rad
  double min_range = 0.1;    ///< m
  /// Returns farther than this are left out: at 1 degree between beams they are 35 cm apart at
  /// 20 m, too sparse to find a wall in. (10 m lost 3 % of the museum's wall length, walls that
  /// the tour saw only down the corridor or through doors; 20 m changes Intel by 2 walls of 440.)
  double max_range = 20.0;
};

/// The scans of the first laser in `messages` (the laser offline SLAM used), each transformed
/// by its pose in `trajectory` (one per such scan, in order, as runOfflineSlam gives it).
std::vector<MapScan> scansInMapFrame(const std::vector<sensors::Message>& messages,
                                     const std::vector<slam::TrajectoryPose>& trajectory,
                                     const ScanSelectionOptions& options = {});

/// One scan given its base pose in the map frame (T_map_base), without selection.
MapScan placeScan(const sensors::LaserScan& scan, const geometry::Pose2& T_map_base,
                  const ScanSelectionOptions& options = {});

}  // namespace cicerone::modeling
