#include "core/sim/odometry_model.h"

#include <cmath>

#include "core/sim/diff_drive_base.h"

namespace cicerone::sim {

OdometryModel::OdometryModel(const RobotModel& robot, const OdometryErrorModel& error,
                             std::uint64_t seed)
    : wheel_base_(robot.wheel_base), error_(error), rng_(seed) {}

void OdometryModel::addMotion(double ds, double dtheta) {
  if (ds == 0.0 && dtheta == 0.0) return;  // standing wheels do not slip
  const double half = 0.5 * wheel_base_ * dtheta;
  double left = ds - half, right = ds + half;
  // Slip: std sigma * sqrt(distance), so after one metre the error's std is sigma.
  const double sigma = error_.slip_sigma_per_metre;
  if (sigma > 0.0) {
    left += sigma * std::sqrt(std::abs(left)) * rng_.gaussian();
    right += sigma * std::sqrt(std::abs(right)) * rng_.gaussian();
  }
  left *= error_.left_scale;
  right *= error_.right_scale;
  const double mds = 0.5 * (left + right);
  const double mdtheta = (right - left) / wheel_base_;
  pose_ = DiffDriveBase::integrateArc(pose_, mds, mdtheta);
  ds_sum_ += mds;
  dtheta_sum_ += mdtheta;
}

void OdometryModel::takeVelocities(double elapsed, double& linear, double& angular) {
  linear = elapsed > 0.0 ? ds_sum_ / elapsed : 0.0;
  angular = elapsed > 0.0 ? dtheta_sum_ / elapsed : 0.0;
  ds_sum_ = dtheta_sum_ = 0.0;
}

}  // namespace cicerone::sim
