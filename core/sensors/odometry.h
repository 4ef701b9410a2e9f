#pragma once

#include "core/geometry/pose2.h"
#include "core/sensors/timestamp.h"

namespace cicerone::sensors {

/// Wheel odometry: the base pose in the odom frame and the measured velocities.
struct Odometry {
  Timestamp timestamp = 0.0;
  geometry::Pose2 pose;  ///< T_odom_base
  double linear_velocity = 0.0;   ///< m/s
  double angular_velocity = 0.0;  ///< rad/s
};

}  // namespace cicerone::sensors
