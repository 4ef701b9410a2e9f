#include "core/modeling/point_filters.h"

#include <algorithm>
#include <cmath>
#include <unordered_map>

namespace cicerone::modeling {
namespace {

std::int64_t cellKey(std::int64_t x, std::int64_t y) { return (x << 32) ^ (y & 0xffffffff); }

/// Points bucketed in square cells, for exact k-nearest-neighbour distances in the plane.
class BucketIndex {
 public:
  BucketIndex(const std::vector<Eigen::Vector2d>& points, double cell)
      : points_(points), cell_(cell) {
    for (std::size_t i = 0; i < points.size(); ++i) buckets_[key(points[i])].push_back(i);
  }

  /// Mean distance from point i to its k nearest other points, searching out to `max_rings`
  /// cells; neighbours not found within that count as that far away.
  double meanNeighbourDistance(std::size_t i, int k, int max_rings) const {
    const Eigen::Vector2d& p = points_[i];
    const std::int64_t cx = cellIndex(p.x()), cy = cellIndex(p.y());
    std::vector<double> found;  // squared distances
    for (int ring = 0; ring <= max_rings; ++ring) {
      for (std::int64_t x = cx - ring; x <= cx + ring; ++x)
        for (std::int64_t y = cy - ring; y <= cy + ring; ++y) {
          if (std::max(std::abs(x - cx), std::abs(y - cy)) != ring) continue;  // this ring only
          const auto it = buckets_.find(cellKey(x, y));
          if (it == buckets_.end()) continue;
          for (std::size_t j : it->second)
            if (j != i) found.push_back((points_[j] - p).squaredNorm());
        }
      // Everything within `ring` cells of p's cell is seen; a neighbour outside is at least
      // ring * cell away, so once k points are nearer than that the search is complete.
      if (int(found.size()) >= k) {
        std::nth_element(found.begin(), found.begin() + (k - 1), found.end());
        const double reach = ring * cell_;
        if (found[std::size_t(k - 1)] <= reach * reach) break;
      }
    }
    const double far = (max_rings + 1) * cell_;
    std::sort(found.begin(), found.end());
    double sum = 0.0;
    for (int n = 0; n < k; ++n)
      sum += n < int(found.size()) ? std::sqrt(found[std::size_t(n)]) : far;
    return sum / k;
  }

 private:
  std::int64_t cellIndex(double v) const { return std::int64_t(std::floor(v / cell_)); }
  std::int64_t key(const Eigen::Vector2d& p) const {
    return cellKey(cellIndex(p.x()), cellIndex(p.y()));
  }

  const std::vector<Eigen::Vector2d>& points_;
  double cell_;
  std::unordered_map<std::int64_t, std::vector<std::size_t>> buckets_;
};

}  // namespace

std::size_t rejectUnconfirmedReturns(PointStore& store, const slam::ProbabilityGrid& grid,
                                     const DynamicFilterOptions& options) {
  std::size_t rejected = 0;
  for (std::size_t i = 0; i < store.points.size(); ++i) {
    if (!store.keep[i]) continue;
    const Eigen::Array2i c = grid.cellIndex(store.points[i]);
    float best = 0.0f;
    for (int dy = -options.window; dy <= options.window; ++dy)
      for (int dx = -options.window; dx <= options.window; ++dx)
        best = std::max(best, grid.probabilityOr(c + Eigen::Array2i(dx, dy), 0.0f));
    if (best < options.min_probability) {
      store.keep[i] = 0;
      ++rejected;
    }
  }
  return rejected;
}

std::size_t rejectStatisticalOutliers(PointStore& store, const OutlierOptions& options) {
  // Thin to one point (the centroid) per voxel first: walls seen from thousands of poses would
  // otherwise give every return hundreds of neighbours at zero distance, and cost as much.
  std::unordered_map<std::int64_t, std::size_t> voxel_of_key;
  std::vector<std::size_t> voxel_of_point(store.points.size(), SIZE_MAX);
  std::vector<Eigen::Vector2d> sums;
  std::vector<int> counts;
  for (std::size_t i = 0; i < store.points.size(); ++i) {
    if (!store.keep[i]) continue;
    const Eigen::Vector2d& p = store.points[i];
    const std::int64_t key = cellKey(std::int64_t(std::floor(p.x() / options.voxel)),
                                     std::int64_t(std::floor(p.y() / options.voxel)));
    auto [it, inserted] = voxel_of_key.try_emplace(key, sums.size());
    if (inserted) {
      sums.push_back(Eigen::Vector2d::Zero());
      counts.push_back(0);
    }
    sums[it->second] += p;
    ++counts[it->second];
    voxel_of_point[i] = it->second;
  }
  const std::size_t n = sums.size();
  if (n <= std::size_t(options.neighbours)) return 0;
  std::vector<Eigen::Vector2d> centroids(n);
  for (std::size_t v = 0; v < n; ++v) centroids[v] = sums[v] / counts[v];

  const double cell = 4.0 * options.voxel;
  const BucketIndex index(centroids, cell);
  std::vector<double> mean_distance(n);
  double sum = 0.0, sum_squares = 0.0;
  for (std::size_t v = 0; v < n; ++v) {
    mean_distance[v] = index.meanNeighbourDistance(v, options.neighbours, 6);
    sum += mean_distance[v];
    sum_squares += mean_distance[v] * mean_distance[v];
  }
  const double mean = sum / double(n);
  const double sigma = std::sqrt(std::max(0.0, sum_squares / double(n) - mean * mean));
  const double limit = mean + options.sigma * sigma;

  std::size_t rejected = 0;
  for (std::size_t i = 0; i < store.points.size(); ++i)
    if (store.keep[i] && mean_distance[voxel_of_point[i]] > limit) {
      store.keep[i] = 0;
      ++rejected;
    }
  return rejected;
}

}  // namespace cicerone::modeling
