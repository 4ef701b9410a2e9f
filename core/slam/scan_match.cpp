#include "core/slam/scan_match.h"

#include <algorithm>
#include <cmath>

#include "core/slam/range_data.h"

namespace cicerone::slam {

double scoreScan(const ProbabilityGrid& grid, const geometry::Pose2& pose,
                 const std::vector<Eigen::Vector2f>& points) {
  if (points.empty()) return 0.0;
  double sum = 0.0;
  for (const auto& p : transformPoints(pose, points)) {
    sum += grid.probability(grid.cellIndex(p.cast<double>()));
  }
  return sum / double(points.size());
}

double angularSearchStep(double resolution, const std::vector<Eigen::Vector2f>& points) {
  float max_range = 0.0f;
  for (const auto& p : points) max_range = std::max(max_range, p.norm());
  max_range = std::max(max_range, float(resolution));
  // The chord of length `resolution` at radius max_range (law of cosines).
  const double c = 1.0 - resolution * resolution / (2.0 * double(max_range) * double(max_range));
  return std::acos(std::clamp(c, -1.0, 1.0));
}

}  // namespace cicerone::slam
