#pragma once

#include <string>

#include "core/common/result.h"
#include "core/modeling/floor_plan.h"

namespace cicerone::modeling {

/// plan.json: {"format": "cicerone-floorplan", "version": 1, "frame": "map", "units": "m",
///  "walls": [{"id", "x1", "y1", "x2", "y2", "height", "support", "confidence"}],
///  "corners": [{"id", "x", "y", "walls": [ids]}],
///  "openings": [{"wall_a", "wall_b", "x1", "y1", "x2", "y2", "width"}]}
std::string floorPlanToJson(const FloorPlan& plan);
/// Reads the walls of a plan.json (corners and openings are derived again from them, so a file
/// edited by hand cannot contradict itself). Errors name `origin` and the item.
Result<FloorPlan> floorPlanFromJson(const std::string& text, const std::string& origin);

Status writeFloorPlanJson(const FloorPlan& plan, const std::string& path);
Result<FloorPlan> readFloorPlanJson(const std::string& path);

}  // namespace cicerone::modeling
