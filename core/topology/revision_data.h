#pragma once

#include <Eigen/Core>
#include <optional>
#include <utility>
#include <vector>

#include "core/geometry/pose2.h"
#include "core/sensors/laser_scan.h"
#include "core/sensors/timestamp.h"
#include "core/topology/node.h"

namespace cicerone::topology {

/// One dump point as the map revision uses it: the odometry pose, how much the wheels moved
/// since the previous dump (the motion noise grows with it, also when the robot turned back to
/// the same heading), and the scan's end points in the base frame.
struct RevisionStep {
  sensors::Timestamp timestamp = 0.0;
  geometry::Pose2 odometry_pose;
  double distance_travelled = 0.0;  ///< m of travel since the previous step (odometry)
  double rotation_travelled = 0.0;  ///< rad turned since the previous step, absolute, unwrapped
  std::vector<Eigen::Vector2d> scan;
};

/// A node of the path with its local metric map: the points it saw, in its own base frame
/// (a U-node: its look-around; an R-node: the front scan dumped there).
struct RevisionNode {
  int id = 0;
  NodeType type = NodeType::Robot;
  int step = 0;  ///< index into RevisionData::steps of the dump the node sits on
  std::vector<Eigen::Vector2d> local_map;
  /// Where the sensor was for each point of local_map (same size), so that the revision knows
  /// what the map saw; empty when unknown.
  std::vector<Eigen::Vector2d> local_map_origins;
};

/// What the map revision works on: the dumps along the path and the nodes on them, in path
/// order; consecutive nodes are connected.
struct RevisionData {
  std::vector<RevisionStep> steps;
  std::vector<RevisionNode> nodes;
  /// Two nodes (indices into `nodes`) that the curator made at the same place, e.g. the start
  /// and the end of a loop; nullopt when the path does not close.
  std::optional<std::pair<int, int>> same_place;
};

/// The scan's valid returns in the base frame, every `stride`-th beam.
std::vector<Eigen::Vector2d> scanPointsInBase(const sensors::LaserScan& scan, int stride = 1);

}  // namespace cicerone::topology
