#pragma once

#include <Eigen/Core>
#include <vector>

#include "core/geometry/pose2.h"

namespace cicerone::topology {

/// A measured relative pose between two nodes of a pose graph.
struct PoseConstraint {
  int from = 0;
  int to = 0;
  geometry::Pose2 measured;                                   ///< T_from_to
  Eigen::Matrix3d information = Eigen::Matrix3d::Identity();  ///< inverse covariance
};

/// Least-squares node poses for a small planar pose graph (tens of nodes: the topological map,
/// not SLAM's trajectory): Gauss–Newton with numeric Jacobians, node `fixed` held where it is.
/// The residual of a constraint is (x, y, θ) of measured⁻¹ · (T_from⁻¹ · T_to).
std::vector<geometry::Pose2> optimisePoseGraph(std::vector<geometry::Pose2> poses,
                                               const std::vector<PoseConstraint>& constraints,
                                               int fixed = 0, int max_iterations = 20);

}  // namespace cicerone::topology
