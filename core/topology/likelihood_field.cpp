#include "core/topology/likelihood_field.h"

#include <algorithm>
#include <cmath>

namespace cicerone::topology {

LikelihoodField::LikelihoodField(const std::vector<Eigen::Vector2d>& map_points,
                                 LikelihoodFieldOptions options)
    : options_(options) {
  if (map_points.empty()) return;  // every lookup is "off the map"
  Eigen::Vector2d lo = map_points.front(), hi = map_points.front();
  for (const auto& p : map_points) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  const double margin = options_.max_distance + options_.resolution;
  origin_ = lo - Eigen::Vector2d::Constant(margin);
  width_ = int(std::ceil((hi.x() - lo.x() + 2 * margin) / options_.resolution)) + 1;
  height_ = int(std::ceil((hi.y() - lo.y() + 2 * margin) / options_.resolution)) + 1;
  distance_.assign(size_t(width_) * size_t(height_), float(options_.max_distance));
  // Exact distances within max_distance: each point stamps the disc of cells around it. Local
  // maps hold a few thousand points, so this takes milliseconds and needs no distance transform.
  const int reach = int(std::ceil(options_.max_distance / options_.resolution));
  for (const auto& p : map_points) {
    const int cx = int(std::floor((p.x() - origin_.x()) / options_.resolution));
    const int cy = int(std::floor((p.y() - origin_.y()) / options_.resolution));
    for (int y = std::max(0, cy - reach); y <= std::min(height_ - 1, cy + reach); ++y) {
      for (int x = std::max(0, cx - reach); x <= std::min(width_ - 1, cx + reach); ++x) {
        const Eigen::Vector2d centre =
            origin_ + options_.resolution * Eigen::Vector2d(x + 0.5, y + 0.5);
        float& d = distance_[size_t(y) * size_t(width_) + size_t(x)];
        d = std::min(d, float((centre - p).norm()));
      }
    }
  }
}

double LikelihoodField::distance(const Eigen::Vector2d& p) const {
  const int x = int(std::floor((p.x() - origin_.x()) / options_.resolution));
  const int y = int(std::floor((p.y() - origin_.y()) / options_.resolution));
  if (x < 0 || y < 0 || x >= width_ || y >= height_) return options_.max_distance;
  return distance_[size_t(y) * size_t(width_) + size_t(x)];
}

double LikelihoodField::logLikelihood(const geometry::Pose2& pose,
                                      const std::vector<Eigen::Vector2d>& points) const {
  const double inv_two_sigma2 = 1.0 / (2.0 * options_.sigma * options_.sigma);
  double sum = 0.0;
  for (const auto& p : points) {
    const double d = distance(pose * p);
    sum += std::log(std::exp(-d * d * inv_two_sigma2) + options_.random_floor);
  }
  return sum;
}

}  // namespace cicerone::topology
