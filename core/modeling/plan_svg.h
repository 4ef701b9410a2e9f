#pragma once

#include <string>

#include "core/common/result.h"
#include "core/modeling/floor_plan.h"

namespace cicerone::modeling {

struct SvgOptions {
  double pixels_per_metre = 40.0;
  double margin = 1.0;  ///< m around the walls
  std::string title;    ///< written in the top-left corner (e.g. the source)
};

/// A clean drawing of the plan: walls as thick dark strokes, corners as dots, openings as thin
/// dashed lines, a scale bar of a round length; y up as in the map (SVG's y axis is flipped).
std::string floorPlanToSvg(const FloorPlan& plan, const SvgOptions& options = {});
Status writeFloorPlanSvg(const FloorPlan& plan, const std::string& path,
                         const SvgOptions& options = {});

/// The scale bar's length for a drawing `width` metres wide: the largest of 1, 2, 5, 10, 20 ...
/// metres that is at most a fifth of the width (at least 1 m).
double scaleBarLength(double width);

}  // namespace cicerone::modeling
