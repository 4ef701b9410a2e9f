#pragma once

#include <Eigen/Core>

#include "core/modeling/floor_plan.h"

namespace cicerone::modeling {

struct SnapOptions {
  double corner_radius = 0.15;  ///< m: a dragged end within this of a corner or wall end joins it
  double angle_tolerance = 0.087;  ///< rad (5 degrees) from a right angle (or straight on)
};

/// What a dragged point was snapped to.
enum class SnapKind { None, Corner, RightAngle };

struct SnapResult {
  Eigen::Vector2d position = Eigen::Vector2d::Zero();
  SnapKind kind = SnapKind::None;
};

/// Where the end `end` of wall `wall_id` lands when the curator drags it to `p`:
/// - onto the nearest end of another wall within corner_radius (corners come first: joining
///   walls is what the curator wants most often);
/// - else so that the wall makes a multiple of 90 degrees with a reference direction, if it is
///   within angle_tolerance of one: the reference is the other wall that meets this wall's fixed
///   end, or, if there is none, the longest other wall (the building's main axis). The point is
///   projected onto that direction through the fixed end, so the wall keeps its dragged length.
/// - else `p` unchanged. An unknown wall id gives `p` unchanged.
SnapResult snapEndpoint(const FloorPlan& plan, int wall_id, WallEnd end, const Eigen::Vector2d& p,
                        const SnapOptions& options = {});

/// `p` onto the nearest wall end or corner of the plan within `radius` (e.g. for drawing a new
/// wall); `p` unchanged if there is none.
SnapResult snapToCorner(const FloorPlan& plan, const Eigen::Vector2d& p, double radius,
                        int ignore_wall_id = -1);

}  // namespace cicerone::modeling
