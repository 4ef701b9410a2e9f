#pragma once

#include <string>
#include <variant>
#include <vector>

#include "core/common/result.h"
#include "core/io/session_store.h"
#include "core/modeling/plan_edit.h"
#include "core/topology/topology_edit.h"

namespace cicerone::exporting {

/// One step of the curator's undo history: a correction of the hybrid map or of the floor plan.
/// The history is one list for both, in the order she made them, as the window's undo stack is.
using CuratorEdit = std::variant<topology::TopologyEdit, modeling::PlanEdit>;

struct CuratorHistory {
  std::vector<CuratorEdit> edits;
  std::size_t applied = 0;  ///< the first `applied` are in force; the rest were undone
};

/// The session's edit layer that holds it.
inline constexpr const char* kUndoLayer = "undo";

/// Each edit as {"layer": "topology"|"plan", "edit": ...} with the layers' own codecs.
io::EditHistory encodeHistory(const CuratorHistory& history);
/// Errors name the session file and the step.
Result<CuratorHistory> decodeHistory(const io::EditHistory& stored, const std::string& origin);

/// The edits in force, split by layer, in order.
std::vector<topology::TopologyEdit> topologyEditsInForce(const CuratorHistory& history);
std::vector<modeling::PlanEdit> planEditsInForce(const CuratorHistory& history);

}  // namespace cicerone::exporting
