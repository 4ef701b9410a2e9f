#pragma once

#include "core/geometry/pose2.h"
#include "core/sim/rng.h"
#include "core/sim/simulator.h"

namespace cicerone::sim {

/// Wheel odometry with errors: each wheel's rolled distance is scaled (systematic error) and
/// disturbed by slip whose variance grows with the distance rolled (random error), then the
/// pose in the odom frame is integrated from the two wheel distances.
class OdometryModel {
 public:
  OdometryModel(const RobotModel& robot, const OdometryErrorModel& error, std::uint64_t seed);

  /// The base truly moved ds forward and turned dtheta during one step.
  void addMotion(double ds, double dtheta);
  /// The pose in the odom frame (identity at start).
  const geometry::Pose2& pose() const { return pose_; }
  /// Measured velocities since the last call, over `elapsed` seconds; restarts the average.
  void takeVelocities(double elapsed, double& linear, double& angular);

 private:
  double wheel_base_;
  OdometryErrorModel error_;
  Rng rng_;
  geometry::Pose2 pose_;
  double ds_sum_ = 0.0, dtheta_sum_ = 0.0;
};

}  // namespace cicerone::sim
