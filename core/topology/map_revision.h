#pragma once

#include <cstdint>
#include <vector>

#include "core/topology/pose_with_covariance.h"
#include "core/topology/revision_data.h"
#include "core/topology/two_way_estimator.h"

namespace cicerone::topology {

/// How the relative pose of two connected nodes is revised.
enum class RevisionMethod {
  Odometry,     ///< not at all: the odometry of the guided session
  ForwardOnly,  ///< Algorithm 2 from node i to node j
  TwoWay,       ///< Algorithm 3: forwards and backwards to the middle dump
};
const char* revisionMethodName(RevisionMethod method);

struct MapRevisionOptions {
  PoseEstimationOptions estimation;
  std::uint64_t seed = 1;
};

/// The revised global topological map: each edge's relative pose and the node poses chained
/// from the first node, node by node along the path as the paper revises it (no loop closing).
struct RevisedMap {
  std::vector<PoseWithCovariance> edges;  ///< edges[e]: nodes[e] → nodes[e + 1]
  std::vector<geometry::Pose2> nodes;     ///< in the frame of the first node's odometry pose
};

/// Revises every edge of the path with `method` and chains the node poses. The first node
/// keeps its odometry pose (the map's origin: the robot starts on it).
RevisedMap reviseMap(const RevisionData& data, RevisionMethod method,
                     const MapRevisionOptions& options = {});

}  // namespace cicerone::topology
