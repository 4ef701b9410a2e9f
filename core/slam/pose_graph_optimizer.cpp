#include "core/slam/pose_graph_optimizer.h"

#include <ceres/ceres.h>

#include <algorithm>
#include <array>
#include <cmath>

namespace cicerone::slam {
namespace {

/// r = (T_submap^-1 * T_node) (-) measured, component-wise, divided by the sigmas.
struct RelativePoseCost {
  template <typename T>
  bool operator()(const T* submap, const T* node, T* residual) const {
    const T dx = node[0] - submap[0], dy = node[1] - submap[1];
    const T c = ceres::cos(submap[2]), s = ceres::sin(submap[2]);
    residual[0] = (c * dx + s * dy - x) / translation_sigma;
    residual[1] = (-s * dx + c * dy - y) / translation_sigma;
    const T dtheta = node[2] - submap[2] - theta;
    residual[2] = ceres::atan2(ceres::sin(dtheta), ceres::cos(dtheta)) / rotation_sigma;
    return true;
  }
  double x, y, theta, translation_sigma, rotation_sigma;
};

/// r = (a point fixed in a pose's frame, in the map frame - where the curator put it) / sigma.
struct PositionPriorCost {
  template <typename T>
  bool operator()(const T* pose, T* residual) const {
    const T c = ceres::cos(pose[2]), s = ceres::sin(pose[2]);
    residual[0] = (pose[0] + c * px - s * py - x) / sigma;
    residual[1] = (pose[1] + s * px + c * py - y) / sigma;
    return true;
  }
  double px, py, x, y, sigma;
};

}  // namespace

double constraintSigmas(const geometry::Pose2& submap_pose, const geometry::Pose2& node_pose,
                        const Constraint& c) {
  const geometry::Pose2 e = c.relative.between(submap_pose.between(node_pose));
  const double rt = std::hypot(e.x(), e.y()) / c.translation_sigma;
  const double rr = e.theta() / c.rotation_sigma;
  return std::sqrt(rt * rt + rr * rr);
}

OptimizationSummary optimizePoseGraph(std::vector<geometry::Pose2>& submap_poses,
                                      std::vector<geometry::Pose2>& node_poses,
                                      std::vector<Constraint>& constraints,
                                      const OptimizationOptions& options,
                                      const LoopClosureOptions& loop_options, int max_iterations,
                                      const std::vector<PosePrior>& priors) {
  OptimizationSummary summary;
  if (submap_poses.empty()) return summary;
  // Every run judges every loop closure afresh: one rejected while the graph was still far from
  // converged may fit once it is.
  for (Constraint& c : constraints) c.active = true;
  // Her priors as points held in place, fixed before the first round (later rounds start from
  // where the first left the poses, and must not take that for where she put them).
  struct Hold {
    int node = -1, submap = -1;  ///< the pose that holds `point` (a submap, if >= 0)
    Eigen::Vector2d point, target;
    double sigma;
  };
  std::vector<Hold> holds;
  for (const PosePrior& p : priors) {
    if (p.node < 0 || p.node >= int(node_poses.size()) || !(p.sigma > 0.0)) continue;
    std::vector<const Constraint*> intra;
    for (const Constraint& c : constraints)
      if (c.node == p.node && c.kind == Constraint::Kind::kIntraSubmap) intra.push_back(&c);
    // The first submap is the map's frame and never moves: a node of it could only be torn off
    // its scans. Her correction of such a node is kept by the node itself.
    if (std::any_of(intra.begin(), intra.end(), [](const Constraint* c) { return c->submap == 0; })) continue;
    holds.push_back({p.node, -1, Eigen::Vector2d::Zero(), p.position, p.sigma});
    // The node's submaps are pulled along with it, each at the point where it has the node, by
    // the same shift: they move as a whole and the graph bends between submaps, rather than the
    // node tearing away from the scans it was matched with.
    const Eigen::Vector2d shift = p.position - node_poses[size_t(p.node)].translation();
    for (const Constraint* c : intra) {
      const Eigen::Vector2d point = c->relative.translation();
      holds.push_back({-1, c->submap, point, submap_poses[size_t(c->submap)] * point + shift, p.sigma});
    }
  }
  constexpr int kMaxRounds = 3;
  for (int round = 0; round < kMaxRounds; ++round) {
    std::vector<std::array<double, 3>> s(submap_poses.size()), n(node_poses.size());
    for (size_t i = 0; i < s.size(); ++i) s[i] = {submap_poses[i].x(), submap_poses[i].y(), submap_poses[i].theta()};
    for (size_t i = 0; i < n.size(); ++i) n[i] = {node_poses[i].x(), node_poses[i].y(), node_poses[i].theta()};
    ceres::Problem problem;
    for (const Constraint& c : constraints) {
      if (!c.active) continue;
      // Keep the node's angle unwrapped near its submap's, so that the residual is continuous.
      auto* cost = new ceres::AutoDiffCostFunction<RelativePoseCost, 3, 3, 3>(new RelativePoseCost{
          c.relative.x(), c.relative.y(), c.relative.theta(), c.translation_sigma, c.rotation_sigma});
      ceres::LossFunction* loss = c.kind == Constraint::Kind::kLoopClosure
                                      ? new ceres::HuberLoss(loop_options.huber_scale)
                                      : nullptr;
      problem.AddResidualBlock(cost, loss, s[size_t(c.submap)].data(), n[size_t(c.node)].data());
    }
    for (const Hold& h : holds)
      problem.AddResidualBlock(new ceres::AutoDiffCostFunction<PositionPriorCost, 2, 3>(new PositionPriorCost{
                                   h.point.x(), h.point.y(), h.target.x(), h.target.y(), h.sigma}),
                               nullptr, (h.submap >= 0 ? s[size_t(h.submap)] : n[size_t(h.node)]).data());
    if (problem.HasParameterBlock(s[0].data())) problem.SetParameterBlockConstant(s[0].data());
    ceres::Solver::Options solver_options;
    solver_options.linear_solver_type = ceres::SPARSE_NORMAL_CHOLESKY;
    solver_options.max_num_iterations = max_iterations;
    solver_options.num_threads = 1;
    solver_options.logging_type = ceres::SILENT;
    ceres::Solver::Summary ceres_summary;
    ceres::Solve(solver_options, &problem, &ceres_summary);
    summary.iterations += int(ceres_summary.iterations.size());
    summary.final_cost = ceres_summary.final_cost;
    for (size_t i = 0; i < s.size(); ++i) submap_poses[i] = geometry::Pose2(s[i][0], s[i][1], s[i][2]);
    for (size_t i = 0; i < n.size(); ++i) node_poses[i] = geometry::Pose2(n[i][0], n[i][1], n[i][2]);

    int rejected = 0;
    if (round + 1 == kMaxRounds) break;
    for (Constraint& c : constraints) {
      if (!c.active || c.kind != Constraint::Kind::kLoopClosure) continue;
      if (constraintSigmas(submap_poses[size_t(c.submap)], node_poses[size_t(c.node)], c) >
          options.outlier_sigmas) {
        c.active = false;
        ++rejected;
      }
    }
    summary.rejected += rejected;
    if (rejected == 0) break;
  }
  return summary;
}

}  // namespace cicerone::slam
