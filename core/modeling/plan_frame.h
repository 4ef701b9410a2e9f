#pragma once

#include <Eigen/Core>
#include <vector>

#include "core/modeling/floor_plan.h"

namespace cicerone::modeling {

/// Where a drawing of the plan puts the map on the page. The SVG and the PNG both take it from
/// here, so that the two show the same picture at the same place.
struct PlanFrame {
  Eigen::Vector2d lo = Eigen::Vector2d::Zero();  ///< lower-left corner of the map window (m)
  Eigen::Vector2d hi = Eigen::Vector2d::Ones();  ///< upper-right corner
  double pixels_per_metre = 40.0;

  double width() const { return (hi.x() - lo.x()) * pixels_per_metre; }  ///< px
  double height() const { return (hi.y() - lo.y()) * pixels_per_metre; }
  /// Page position (px, y down) of a map position (y up).
  Eigen::Vector2d toPixel(const Eigen::Vector2d& p) const {
    return {(p.x() - lo.x()) * pixels_per_metre, (hi.y() - p.y()) * pixels_per_metre};
  }
  /// The scale bar: a round length (scaleBarLength of the window's width) ...
  double scaleBar() const;
  /// ... drawn to the right from here, in the band below the walls.
  Eigen::Vector2d scaleBarStart() const { return {lo.x() + 0.3, lo.y() + 0.4}; }
};

/// The window around the walls and `extra` points (nodes, ...): `margin` metres on every side,
/// and 0.8 m more below (the scale bar) and above (a heading).
PlanFrame planFrame(const FloorPlan& plan, double pixels_per_metre, double margin = 1.0,
                    const std::vector<Eigen::Vector2d>& extra = {});

/// The scale bar's length for a drawing `width` metres wide: the largest of 1, 2, 5, 10, 20 ...
/// metres that is at most a fifth of the width (at least 1 m).
double scaleBarLength(double width);

}  // namespace cicerone::modeling
