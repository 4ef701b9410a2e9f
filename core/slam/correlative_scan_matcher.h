#pragma once

#include <utility>
#include <vector>

#include "core/slam/scan_match.h"
#include "core/slam/slam_options.h"

namespace cicerone::slam {

/// Exhaustive correlative search in a small window around a predicted pose (Olson 2009): every
/// rotation step and every cell offset is scored by the mean grid probability at the points,
/// weighted towards the prediction. Coarse-to-fine in angle: first a step of a few cells at the
/// farthest point, then one-cell steps around the best coarse angle. The best angle is then
/// refined between its two neighbours by a parabola through their scores.
class CorrelativeScanMatcher {
 public:
  explicit CorrelativeScanMatcher(const CorrelativeMatcherOptions& options);

  /// `initial` and the result are poses of the scan in the grid frame; points in the scan frame.
  /// `weights` (one per point, or empty: all 1) weigh the points in the mean.
  ScanMatch match(const geometry::Pose2& initial, const std::vector<Eigen::Vector2f>& points,
                  const ProbabilityGrid& grid, const std::vector<float>& weights = {}) const;

 private:
  /// Best offset over all angles in `angles` (relative to initial), each offset d scaled by
  /// exp(-d^T penalty d); appends each angle's best score to `scores` as (angle, score).
  void search(const geometry::Pose2& initial, const std::vector<Eigen::Vector2f>& points,
              const ProbabilityGrid& grid, const std::vector<float>& weights,
              const Eigen::Matrix2d& penalty, const std::vector<double>& angles, ScanMatch& best,
              std::vector<std::pair<double, double>>& scores) const;

  CorrelativeMatcherOptions options_;
};

}  // namespace cicerone::slam
