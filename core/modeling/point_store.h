#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "core/modeling/map_scan.h"

namespace cicerone::modeling {

/// All returns of all scans in one array, in scan and beam order, with the scan they came from.
/// The filters clear `keep` instead of erasing, so indices stay valid through the pipeline.
struct PointStore {
  std::vector<Eigen::Vector2d> points;
  std::vector<std::int32_t> scan;  ///< index of the scan each point came from
  std::vector<std::uint8_t> keep;  ///< 0 once a filter has rejected the point
  /// Points of scan s are [scan_begin[s], scan_begin[s + 1]).
  std::vector<std::size_t> scan_begin;
  std::vector<Eigen::Vector2d> origin;  ///< per scan: the laser's position
  std::vector<double> angle_increment;  ///< per scan

  std::size_t numScans() const { return origin.size(); }
  std::size_t kept() const;
};

PointStore gatherPoints(const std::vector<MapScan>& scans);

}  // namespace cicerone::modeling
