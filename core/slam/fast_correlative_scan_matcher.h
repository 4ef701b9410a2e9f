#pragma once

#include <vector>

#include "core/slam/precomputation_grid.h"
#include "core/slam/scan_match.h"
#include "core/slam/slam_options.h"

namespace cicerone::slam {

/// Branch-and-bound correlative matching in a large window (Hess et al., ICRA 2016): candidates
/// on coarse offset blocks are scored against precomputed max-grids, which bound every finer
/// offset in the block; only blocks that can still beat the best score are split. The result
/// is the exact optimum of the discretised search, found without scoring every offset.
class FastCorrelativeScanMatcher {
 public:
  /// Precomputes branch_and_bound_depth grids for `grid` (which must outlive this object).
  FastCorrelativeScanMatcher(const ProbabilityGrid& grid, const LoopClosureOptions& options);

  /// Searches around `initial` (pose of the scan in the grid frame); returns true and the best
  /// pose if its score exceeds `min_score`.
  bool match(const geometry::Pose2& initial, const std::vector<Eigen::Vector2f>& points,
             double min_score, ScanMatch* result) const {
    return match(initial, points, min_score, options_.linear_search_window,
                 options_.angular_search_window, result);
  }
  /// The same in a window of the given half widths (m, rad).
  bool match(const geometry::Pose2& initial, const std::vector<Eigen::Vector2f>& points,
             double min_score, double linear_window, double angular_window,
             ScanMatch* result) const;

 private:
  struct Candidate {
    int angle = 0;  ///< index into the rotated scans
    int x = 0, y = 0;
    float score = 0.0f;
  };
  float score(const std::vector<Eigen::Array2i>& scan, int level, int x, int y) const;
  Candidate branchAndBound(const std::vector<std::vector<Eigen::Array2i>>& scans,
                           std::vector<Candidate>& candidates, int level, float min_score,
                           int linear_cells) const;

  const ProbabilityGrid& grid_;
  LoopClosureOptions options_;
  std::vector<PrecomputationGrid> levels_;  ///< level h: blocks of 2^h cells
};

}  // namespace cicerone::slam
