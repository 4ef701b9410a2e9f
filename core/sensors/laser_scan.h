#pragma once

#include <Eigen/Core>
#include <cmath>
#include <string>
#include <vector>

#include "core/geometry/pose2.h"
#include "core/sensors/timestamp.h"

namespace cicerone::sensors {

/// One planar laser sweep. Beam i points at angle_min + i * angle_increment in the laser frame
/// (x forward, y left, counter-clockwise positive). Ranges outside [range_min, range_max), and
/// non-finite ones, are "no return".
struct LaserScan {
  Timestamp timestamp = 0.0;
  std::string sensor = "front";  ///< which laser (front, rear, ...)
  float angle_min = 0.0f;
  float angle_increment = 0.0f;
  float range_min = 0.0f;
  float range_max = 0.0f;
  std::vector<float> ranges;
  /// Pose of the laser in the robot base frame.
  geometry::Pose2 T_base_laser;
  /// Odometry pose of the base when the scan was taken, if the source recorded one (CARMEN does).
  bool has_odometry_pose = false;
  geometry::Pose2 odometry_pose;

  bool isValid(size_t i) const {
    const float r = ranges[i];
    return std::isfinite(r) && r >= range_min && r < range_max;
  }
  float angle(size_t i) const { return angle_min + float(i) * angle_increment; }
  /// End point of beam i in the laser frame (only meaningful when isValid(i)).
  Eigen::Vector2f point(size_t i) const {
    const float a = angle(i);
    return {ranges[i] * std::cos(a), ranges[i] * std::sin(a)};
  }
};

}  // namespace cicerone::sensors
