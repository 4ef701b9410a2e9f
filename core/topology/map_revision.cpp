#include "core/topology/map_revision.h"

#include <memory>

namespace cicerone::topology {

const char* revisionMethodName(RevisionMethod method) {
  switch (method) {
    case RevisionMethod::Odometry:
      return "odometry";
    case RevisionMethod::ForwardOnly:
      return "forward-only";
    case RevisionMethod::TwoWay:
      return "two-way";
  }
  return "?";
}

RevisedMap reviseMap(const RevisionData& data, RevisionMethod method,
                     const MapRevisionOptions& options) {
  RevisedMap revised;
  if (data.nodes.empty()) return revised;
  // One likelihood field per node, built once: each is used by the edges on both its sides.
  std::vector<std::unique_ptr<LikelihoodField>> fields;
  if (method != RevisionMethod::Odometry) {
    for (const RevisionNode& n : data.nodes)
      fields.push_back(std::make_unique<LikelihoodField>(n.local_map, n.local_map_origins,
                                                         options.estimation.field));
  }
  revised.nodes.push_back(data.steps[size_t(data.nodes.front().step)].odometry_pose);
  for (size_t e = 0; e + 1 < data.nodes.size(); ++e) {
    const int i = int(e), j = int(e + 1);
    // A seed per edge, so that an edge's estimate does not depend on how many came before it.
    const std::uint64_t seed = options.seed * 1000003ull + e;
    PoseWithCovariance edge;
    switch (method) {
      case RevisionMethod::Odometry:
        edge.pose = odometryBetween(data, data.nodes[e].step, data.nodes[e + 1].step);
        break;
      case RevisionMethod::ForwardOnly:
        edge = estimateForwardOnly(data, i, j, *fields[e], options.estimation, seed);
        break;
      case RevisionMethod::TwoWay:
        edge = estimateTwoWay(data, i, j, *fields[e], *fields[e + 1], options.estimation, seed);
        break;
    }
    revised.edges.push_back(edge);
    revised.nodes.push_back(revised.nodes.back() * edge.pose);
  }
  return revised;
}

}  // namespace cicerone::topology
