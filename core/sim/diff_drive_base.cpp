#include "core/sim/diff_drive_base.h"

#include <algorithm>
#include <cmath>

namespace cicerone::sim {

DiffDriveBase::DiffDriveBase(const RobotModel& model, const geometry::Pose2& start)
    : model_(model), pose_(start) {}

void DiffDriveBase::setCommand(const sensors::VelocityCommand& command) {
  const double v = std::isfinite(command.linear) ? command.linear : 0.0;
  const double w = std::isfinite(command.angular) ? command.angular : 0.0;
  cmd_v_ = std::clamp(v, -model_.max_linear, model_.max_linear);
  cmd_w_ = std::clamp(w, -model_.max_angular, model_.max_angular);
}

void DiffDriveBase::accelerate(double dt) {
  const bool braking = std::abs(cmd_v_) < std::abs(v_) || cmd_v_ * v_ < 0.0;
  const double dv = (braking ? std::max(model_.max_linear_decel, model_.max_linear_accel)
                             : model_.max_linear_accel) * dt;
  const double dw = model_.max_angular_accel * dt;
  v_ += std::clamp(cmd_v_ - v_, -dv, dv);
  w_ += std::clamp(cmd_w_ - w_, -dw, dw);
}

geometry::Pose2 DiffDriveBase::predict(double dt) const {
  return integrateArc(pose_, v_ * dt, w_ * dt);
}

geometry::Pose2 DiffDriveBase::integrateArc(const geometry::Pose2& pose, double ds, double dtheta) {
  // Exact for a constant-curvature step; the midpoint heading is its limit for small turns.
  double fx, fy;
  if (std::abs(dtheta) < 1e-9) {
    fx = ds;
    fy = 0.0;
  } else {
    const double r = ds / dtheta;
    fx = r * std::sin(dtheta);
    fy = r * (1.0 - std::cos(dtheta));
  }
  return pose * geometry::Pose2{fx, fy, dtheta};
}

}  // namespace cicerone::sim
