#pragma once

#include <string>
#include <vector>

#include "core/common/result.h"
#include "core/topology/topology_edit.h"

namespace cicerone::topology {

/// The curator's edits of the hybrid map as JSON, for the session's undo history. One edit is an
/// object named by "edit": {"edit": "move", "id", "pose": {"x", "y", "theta"}},
/// {"edit": "relabel", "id", "label", "category", "notes"}, {"edit": "remove", "id"},
/// {"edit": "merge", "kept", "removed"}, {"edit": "add_edge", "from", "to"}.
/// A list is {"format": "cicerone-topology-edits", "version": 1, "edits": [...]}.
std::string topologyEditToJson(const TopologyEdit& edit);
std::string topologyEditsToJson(const std::vector<TopologyEdit>& edits);

/// Read back; anything else is an Error that names `origin` and the place.
Result<TopologyEdit> topologyEditFromJson(const std::string& text, const std::string& origin);
Result<std::vector<TopologyEdit>> topologyEditsFromJson(const std::string& text,
                                                        const std::string& origin);

}  // namespace cicerone::topology
