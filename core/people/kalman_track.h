#pragma once

#include <Eigen/Core>

namespace cicerone::people {

/// A constant-velocity Kalman filter of one point in the plane: state (x, y, vx, vy) in a fixed
/// frame (odom), position measurements only.
class KalmanTrack {
 public:
  KalmanTrack() = default;
  KalmanTrack(const Eigen::Vector2d& position, double position_sigma, double velocity_sigma);

  /// Advances the state by dt seconds; `accel_sigma` (m/s²) is the white-noise acceleration.
  void predict(double dt, double accel_sigma);
  /// Fuses a position measurement with isotropic standard deviation `sigma` (m).
  void update(const Eigen::Vector2d& z, double sigma);
  /// Fuses a position measurement with covariance R (m²).
  void update(const Eigen::Vector2d& z, const Eigen::Matrix2d& R);

  Eigen::Vector2d position() const { return x_.head<2>(); }
  Eigen::Vector2d velocity() const { return x_.tail<2>(); }
  Eigen::Matrix2d positionCovariance() const { return P_.topLeftCorner<2, 2>(); }
  /// Squared Mahalanobis distance of a position z from the predicted position, with extra
  /// isotropic measurement variance.
  double mahalanobis2(const Eigen::Vector2d& z, double sigma) const;

 private:
  Eigen::Vector4d x_ = Eigen::Vector4d::Zero();
  Eigen::Matrix4d P_ = Eigen::Matrix4d::Identity();
};

}  // namespace cicerone::people
