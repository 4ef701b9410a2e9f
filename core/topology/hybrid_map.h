#pragma once

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "core/topology/node.h"

namespace cicerone::topology {

/// The hybrid map of a guided session: a topological graph of U- and R-nodes with edges, each
/// node hanging on the robot's trajectory. A plain value: copy it to keep a state (undo).
class HybridMap {
 public:
  /// The map-frame pose of an anchor key (a node of the optimised SLAM trajectory); nullopt if
  /// unknown.
  using PoseAt = std::function<std::optional<geometry::Pose2>(int key)>;

  /// A map as it was saved (see hybrid_map_json.h): nodes and edges as they are, new ids handed
  /// out from `next_id` on, `last_node` the newest along the path. The caller has checked them:
  /// unique ids below next_id, edges between existing nodes.
  static HybridMap restore(std::vector<Node> nodes, std::vector<Edge> edges, int next_id,
                           int last_node);

  /// Adds a node and an edge from the node added before it (the path order); returns its id.
  int addNode(Node node);
  /// Inserts a node into the chain between two connected nodes (an R-node placed afterwards).
  int insertBetween(int from, int to, Node node);

  /// Recomputes every node pose from its anchor (corrections win) and every edge's relative pose.
  void updatePoses(const PoseAt& pose_at);

  // The curator's corrections. Each returns false (and changes nothing) for an unknown id.
  bool moveNode(int id, const geometry::Pose2& pose);
  bool relabel(int id, const std::string& label, NodeCategory category, const std::string& notes);
  /// Deletes a node; its neighbours along the path are joined so the path stays connected.
  bool removeNode(int id);
  /// Merges `removed` into `kept`: kept takes its edges (one place seen twice).
  bool mergeNodes(int kept, int removed);
  bool addEdge(int from, int to);
  /// The robot's look-around at a node (its local map).
  bool setViews(int id, std::shared_ptr<const NodeViews> views);
  /// Map completion: the robot came back to an R-node and took its look-around where it
  /// stands, so the node hangs on that pose from now on (`anchor`, at source time `t`). False
  /// for an unknown id or a U-node: the curator's places are never moved by the robot.
  bool reanchorRobotNode(int id, const Anchor& anchor, sensors::Timestamp t);

  const std::vector<Node>& nodes() const { return nodes_; }
  const std::vector<Edge>& edges() const { return edges_; }
  const Node* find(int id) const;
  int lastNodeId() const { return last_node_; }
  /// The id the next new node will get (ids are never reused, so edits keep naming one node).
  int nextId() const { return next_id_; }
  bool connected(int a, int b) const;

 private:
  Node* findMutable(int id);
  void removeEdge(int a, int b);

  std::vector<Node> nodes_;
  std::vector<Edge> edges_;
  int next_id_ = 1;
  int last_node_ = 0;  ///< the newest node along the path (0: none)
};

}  // namespace cicerone::topology
