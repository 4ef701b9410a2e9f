#include "core/topology/pose_with_covariance.h"

#include <cmath>

namespace cicerone::topology {

PoseWithCovariance compose(const PoseWithCovariance& a, const PoseWithCovariance& b) {
  const double c = std::cos(a.pose.theta()), s = std::sin(a.pose.theta());
  const double bx = b.pose.x(), by = b.pose.y();
  Eigen::Matrix3d ja;            // d(a ⊕ b) / da
  ja << 1, 0, -s * bx - c * by,  //
      0, 1, c * bx - s * by,     //
      0, 0, 1;
  Eigen::Matrix3d jb;  // d(a ⊕ b) / db
  jb << c, -s, 0,      //
      s, c, 0,         //
      0, 0, 1;
  return {a.pose * b.pose, ja * a.covariance * ja.transpose() + jb * b.covariance * jb.transpose()};
}

PoseWithCovariance inverse(const PoseWithCovariance& a) {
  const double c = std::cos(a.pose.theta()), s = std::sin(a.pose.theta());
  const double x = a.pose.x(), y = a.pose.y();
  Eigen::Matrix3d j;           // d(a⁻¹) / da, with a⁻¹ = (-c x - s y, s x - c y, -θ)
  j << -c, -s, s * x - c * y,  //
      s, -c, c * x + s * y,    //
      0, 0, -1;
  return {a.pose.inverse(), j * a.covariance * j.transpose()};
}

}  // namespace cicerone::topology
