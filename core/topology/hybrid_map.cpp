#include "core/topology/hybrid_map.h"

#include <algorithm>

namespace cicerone::topology {

HybridMap HybridMap::restore(std::vector<Node> nodes, std::vector<Edge> edges, int next_id,
                             int last_node) {
  HybridMap map;
  map.nodes_ = std::move(nodes);
  map.edges_ = std::move(edges);
  map.next_id_ = next_id;
  map.last_node_ = last_node;
  return map;
}

int HybridMap::addNode(Node node) {
  node.id = next_id_++;
  if (node.corrected_pose) node.pose = *node.corrected_pose;
  nodes_.push_back(node);
  if (last_node_ != 0) edges_.push_back({last_node_, node.id, {}, false});
  last_node_ = node.id;
  return node.id;
}

int HybridMap::insertBetween(int from, int to, Node node) {
  node.id = next_id_++;
  nodes_.push_back(node);
  removeEdge(from, to);
  edges_.push_back({from, node.id, {}, false});
  edges_.push_back({node.id, to, {}, false});
  return node.id;
}

void HybridMap::updatePoses(const PoseAt& pose_at) {
  for (Node& n : nodes_) {
    if (n.corrected_pose) {
      n.pose = *n.corrected_pose;
    } else if (auto key_pose = pose_at(n.anchor.key)) {
      n.pose = *key_pose * n.anchor.relative * n.offset;
    }
  }
  for (Edge& e : edges_) {
    const Node* a = find(e.from);
    const Node* b = find(e.to);
    if (a && b) e.relative = a->pose.between(b->pose);
  }
}

bool HybridMap::moveNode(int id, const geometry::Pose2& pose) {
  Node* n = findMutable(id);
  if (!n) return false;
  n->corrected_pose = pose;
  n->pose = pose;
  return true;
}

bool HybridMap::relabel(int id, const std::string& label, NodeCategory category, const std::string& notes) {
  Node* n = findMutable(id);
  if (!n) return false;
  n->label = label;
  n->category = category;
  n->notes = notes;
  return true;
}

bool HybridMap::removeNode(int id) {
  if (!find(id)) return false;
  std::vector<int> before, after;
  for (const Edge& e : edges_) {
    if (e.to == id) before.push_back(e.from);
    if (e.from == id) after.push_back(e.to);
  }
  edges_.erase(std::remove_if(edges_.begin(), edges_.end(),
                              [id](const Edge& e) { return e.from == id || e.to == id; }),
               edges_.end());
  for (int a : before)
    for (int b : after)
      if (a != b && !connected(a, b)) edges_.push_back({a, b, {}, false});
  nodes_.erase(std::remove_if(nodes_.begin(), nodes_.end(), [id](const Node& n) { return n.id == id; }),
               nodes_.end());
  if (last_node_ == id) last_node_ = before.empty() ? 0 : before.front();
  return true;
}

bool HybridMap::mergeNodes(int kept, int removed) {
  if (kept == removed || !find(kept) || !find(removed)) return false;
  std::vector<Edge> moved;
  for (const Edge& e : edges_) {
    if (e.from == removed && e.to != kept) moved.push_back({kept, e.to, {}, e.added_by_curator});
    if (e.to == removed && e.from != kept) moved.push_back({e.from, kept, {}, e.added_by_curator});
  }
  edges_.erase(std::remove_if(edges_.begin(), edges_.end(),
                              [removed](const Edge& e) { return e.from == removed || e.to == removed; }),
               edges_.end());
  for (const Edge& e : moved)
    if (!connected(e.from, e.to)) edges_.push_back(e);
  nodes_.erase(std::remove_if(nodes_.begin(), nodes_.end(),
                              [removed](const Node& n) { return n.id == removed; }),
               nodes_.end());
  if (last_node_ == removed) last_node_ = kept;
  return true;
}

bool HybridMap::addEdge(int from, int to) {
  if (from == to || !find(from) || !find(to) || connected(from, to)) return false;
  edges_.push_back({from, to, {}, true});
  return true;
}

bool HybridMap::setViews(int id, std::shared_ptr<const NodeViews> views) {
  Node* n = findMutable(id);
  if (!n) return false;
  n->views = std::move(views);
  return true;
}

bool HybridMap::reanchorRobotNode(int id, const Anchor& anchor, sensors::Timestamp t) {
  Node* n = findMutable(id);
  if (!n || n->type != NodeType::Robot) return false;
  n->anchor = anchor;
  n->offset = geometry::Pose2();
  n->revisited = t;
  return true;
}

const Node* HybridMap::find(int id) const {
  for (const Node& n : nodes_)
    if (n.id == id) return &n;
  return nullptr;
}

Node* HybridMap::findMutable(int id) { return const_cast<Node*>(find(id)); }

bool HybridMap::connected(int a, int b) const {
  return std::any_of(edges_.begin(), edges_.end(), [a, b](const Edge& e) {
    return (e.from == a && e.to == b) || (e.from == b && e.to == a);
  });
}

void HybridMap::removeEdge(int a, int b) {
  edges_.erase(std::remove_if(edges_.begin(), edges_.end(),
                              [a, b](const Edge& e) {
                                return (e.from == a && e.to == b) || (e.from == b && e.to == a);
                              }),
               edges_.end());
}

}  // namespace cicerone::topology
