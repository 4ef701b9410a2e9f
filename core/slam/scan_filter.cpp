#include "core/slam/scan_filter.h"

#include <cmath>
#include <algorithm>
#include <cstdint>
#include <limits>
#include <unordered_set>

namespace cicerone::slam {

RangeData filterScan(const sensors::LaserScan& scan, const ScanFilterOptions& options,
                     ScanInputStats& stats, std::vector<int>* return_beams) {
  RangeData out;
  if (return_beams) return_beams->clear();
  out.origin = scan.T_base_laser.translation().cast<float>();
  const float min_range = std::max(scan.range_min, options.min_range);
  const float max_range = std::min(scan.range_max, options.max_range);
  out.returns.reserve(scan.ranges.size());
  for (size_t i = 0; i < scan.ranges.size(); ++i) {
    ++stats.beams;
    const float r = scan.ranges[i];
    const float a = scan.angle(i);
    const Eigen::Vector2d dir(std::cos(a), std::sin(a));
    bool miss = false;
    if (std::isnan(r) || r == -INFINITY) {
      ++stats.not_a_number;
      continue;
    } else if (r == INFINITY || r >= scan.range_max) {
      ++stats.no_return;
      miss = true;
    } else if (r < min_range) {
      ++stats.too_close;
      continue;
    } else if (r > max_range) {
      ++stats.beyond_filter;
      miss = true;
    }
    if (miss) {
      const double length = std::min(double(options.miss_ray_length), double(max_range));
      out.misses.push_back((scan.T_base_laser * (length * dir)).cast<float>());
    } else {
      ++stats.returns;
      out.returns.push_back((scan.T_base_laser * (double(r) * dir)).cast<float>());
      if (return_beams) return_beams->push_back(int(i));
    }
  }
  return out;
}

std::vector<std::size_t> voxelFilterIndices(const std::vector<Eigen::Vector2f>& points, float size) {
  std::unordered_set<int64_t> seen;
  seen.reserve(points.size() * 2);
  std::vector<std::size_t> out;
  out.reserve(points.size());
  for (std::size_t i = 0; i < points.size(); ++i) {
    const auto& p = points[i];
    const int64_t ix = int64_t(std::floor(p.x() / size)), iy = int64_t(std::floor(p.y() / size));
    if (seen.insert((ix << 32) ^ (iy & 0xffffffff)).second) out.push_back(i);
  }
  return out;
}

std::vector<float> samplingWeights(const std::vector<Eigen::Vector2f>& returns, float spacing) {
  std::vector<float> w(returns.size(), 1.0f);
  if (spacing <= 0.0f || returns.size() < 2) return w;
  for (std::size_t i = 0; i < returns.size(); ++i) {
    float d = std::numeric_limits<float>::infinity();
    if (i > 0) d = std::min(d, (returns[i] - returns[i - 1]).norm());
    if (i + 1 < returns.size()) d = std::min(d, (returns[i + 1] - returns[i]).norm());
    if (d > spacing) w[i] = spacing / d;
  }
  return w;
}

std::vector<Eigen::Vector2f> voxelFilter(const std::vector<Eigen::Vector2f>& points, float size) {
  std::unordered_set<int64_t> seen;
  seen.reserve(points.size() * 2);
  std::vector<Eigen::Vector2f> out;
  out.reserve(points.size());
  for (const auto& p : points) {
    const int64_t ix = int64_t(std::floor(p.x() / size)), iy = int64_t(std::floor(p.y() / size));
    if (seen.insert((ix << 32) ^ (iy & 0xffffffff)).second) out.push_back(p);
  }
  return out;
}

}  // namespace cicerone::slam
