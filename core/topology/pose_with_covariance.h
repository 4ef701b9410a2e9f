#pragma once

#include <Eigen/Core>

#include "core/geometry/pose2.h"

namespace cicerone::topology {

/// A pose estimate with its covariance over (x, y, θ) in the pose's parent frame.
struct PoseWithCovariance {
  geometry::Pose2 pose;
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();
};

/// a ⊕ b with first-order propagation of two independent uncertainties.
PoseWithCovariance compose(const PoseWithCovariance& a, const PoseWithCovariance& b);
/// a⁻¹ with first-order propagation.
PoseWithCovariance inverse(const PoseWithCovariance& a);

}  // namespace cicerone::topology
