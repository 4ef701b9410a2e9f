#pragma once

#include "core/geometry/pose2.h"
#include "core/sensors/velocity_command.h"
#include "core/sim/simulator.h"

namespace cicerone::sim {

/// The robot's true motion: a differential base that follows the commanded (v, w) within its
/// speed and acceleration limits. Collisions are decided by the caller (see Simulator).
class DiffDriveBase {
 public:
  DiffDriveBase(const RobotModel& model, const geometry::Pose2& start);

  void setCommand(const sensors::VelocityCommand& command);
  /// The velocities after one step of dt under the limits (does not move).
  void accelerate(double dt);
  /// Where the base would be after dt at the current velocities.
  geometry::Pose2 predict(double dt) const;
  void moveTo(const geometry::Pose2& pose) { pose_ = pose; }
  /// Blocked: the base stands still (the wheels stop).
  void stop() { v_ = w_ = 0.0; }

  const geometry::Pose2& pose() const { return pose_; }
  double linear() const { return v_; }
  double angular() const { return w_; }

  /// Integrates (ds, dtheta) along an arc: the same formula for the truth and for odometry.
  static geometry::Pose2 integrateArc(const geometry::Pose2& pose, double ds, double dtheta);

 private:
  RobotModel model_;
  geometry::Pose2 pose_;
  double cmd_v_ = 0.0, cmd_w_ = 0.0;
  double v_ = 0.0, w_ = 0.0;
};

}  // namespace cicerone::sim
