#include "core/topology/revision_data.h"

#include <algorithm>

namespace cicerone::topology {

std::vector<Eigen::Vector2d> scanPointsInBase(const sensors::LaserScan& scan, int stride) {
  std::vector<Eigen::Vector2d> points;
  points.reserve(scan.ranges.size() / size_t(std::max(1, stride)) + 1);
  for (size_t i = 0; i < scan.ranges.size(); i += size_t(std::max(1, stride))) {
    if (!scan.isValid(i)) continue;
    points.push_back(scan.T_base_laser * scan.point(i).cast<double>());
  }
  return points;
}

}  // namespace cicerone::topology
