#pragma once

#include <Eigen/Core>
#include <vector>

#include "core/slam/scan_match.h"
#include "core/slam/slam_options.h"

namespace ceres {
class CostFunction;
}

namespace cicerone::slam {

/// Least-squares scan-to-grid refinement: minimises the interpolated "free-ness" (1 - p,
/// bicubic over the cells) at every point, plus a small pull towards a prior pose.
class CeresScanMatcher {
 public:
  explicit CeresScanMatcher(const CeresMatcherOptions& options);

  /// Starts at `initial`, pulled towards `prior`; both are poses of the scan in the grid frame.
  /// `weights` (one per point, or empty: all 1) weigh the points' costs.
  geometry::Pose2 match(const geometry::Pose2& prior, const geometry::Pose2& initial,
                        const std::vector<Eigen::Vector2f>& points, const ProbabilityGrid& grid,
                        const std::vector<float>& weights = {}) const;

 private:
  /// sqrt of the 2x2 information of the odometry translation prior.
  Eigen::Matrix2d translationPriorWeight(const ceres::CostFunction& occupied,
                                         const double* pose) const;

  CeresMatcherOptions options_;
};

}  // namespace cicerone::slam
