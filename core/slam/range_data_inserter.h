#pragma once

#include "core/slam/probability_grid.h"
#include "core/slam/range_data.h"
#include "core/slam/slam_options.h"

namespace cicerone::slam {

/// The four-region beam model, as a Bayesian log-odds update of a ProbabilityGrid:
/// 1. free:     every cell a beam crosses before its end point gets the miss update;
/// 2. occupied: the cell of the end point gets the hit update;
/// 3. behind the hit, and 4. outside the field of view: no update (the cells stay as they were).
/// No-return beams (max range) only clear free space, along ScanFilterOptions::miss_ray_length.
/// Each cell changes at most once per scan; hits win over misses.
class RangeDataInserter {
 public:
  explicit RangeDataInserter(const GridOptions& options);

  /// `data` must be in the grid's frame.
  void insert(const RangeData& data, ProbabilityGrid& grid) const;

  int hitDelta() const { return hit_delta_; }
  int missDelta() const { return miss_delta_; }

 private:
  int hit_delta_;
  int miss_delta_;
};

/// Visits the cells crossed by the segment from `begin` to `end` in order (Amanatides & Woo
/// 1987), not including the cell that contains `end`.
template <typename Visit>
void traceRay(const ProbabilityGrid& grid, const Eigen::Vector2f& begin, const Eigen::Vector2f& end,
              Visit&& visit) {
  const double r = grid.resolution();
  const double x0 = (begin.x() - grid.origin().x()) / r, y0 = (begin.y() - grid.origin().y()) / r;
  const double x1 = (end.x() - grid.origin().x()) / r, y1 = (end.y() - grid.origin().y()) / r;
  int ix = int(std::floor(x0)), iy = int(std::floor(y0));
  const int ex = int(std::floor(x1)), ey = int(std::floor(y1));
  const double dx = x1 - x0, dy = y1 - y0;
  const int step_x = dx > 0 ? 1 : -1, step_y = dy > 0 ? 1 : -1;
  constexpr double kInf = 1e300;
  const double t_delta_x = dx != 0 ? 1.0 / std::abs(dx) : kInf;
  const double t_delta_y = dy != 0 ? 1.0 / std::abs(dy) : kInf;
  double t_max_x = dx > 0 ? (ix + 1 - x0) * t_delta_x : dx < 0 ? (x0 - ix) * t_delta_x : kInf;
  double t_max_y = dy > 0 ? (iy + 1 - y0) * t_delta_y : dy < 0 ? (y0 - iy) * t_delta_y : kInf;
  // Exactly |ex - ix| + |ey - iy| cell steps lead from the first cell to the last one.
  for (int n = std::abs(ex - ix) + std::abs(ey - iy); n > 0; --n) {
    visit(Eigen::Array2i(ix, iy));
    if (t_max_x < t_max_y) {
      t_max_x += t_delta_x;
      ix += step_x;
    } else {
      t_max_y += t_delta_y;
      iy += step_y;
    }
  }
}

}  // namespace cicerone::slam
