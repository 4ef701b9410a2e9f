#include "core/slam/precomputation_grid.h"

#include <algorithm>
#include <cmath>
#include <deque>

namespace cicerone::slam {
namespace {

/// out[i] = max(in[i - w + 1 ... i]) over the valid part, for i in [0, n + w - 1): the running
/// maximum of a sliding window, with a monotonic deque (O(n)).
void slidingMax(const uint8_t* in, int n, int stride_in, int w, uint8_t* out, int stride_out) {
  std::deque<int> window;  // indices with decreasing values
  for (int i = 0; i < n + w - 1; ++i) {
    if (i < n) {
      while (!window.empty() && in[window.back() * stride_in] <= in[i * stride_in]) window.pop_back();
      window.push_back(i);
    }
    while (window.front() <= i - w) window.pop_front();
    out[i * stride_out] = in[window.front() * stride_in];
  }
}

}  // namespace

PrecomputationGrid::PrecomputationGrid(const ProbabilityGrid& grid, int width) {
  Eigen::Array2i lo, hi;
  grid.knownBounds(lo, hi);
  if ((lo > hi).any()) return;
  const int w = hi.x() - lo.x() + 1, h = hi.y() - lo.y() + 1;
  std::vector<uint8_t> base(size_t(w) * size_t(h));
  const float scale = 255.0f / (ProbabilityGrid::kMaxProbability - ProbabilityGrid::kMinProbability);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      const float p = grid.probability(Eigen::Array2i(lo.x() + x, lo.y() + y));
      base[size_t(y) * size_t(w) + size_t(x)] =
          uint8_t(std::lround((p - ProbabilityGrid::kMinProbability) * scale));
    }
  }
  // Cell i of the result holds the max over base cells [i - width + 1, i]: it belongs to grid
  // cell lo + i - width + 1, whose block [x, x + width) ends at base cell i.
  width_ = w + width - 1;
  height_ = h + width - 1;
  offset_x_ = lo.x() - width + 1;
  offset_y_ = lo.y() - width + 1;
  std::vector<uint8_t> rows(size_t(width_) * size_t(h));
  for (int y = 0; y < h; ++y) {
    slidingMax(&base[size_t(y) * size_t(w)], w, 1, width, &rows[size_t(y) * size_t(width_)], 1);
  }
  cells_.resize(size_t(width_) * size_t(height_));
  for (int x = 0; x < width_; ++x) slidingMax(&rows[size_t(x)], h, width_, width, &cells_[size_t(x)], width_);
}

}  // namespace cicerone::slam
