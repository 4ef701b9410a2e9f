#include "core/modeling/grid_visibility.h"

#include <algorithm>
#include <cmath>

namespace cicerone::modeling {

double seenFreeFraction(const slam::ProbabilityGrid& grid, const Eigen::Vector2d& p,
                        const Eigen::Vector2d& q) {
  const int steps = std::max(1, int(std::ceil((q - p).norm() / grid.resolution())));
  int free = 0;
  for (int k = 0; k <= steps; ++k) {
    const Eigen::Array2i c = grid.cellIndex(p + (q - p) * (double(k) / steps));
    if (grid.isKnown(c) && grid.probability(c) < 0.5f) ++free;
  }
  return double(free) / double(steps + 1);
}

}  // namespace cicerone::modeling
