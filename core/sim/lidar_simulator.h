#pragma once

#include <Eigen/Core>
#include <vector>

#include "core/sensors/laser_scan.h"
#include "core/sim/rng.h"
#include "core/sim/simulator.h"
#include "core/sim/static_scene.h"

namespace cicerone::sim {

/// Produces the scans of one planar lidar: one ray per beam through the static scene and the
/// people's legs, then Gaussian range noise and random dropouts. A beam that hits nothing within
/// max_range, or drops out, reads exactly range_max ("no return" by LaserScan::isValid).
class LidarSimulator {
 public:
  LidarSimulator(const LidarModel& model, std::uint64_t seed);

  /// `legs`: circles of the people's legs (map frame) that cut the scan plane.
  sensors::LaserScan scan(const StaticScene& scene, const geometry::Pose2& T_map_base,
                          const std::vector<Circle>& legs, double timestamp,
                          const geometry::Pose2& odometry_pose);

  const LidarModel& model() const { return model_; }

 private:
  LidarModel model_;
  Rng rng_;
  std::vector<Eigen::Vector2d> beam_dirs_;  ///< unit directions in the laser frame
};

}  // namespace cicerone::sim
