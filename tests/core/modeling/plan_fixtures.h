#pragma once

#include "core/modeling/floor_plan.h"

namespace cicerone::modeling::fixtures {

inline Wall wall(int id, double x1, double y1, double x2, double y2, int support = 100) {
  Wall w;
  w.id = id;
  w.a = {x1, y1};
  w.b = {x2, y2};
  w.support = support;
  w.confidence = 0.9;
  return w;
}

/// A 6 m x 4 m room, its south wall in two parts with a 1 m door between x = 2 and 3, and an
/// inner wall from the north wall's middle down to y = 2 (a T junction).
inline FloorPlan roomPlan() {
  FloorPlan plan;
  plan.walls = {wall(1, 0, 0, 2, 0), wall(2, 3, 0, 6, 0), wall(3, 6, 0, 6, 4),
                wall(4, 6, 4, 0, 4), wall(5, 0, 4, 0, 0), wall(6, 3, 4, 3, 2)};
  deriveTopology(plan);
  return plan;
}

}  // namespace cicerone::modeling::fixtures
