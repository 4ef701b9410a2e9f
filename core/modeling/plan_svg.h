#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "core/common/result.h"
#include "core/modeling/floor_plan.h"
#include "core/modeling/plan_frame.h"

namespace cicerone::modeling {

/// A place to mark on the plan: a U-node with its label, or a robot's waypoint (R-node).
struct PlanMark {
  enum class Kind { Place, Waypoint };
  Eigen::Vector2d position = Eigen::Vector2d::Zero();  ///< map frame (m)
  std::string label;  ///< written beside a place; waypoints are not labelled
  Kind kind = Kind::Place;
};

struct SvgOptions {
  double pixels_per_metre = 40.0;
  double margin = 1.0;     ///< m around the walls and marks
  std::string title = {};  ///< heads the title block (e.g. the site or the source)
  std::string date = {};   ///< for the title block, as the caller wants it shown; none if empty
  /// Printed at 100 %, the drawing is at 1:scale; 0 picks the round scale nearest to the
  /// screen's (96 px per inch).
  int scale = 0;
  std::vector<PlanMark> marks = {};
};

/// A clean drawing of the plan for documents and exhibitions: walls as thick dark strokes
/// (one <line class="wall"> each), corners as dots, openings as gaps with a door mark (leaf and
/// swing), the marks (labels as <text class="mark-label">), a scale bar of a round length, and a
/// title block with title, date, scale and a note on the axes. y up as in the map.
std::string floorPlanToSvg(const FloorPlan& plan, const SvgOptions& options = {});
Status writeFloorPlanSvg(const FloorPlan& plan, const std::string& path,
                         const SvgOptions& options = {});

/// The printing scale (1:N) that SvgOptions::scale = 0 picks for `pixels_per_metre`.
int roundPrintScale(double pixels_per_metre);

}  // namespace cicerone::modeling
