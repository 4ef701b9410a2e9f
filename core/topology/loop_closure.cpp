#include "core/topology/loop_closure.h"

#include <Eigen/Dense>
#include <algorithm>

#include "core/topology/pose_graph_2d.h"

namespace cicerone::topology {
namespace {

Eigen::Matrix3d informationOf(const Eigen::Matrix3d& covariance, const LoopClosureOptions& o) {
  Eigen::Matrix3d c = covariance;
  c(0, 0) = std::max(c(0, 0), o.min_sigma_xy * o.min_sigma_xy);
  c(1, 1) = std::max(c(1, 1), o.min_sigma_xy * o.min_sigma_xy);
  c(2, 2) = std::max(c(2, 2), o.min_sigma_theta * o.min_sigma_theta);
  return c.inverse();
}

}  // namespace

std::optional<PoseWithCovariance> matchSamePlace(const RevisionData& data,
                                                 const LoopClosureOptions& options) {
  if (!data.same_place) return std::nullopt;
  const auto [a, b] = *data.same_place;
  const RevisionNode& first = data.nodes[size_t(a)];
  const LikelihoodField field(first.local_map, first.local_map_origins, options.field);
  return matchLocalMaps(field, data.nodes[size_t(b)].local_map, options.match);
}

std::vector<geometry::Pose2> closeLoop(const RevisionData& data, const RevisedMap& revised,
                                       const PoseWithCovariance& closure,
                                       const LoopClosureOptions& options) {
  if (!data.same_place || revised.nodes.size() != data.nodes.size()) return revised.nodes;
  const auto [a, b] = *data.same_place;
  std::vector<PoseConstraint> constraints;
  for (size_t e = 0; e < revised.edges.size(); ++e)
    constraints.push_back({int(e), int(e + 1), revised.edges[e].pose,
                           informationOf(revised.edges[e].covariance, options)});
  constraints.push_back({a, b, closure.pose, informationOf(closure.covariance, options)});
  return optimisePoseGraph(revised.nodes, constraints, a);
}

}  // namespace cicerone::topology
