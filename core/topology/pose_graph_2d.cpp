#include "core/topology/pose_graph_2d.h"

#include <Eigen/Dense>
#include <cmath>

namespace cicerone::topology {
namespace {

Eigen::Vector3d residual(const geometry::Pose2& from, const geometry::Pose2& to,
                         const geometry::Pose2& measured) {
  const geometry::Pose2 e = measured.inverse() * from.between(to);
  return {e.x(), e.y(), e.theta()};
}

geometry::Pose2 nudged(const geometry::Pose2& p, int axis, double h) {
  return {p.x() + (axis == 0 ? h : 0.0), p.y() + (axis == 1 ? h : 0.0),
          p.theta() + (axis == 2 ? h : 0.0)};
}

}  // namespace

std::vector<geometry::Pose2> optimisePoseGraph(std::vector<geometry::Pose2> poses,
                                               const std::vector<PoseConstraint>& constraints,
                                               int fixed, int max_iterations) {
  const int n = int(poses.size());
  if (n < 2 || constraints.empty()) return poses;
  constexpr double kStep = 1e-6;
  for (int iteration = 0; iteration < max_iterations; ++iteration) {
    Eigen::MatrixXd H = Eigen::MatrixXd::Zero(3 * n, 3 * n);
    Eigen::VectorXd b = Eigen::VectorXd::Zero(3 * n);
    for (const PoseConstraint& c : constraints) {
      const Eigen::Vector3d r = residual(poses[size_t(c.from)], poses[size_t(c.to)], c.measured);
      Eigen::Matrix<double, 3, 6> J;
      for (int axis = 0; axis < 3; ++axis) {
        J.col(axis) =
            (residual(nudged(poses[size_t(c.from)], axis, kStep), poses[size_t(c.to)], c.measured) -
             r) /
            kStep;
        J.col(3 + axis) =
            (residual(poses[size_t(c.from)], nudged(poses[size_t(c.to)], axis, kStep), c.measured) -
             r) /
            kStep;
      }
      const int blocks[2] = {3 * c.from, 3 * c.to};
      for (int a = 0; a < 2; ++a) {
        b.segment<3>(blocks[a]) += J.middleCols<3>(3 * a).transpose() * c.information * r;
        for (int d = 0; d < 2; ++d)
          H.block<3, 3>(blocks[a], blocks[d]) +=
              J.middleCols<3>(3 * a).transpose() * c.information * J.middleCols<3>(3 * d);
      }
    }
    // Hold the fixed node: its rows say "do not move".
    H.middleRows(3 * fixed, 3).setZero();
    H.middleCols(3 * fixed, 3).setZero();
    H.block<3, 3>(3 * fixed, 3 * fixed).setIdentity();
    b.segment<3>(3 * fixed).setZero();
    const Eigen::VectorXd dx = H.ldlt().solve(-b);
    for (int k = 0; k < n; ++k)
      poses[size_t(k)] =
          geometry::Pose2(poses[size_t(k)].x() + dx(3 * k), poses[size_t(k)].y() + dx(3 * k + 1),
                          poses[size_t(k)].theta() + dx(3 * k + 2));
    if (dx.lpNorm<Eigen::Infinity>() < 1e-9) break;
  }
  return poses;
}

}  // namespace cicerone::topology
