#pragma once

#include <cstddef>
#include <vector>

#include "core/sensors/laser_scan.h"
#include "core/slam/range_data.h"
#include "core/slam/slam_options.h"

namespace cicerone::slam {

/// What was found in the scans, for the report: bad input is counted, never fatal.
struct ScanInputStats {
  std::size_t beams = 0;
  std::size_t returns = 0;      ///< beams used as hits
  std::size_t no_return = 0;    ///< at or beyond the laser's range_max, or +inf: clear free space only
  std::size_t beyond_filter = 0;///< valid but farther than ScanFilterOptions::max_range: treated as no return
  std::size_t too_close = 0;    ///< below range_min or ScanFilterOptions::min_range: ignored
  std::size_t not_a_number = 0; ///< NaN or -inf: ignored
};

/// Turns a scan into range data in the robot base frame (through T_base_laser) and counts
/// what was wrong with it.
RangeData filterScan(const sensors::LaserScan& scan, const ScanFilterOptions& options,
                     ScanInputStats& stats);

/// Keeps the first point in each square voxel of side `size` (so the result depends only on
/// the input order, not on hashing).
std::vector<Eigen::Vector2f> voxelFilter(const std::vector<Eigen::Vector2f>& points, float size);

}  // namespace cicerone::slam
