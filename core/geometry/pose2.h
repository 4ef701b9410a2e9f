#pragma once

#include <Eigen/Core>
#include <cmath>

#include "core/geometry/angle.h"

namespace cicerone::geometry {

/// A rigid transform in the plane. `T_a_b` maps coordinates in frame b to frame a:
/// p_a = T_a_b * p_b, and T_a_c = T_a_b * T_b_c.
class Pose2 {
 public:
  Pose2() = default;
  Pose2(double x, double y, double theta) : x_(x), y_(y), theta_(wrapAngle(theta)) {}

  double x() const { return x_; }
  double y() const { return y_; }
  double theta() const { return theta_; }
  Eigen::Vector2d translation() const { return {x_, y_}; }

  Pose2 operator*(const Pose2& b) const {
    const double c = std::cos(theta_), s = std::sin(theta_);
    return {x_ + c * b.x_ - s * b.y_, y_ + s * b.x_ + c * b.y_, theta_ + b.theta_};
  }
  Eigen::Vector2d operator*(const Eigen::Vector2d& p) const {
    const double c = std::cos(theta_), s = std::sin(theta_);
    return {x_ + c * p.x() - s * p.y(), y_ + s * p.x() + c * p.y()};
  }
  Pose2 inverse() const {
    const double c = std::cos(theta_), s = std::sin(theta_);
    return {-c * x_ - s * y_, s * x_ - c * y_, -theta_};
  }
  /// The motion from this pose to `other`, expressed in this pose's frame: inverse() * other.
  Pose2 between(const Pose2& other) const { return inverse() * other; }

  double distanceTo(const Pose2& o) const { return std::hypot(o.x_ - x_, o.y_ - y_); }

 private:
  double x_ = 0.0;
  double y_ = 0.0;
  double theta_ = 0.0;
};

}  // namespace cicerone::geometry
