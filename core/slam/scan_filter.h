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
/// what was wrong with it. `return_beams`, if given, gets each return's beam index.
RangeData filterScan(const sensors::LaserScan& scan, const ScanFilterOptions& options,
                     ScanInputStats& stats, std::vector<int>* return_beams = nullptr);

/// Keeps the first point in each square voxel of side `size` (so the result depends only on
/// the input order, not on hashing).
std::vector<Eigen::Vector2f> voxelFilter(const std::vector<Eigen::Vector2f>& points, float size);
/// The same, returning the indices of the kept points.
std::vector<std::size_t> voxelFilterIndices(const std::vector<Eigen::Vector2f>& points, float size);

/// A matching weight per return, from how densely the scan samples the surface there: 1 where
/// the neighbouring returns (in beam order) are closer than `spacing`, spacing / d where the
/// nearer neighbour is d away. Where a wall is sampled sparsely (seen at a grazing angle, or far
/// off), where along the wall a return lands is an artefact of the beam angles, not of the wall:
/// a later scan from a pose displaced along that wall reproduces the same pattern displaced with
/// it, and a young grid (holding only the earlier pattern) rewards undoing the displacement.
/// `spacing` <= 0: all weights 1.
std::vector<float> samplingWeights(const std::vector<Eigen::Vector2f>& returns, float spacing);

}  // namespace cicerone::slam
