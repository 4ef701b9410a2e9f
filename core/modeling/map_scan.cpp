#include "core/modeling/map_scan.h"

#include <cmath>

#include "core/geometry/angle.h"

namespace cicerone::modeling {

MapScan placeScan(const sensors::LaserScan& scan, const geometry::Pose2& T_map_base,
                  const ScanSelectionOptions& options) {
  MapScan out;
  const geometry::Pose2 T_map_laser = T_map_base * scan.T_base_laser;
  out.origin = T_map_laser.translation();
  out.angle_increment = std::abs(double(scan.angle_increment));
  out.points.reserve(scan.ranges.size());
  for (std::size_t i = 0; i < scan.ranges.size(); ++i) {
    if (!scan.isValid(i)) continue;
    const double r = scan.ranges[i];
    if (r < options.min_range || r > options.max_range) continue;
    const double a = scan.angle(i);
    out.points.push_back(T_map_laser * Eigen::Vector2d(r * std::cos(a), r * std::sin(a)));
  }
  return out;
}

std::vector<MapScan> scansInMapFrame(const std::vector<sensors::Message>& messages,
                                     const std::vector<slam::TrajectoryPose>& trajectory,
                                     const ScanSelectionOptions& options) {
  std::vector<MapScan> scans;
  std::string laser;
  std::size_t k = 0;
  bool have_last = false;
  geometry::Pose2 last;
  for (const auto& m : messages) {
    const auto* scan = std::get_if<sensors::LaserScan>(&m);
    if (!scan) continue;
    if (laser.empty()) laser = scan->sensor;
    if (scan->sensor != laser) continue;
    if (k >= trajectory.size()) break;
    const geometry::Pose2& pose = trajectory[k++].pose;
    if (have_last && (pose.translation() - last.translation()).norm() < options.min_travel &&
        std::abs(geometry::angleDiff(pose.theta(), last.theta())) < options.min_turn)
      continue;
    have_last = true;
    last = pose;
    scans.push_back(placeScan(*scan, pose, options));
  }
  return scans;
}

}  // namespace cicerone::modeling
