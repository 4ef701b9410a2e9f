#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <vector>

namespace cicerone::slam {

/// An occupancy grid that stores, per cell, the log-odds of being occupied (fixed point, int16)
/// or "unknown". Cells are axis-aligned squares; cell (0, 0) has its lower-left corner at
/// origin(). The grid grows (in powers of two) to include any point that is inserted.
class ProbabilityGrid {
 public:
  /// Probabilities are clamped to this range, so that a cell can always change its mind.
  static constexpr float kMinProbability = 0.1f;
  static constexpr float kMaxProbability = 0.97f;
  /// Fixed-point scale of the stored log-odds: 1/1024 is far below any update step.
  static constexpr float kLogOddsScale = 1024.0f;
  static constexpr int16_t kUnknown = INT16_MIN;

  /// A grid of `initial_cells`^2 cells centred on `center`.
  ProbabilityGrid(double resolution, const Eigen::Vector2d& center, int initial_cells = 128);

  double resolution() const { return resolution_; }
  const Eigen::Vector2d& origin() const { return origin_; }
  int width() const { return width_; }
  int height() const { return height_; }

  /// The cell containing p (may be outside the grid).
  Eigen::Array2i cellIndex(const Eigen::Vector2d& p) const {
    return {int(std::floor((p.x() - origin_.x()) / resolution_)),
            int(std::floor((p.y() - origin_.y()) / resolution_))};
  }
  Eigen::Vector2d cellCenter(const Eigen::Array2i& c) const {
    return origin_ + resolution_ * (c.cast<double>() + 0.5).matrix();
  }
  bool contains(const Eigen::Array2i& c) const {
    return c.x() >= 0 && c.y() >= 0 && c.x() < width_ && c.y() < height_;
  }
  int flatIndex(const Eigen::Array2i& c) const { return c.y() * width_ + c.x(); }

  bool isKnown(const Eigen::Array2i& c) const {
    return contains(c) && log_odds_[flatIndex(c)] != kUnknown;
  }
  /// P(occupied); unknown and outside cells give kMinProbability, which is what the scan
  /// matchers want: a scan is pulled towards walls that were seen, never into the unknown.
  float probability(const Eigen::Array2i& c) const {
    return contains(c) ? probabilityOfValue(log_odds_[flatIndex(c)]) : kMinProbability;
  }
  /// The same, with `unknown` for unknown and outside cells.
  float probabilityOr(const Eigen::Array2i& c, float unknown) const {
    if (!contains(c)) return unknown;
    const int16_t v = log_odds_[flatIndex(c)];
    return v == kUnknown ? unknown : probability_table_[v];
  }
  float probabilityAt(int flat_index) const { return probabilityOfValue(log_odds_[flat_index]); }
  float probabilityAtOr(int flat_index, float unknown) const {
    const int16_t v = log_odds_[flat_index];
    return v == kUnknown ? unknown : probability_table_[v];
  }
  /// The lowest P(occupied) any cell has held (0.5 before the first update): how sure of free
  /// space this grid is. Young grids are barely below 0.5, well-observed ones reach the minimum.
  float lowestProbability() const {
    return lowest_value_ > 0 ? 0.5f : probability_table_[lowest_value_];
  }
  /// Stored log-odds (ln(p / (1 - p))) of a known cell.
  float logOdds(const Eigen::Array2i& c) const { return log_odds_[flatIndex(c)] / kLogOddsScale; }

  /// Grows the grid so that p is inside it.
  void growToInclude(const Eigen::Vector2d& p);

  /// Starts one scan's update: afterwards each cell accepts at most one update until the next
  /// call, so that a wall hit by several beams is not over-counted.
  void beginUpdate();
  /// Adds `delta` (fixed-point log-odds) to a cell inside the grid; an unknown cell starts at
  /// p = 0.5. Returns false if the cell was already updated since beginUpdate().
  bool applyLogOdds(const Eigen::Array2i& c, int delta);
  /// Drops the per-scan bookkeeping once the grid will not change any more.
  void finishUpdates();

  /// The smallest box of known cells: [min, max] inclusive; empty grids give min > max.
  void knownBounds(Eigen::Array2i& min, Eigen::Array2i& max) const;

  static int16_t logOddsValue(float probability);
  static float probabilityOfValue(int16_t value) {
    return value == kUnknown ? kMinProbability : probability_table_[value];
  }

 private:
  double resolution_;
  Eigen::Vector2d origin_;
  int width_;
  int height_;
  /// p for every storable log-odds value (indexed by the value itself), built once.
  static const float* const probability_table_;

  std::vector<int16_t> log_odds_;
  std::vector<uint8_t> update_stamp_;  ///< per cell: the update generation it was last changed in
  uint8_t generation_ = 0;
  int16_t lowest_value_ = INT16_MAX;
};

}  // namespace cicerone::slam
