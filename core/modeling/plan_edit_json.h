#pragma once

#include <string>
#include <vector>

#include "core/common/result.h"
#include "core/modeling/plan_edit.h"

namespace cicerone::modeling {

/// The curator's plan edits as JSON, for the session's undo history. One edit is an object
/// named by "edit" (metres, full precision):
///  {"edit": "move_endpoint", "wall", "end": "a"|"b", "x", "y", "with_connected"},
///  {"edit": "split", "wall", "x", "y", "first_id", "second_id"},
///  {"edit": "merge", "first", "second"}, {"edit": "delete", "wall"},
///  {"edit": "add", "id", "x1", "y1", "x2", "y2", "height"},
///  {"edit": "set_height", "wall", "height"}.
/// A list is {"format": "cicerone-plan-edits", "version": 1, "edits": [...]}.
std::string planEditToJson(const PlanEdit& edit);
std::string planEditsToJson(const std::vector<PlanEdit>& edits);

/// Read back; anything else is an Error that names `origin` and the place.
Result<PlanEdit> planEditFromJson(const std::string& text, const std::string& origin);
Result<std::vector<PlanEdit>> planEditsFromJson(const std::string& text, const std::string& origin);

}  // namespace cicerone::modeling
