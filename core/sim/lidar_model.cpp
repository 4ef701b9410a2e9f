#include <cmath>
#include <numbers>

#include "core/sim/simulator.h"

namespace cicerone::sim {

LidarModel LidarModel::sickLms200(double max_range) {
  LidarModel m;
  m.name = "SICK LMS 200";
  m.fov = std::numbers::pi;
  m.angular_step = std::numbers::pi / 360.0;
  m.max_range = max_range;
  return m;
}

LidarModel LidarModel::hokuyoUrg04lx() {
  LidarModel m;
  m.name = "Hokuyo URG-04LX";
  m.angular_step = 2.0 * std::numbers::pi / 1024.0;
  m.fov = 240.0 * std::numbers::pi / 180.0;  // 683 beams of 360/1024 deg
  m.max_range = 5.6;
  m.min_range = 0.02;
  m.range_noise_sigma = 0.01;
  m.T_base_laser = geometry::Pose2{0.12, 0.0, 0.0};
  return m;
}

int LidarModel::beamCount() const {
  if (angular_step <= 0.0) return 0;
  // The end beams lie exactly on +-fov/2; the small epsilon keeps 180/0.5 from rounding down.
  return int(std::floor(fov / angular_step + 1e-6)) + 1;
}

}  // namespace cicerone::sim
