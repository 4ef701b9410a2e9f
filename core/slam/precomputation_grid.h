#pragma once

#include <cstdint>
#include <vector>

#include "core/slam/probability_grid.h"

namespace cicerone::slam {

/// For branch and bound: cell (x, y) holds the maximum probability over the `width` x `width`
/// block of grid cells [x, x + width) x [y, y + width), so that a score computed on it bounds
/// the score of every offset inside that block from above. Values are quantised to 0...255
/// over [kMinProbability, kMaxProbability]; it covers the known part of the grid.
class PrecomputationGrid {
 public:
  PrecomputationGrid(const ProbabilityGrid& grid, int width);

  /// Quantised value at grid cell (x, y); 0 (kMinProbability) outside.
  int value(int x, int y) const {
    const int ix = x - offset_x_, iy = y - offset_y_;
    return (unsigned(ix) < unsigned(width_) && unsigned(iy) < unsigned(height_))
               ? cells_[size_t(iy) * size_t(width_) + size_t(ix)]
               : 0;
  }
  static float toProbability(int value) {
    return ProbabilityGrid::kMinProbability +
           float(value) * (ProbabilityGrid::kMaxProbability - ProbabilityGrid::kMinProbability) /
               255.0f;
  }

 private:
  int offset_x_ = 0, offset_y_ = 0;  ///< grid cell of cells_[0]
  int width_ = 0, height_ = 0;
  std::vector<uint8_t> cells_;
};

}  // namespace cicerone::slam
