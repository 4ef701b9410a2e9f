#pragma once

#include <memory>
#include <vector>

#include "core/geometry/pose2.h"
#include "core/sensors/camera_frame.h"
#include "core/sensors/laser_scan.h"

namespace cicerone::topology {

/// One stop of the look-around at a node: the robot's pose (odometry, relative to where the
/// look-around began), the camera image taken there (none if the camera gave nothing) and the
/// scan.
struct NodeView {
  double heading = 0.0;          ///< rad turned from the start, 0, 45°, ..., 315°
  geometry::Pose2 T_start_base;  ///< where the base stood at this stop, in the start frame
  std::shared_ptr<const sensors::CameraFrame> image;
  std::shared_ptr<const sensors::LaserScan> scan;
};

/// A U-node's local map: the 8 views of the look-around, which together with their scans give
/// a full 360° scan of the place.
struct NodeViews {
  std::vector<NodeView> views;
  bool complete = false;  ///< all 8 stops were made (not cut short by a stop or the curator)
  int images() const {
    int n = 0;
    for (const auto& v : views) n += v.image != nullptr;
    return n;
  }
};

}  // namespace cicerone::topology
