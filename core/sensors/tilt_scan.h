#pragma once

#include <vector>

#include "core/sensors/laser_scan.h"

namespace cicerone::sensors {

/// A sweep of a tilting lidar: planar scans, each with the tilt angle at which it was taken.
struct TiltScan {
  Timestamp timestamp = 0.0;
  std::vector<LaserScan> scans;
  std::vector<double> tilt_angles;  ///< radians, one per scan
};

}  // namespace cicerone::sensors
