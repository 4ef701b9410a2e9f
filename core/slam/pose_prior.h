#pragma once

#include <Eigen/Core>

namespace cicerone::slam {

/// Where a node (scan) of the pose graph must be in the map frame: the curator moved a place
/// that hangs on it. Position only: dragging a pin says where, not which way the robot faced.
struct PosePrior {
  int node = 0;
  Eigen::Vector2d position = Eigen::Vector2d::Zero();
  /// Far tighter than any scan match (2 cm): her correction is all but a hard constraint, and
  /// the scans that disagree with it give way (loop closures under their robust loss).
  double sigma = 0.001;  ///< m
};

}  // namespace cicerone::slam
