#pragma once

#include <string>
#include <variant>
#include <vector>

#include "core/topology/hybrid_map.h"

namespace cicerone::topology {

/// The curator's corrections of the hybrid map, kept as a list of edits over the map the robot
/// computes. The computed map only grows (new nodes, re-optimised anchors) and is never changed
/// by an edit, so replaying the list over it after every optimisation keeps her corrections,
/// and undo is dropping the last edit.
struct MoveNodeEdit {
  int id = 0;
  geometry::Pose2 pose;  ///< map frame: wins over the anchor from now on
};
struct RelabelEdit {
  int id = 0;
  std::string label;
  NodeCategory category = NodeCategory::Other;
  std::string notes;
};
struct RemoveNodeEdit {
  int id = 0;
};
struct MergeNodesEdit {
  int kept = 0, removed = 0;
};
struct AddEdgeEdit {
  int from = 0, to = 0;
};
using TopologyEdit = std::variant<MoveNodeEdit, RelabelEdit, RemoveNodeEdit, MergeNodesEdit, AddEdgeEdit>;

/// Applies one edit; false if it no longer applies (a node it names is gone).
bool applyEdit(HybridMap& map, const TopologyEdit& edit);
/// The computed map with the edits applied in order (those that no longer apply are skipped).
HybridMap withEdits(HybridMap computed, const std::vector<TopologyEdit>& edits);
/// A line for the undo menu: "Move The Mill", "Delete R4", ...
std::string describeEdit(const TopologyEdit& edit, const HybridMap& map);

}  // namespace cicerone::topology
