#include "core/people/kalman_track.h"

#include <Eigen/Dense>

namespace cicerone::people {

KalmanTrack::KalmanTrack(const Eigen::Vector2d& position, double position_sigma,
                         double velocity_sigma) {
  x_ << position, 0.0, 0.0;
  P_.setZero();
  P_(0, 0) = P_(1, 1) = position_sigma * position_sigma;
  P_(2, 2) = P_(3, 3) = velocity_sigma * velocity_sigma;
}

void KalmanTrack::predict(double dt, double accel_sigma) {
  if (!(dt > 0.0)) return;
  Eigen::Matrix4d F = Eigen::Matrix4d::Identity();
  F(0, 2) = F(1, 3) = dt;
  // Discrete white-noise acceleration model.
  const double q = accel_sigma * accel_sigma;
  const double dt2 = dt * dt, dt3 = dt2 * dt, dt4 = dt3 * dt;
  Eigen::Matrix4d Q = Eigen::Matrix4d::Zero();
  Q(0, 0) = Q(1, 1) = q * dt4 / 4.0;
  Q(0, 2) = Q(2, 0) = Q(1, 3) = Q(3, 1) = q * dt3 / 2.0;
  Q(2, 2) = Q(3, 3) = q * dt2;
  x_ = F * x_;
  P_ = F * P_ * F.transpose() + Q;
}

void KalmanTrack::update(const Eigen::Vector2d& z, double sigma) {
  update(z, Eigen::Matrix2d(sigma * sigma * Eigen::Matrix2d::Identity()));
}

void KalmanTrack::update(const Eigen::Vector2d& z, const Eigen::Matrix2d& R) {
  // H = [I 0]: the innovation covariance is the position block plus R.
  const Eigen::Matrix2d S = P_.topLeftCorner<2, 2>() + R;
  const Eigen::Matrix<double, 4, 2> K = P_.leftCols<2>() * S.inverse();
  x_ += K * (z - x_.head<2>());
  P_ -= K * P_.topRows<2>();
  P_ = 0.5 * (P_ + P_.transpose());  // keep it symmetric against rounding
}

double KalmanTrack::mahalanobis2(const Eigen::Vector2d& z, double sigma) const {
  const Eigen::Matrix2d S = P_.topLeftCorner<2, 2>() + sigma * sigma * Eigen::Matrix2d::Identity();
  const Eigen::Vector2d d = z - x_.head<2>();
  return d.dot(S.inverse() * d);
}

}  // namespace cicerone::people
