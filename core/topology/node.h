#pragma once

#include <memory>
#include <optional>
#include <string>

#include "core/geometry/pose2.h"
#include "core/sensors/timestamp.h"
#include "core/topology/node_views.h"

namespace cicerone::topology {

/// U-nodes are the places the curator registers; R-nodes the robot adds along the path.
enum class NodeType { User, Robot };

enum class NodeCategory { Exhibit, Room, Door, Corner, Exit, Other };

const char* nodeCategoryName(NodeCategory category);
/// Parses a name as nodeCategoryName() prints it; nullopt if unknown.
std::optional<NodeCategory> nodeCategoryFromName(const std::string& name);

/// Where a pose hangs on the robot's trajectory: a trajectory pose (a SLAM node) by its key,
/// and the pose relative to it. Every pose-graph optimisation moves the key's pose, and all
/// that hangs on it moves along.
struct Anchor {
  int key = -1;                 ///< -1: not anchored (no SLAM yet)
  geometry::Pose2 relative;     ///< the robot's base relative to the key's pose
};

/// A place of the hybrid map. Its pose is not stored as such: it is an anchor on the robot's
/// trajectory and an offset from the robot's pose there, so that every pose-graph optimisation
/// moves the node with the map. A curator's correction overrides both.
struct Node {
  int id = 0;
  NodeType type = NodeType::Robot;
  std::string label;
  NodeCategory category = NodeCategory::Other;
  std::string notes;
  sensors::Timestamp created = 0.0;  ///< source time when it was made
  /// Map completion brought the robot back to this R-node at this source time and it took its
  /// look-around there: the anchor is the robot's pose then, not at `created`.
  std::optional<sensors::Timestamp> revisited;

  Anchor anchor;  ///< the robot's pose when and where the node was made
  /// Where the node is relative to the robot at anchor_time (identity: at the robot; for
  /// CREATE-A-NODE-HERE, the curator's position seen from the robot).
  geometry::Pose2 offset;
  /// The curator moved it: this map-frame pose wins over the anchor.
  std::optional<geometry::Pose2> corrected_pose;

  /// Map-frame pose from the anchor, as of the last update; see HybridMap::updatePoses.
  geometry::Pose2 pose;
  /// A U-node's local map: the look-around's 8 views (shared, immutable; null until taken).
  std::shared_ptr<const NodeViews> views;
};

/// An edge between two nodes, with the relative pose from `from` to `to` as last computed.
struct Edge {
  int from = 0;
  int to = 0;
  geometry::Pose2 relative;
  bool added_by_curator = false;
};

}  // namespace cicerone::topology
