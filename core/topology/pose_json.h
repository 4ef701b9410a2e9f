#pragma once

// Poses in the topology module's JSON files: {"x": m, "y": m, "theta": rad}, full precision so
// that a saved map reads back bit for bit.

#include <nlohmann/json.hpp>

#include "core/common/json_fields.h"
#include "core/geometry/pose2.h"

namespace cicerone::topology {

inline nlohmann::json poseToJson(const geometry::Pose2& p) {
  return {{"x", p.x()}, {"y", p.y()}, {"theta", p.theta()}};
}

inline geometry::Pose2 poseFromJson(const json::Fields& fields) {
  return {fields.number("x"), fields.number("y"), fields.number("theta")};
}

}  // namespace cicerone::topology
