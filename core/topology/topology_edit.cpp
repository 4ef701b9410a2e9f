#include "core/topology/topology_edit.h"

#include "core/common/overloaded.h"

namespace cicerone::topology {

namespace {

std::string nameOf(const HybridMap& map, int id) {
  const Node* n = map.find(id);
  return n && !n->label.empty() ? n->label : "node " + std::to_string(id);
}

}  // namespace

bool applyEdit(HybridMap& map, const TopologyEdit& edit) {
  return std::visit(Overloaded{
                        [&](const MoveNodeEdit& e) { return map.moveNode(e.id, e.pose); },
                        [&](const RelabelEdit& e) { return map.relabel(e.id, e.label, e.category, e.notes); },
                        [&](const RemoveNodeEdit& e) { return map.removeNode(e.id); },
                        [&](const MergeNodesEdit& e) { return map.mergeNodes(e.kept, e.removed); },
                        [&](const AddEdgeEdit& e) { return map.addEdge(e.from, e.to); },
                    },
                    edit);
}

HybridMap withEdits(HybridMap computed, const std::vector<TopologyEdit>& edits) {
  for (const TopologyEdit& e : edits) applyEdit(computed, e);
  return computed;
}

std::string describeEdit(const TopologyEdit& edit, const HybridMap& map) {
  return std::visit(
      Overloaded{
          [&](const MoveNodeEdit& e) { return "Move " + nameOf(map, e.id); },
          [&](const RelabelEdit& e) { return "Relabel " + nameOf(map, e.id) + " as " + e.label; },
          [&](const RemoveNodeEdit& e) { return "Delete " + nameOf(map, e.id); },
          [&](const MergeNodesEdit& e) { return "Merge " + nameOf(map, e.removed) + " into " + nameOf(map, e.kept); },
          [&](const AddEdgeEdit& e) { return "Connect " + nameOf(map, e.from) + " and " + nameOf(map, e.to); },
      },
      edit);
}

}  // namespace cicerone::topology
