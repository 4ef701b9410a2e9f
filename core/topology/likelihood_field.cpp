#include "core/topology/likelihood_field.h"

#include <algorithm>
#include <cmath>

namespace cicerone::topology {

LikelihoodField::LikelihoodField(const std::vector<Eigen::Vector2d>& map_points,
                                 LikelihoodFieldOptions options)
    : options_(options) {
  build(map_points, nullptr);
}

LikelihoodField::LikelihoodField(const std::vector<Eigen::Vector2d>& map_points,
                                 const std::vector<Eigen::Vector2d>& origins,
                                 LikelihoodFieldOptions options)
    : options_(options) {
  build(map_points, origins.size() == map_points.size() ? &origins : nullptr);
}

void LikelihoodField::build(const std::vector<Eigen::Vector2d>& map_points,
                            const std::vector<Eigen::Vector2d>* origins) {
  if (map_points.empty()) return;  // every lookup is "off the map"
  Eigen::Vector2d lo = map_points.front(), hi = map_points.front();
  for (const auto& p : map_points) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  if (origins)
    for (const auto& o : *origins) {
      lo = lo.cwiseMin(o);
      hi = hi.cwiseMax(o);
    }
  const double res = options_.resolution;
  const double margin = options_.max_distance + res;
  origin_ = lo - Eigen::Vector2d::Constant(margin);
  width_ = int(std::ceil((hi.x() - lo.x() + 2 * margin) / res)) + 1;
  height_ = int(std::ceil((hi.y() - lo.y() + 2 * margin) / res)) + 1;
  distance_.assign(size_t(width_) * size_t(height_), float(options_.max_distance));
  // Exact distances within max_distance: each point stamps the disc of cells around it. Local
  // maps hold a few thousand points, so this takes milliseconds and needs no distance transform.
  const int reach = int(std::ceil(options_.max_distance / res));
  for (const auto& p : map_points) {
    const int cx = int(std::floor((p.x() - origin_.x()) / res));
    const int cy = int(std::floor((p.y() - origin_.y()) / res));
    for (int y = std::max(0, cy - reach); y <= std::min(height_ - 1, cy + reach); ++y) {
      for (int x = std::max(0, cx - reach); x <= std::min(width_ - 1, cx + reach); ++x) {
        const Eigen::Vector2d centre = origin_ + res * Eigen::Vector2d(x + 0.5, y + 0.5);
        float& d = distance_[size_t(y) * size_t(width_) + size_t(x)];
        d = std::min(d, float((centre - p).norm()));
      }
    }
  }
  if (!origins) return;
  // Seen: the cells each beam crossed, up to a little beyond its return.
  seen_.assign(distance_.size(), 0);
  for (size_t i = 0; i < map_points.size(); ++i) {
    const Eigen::Vector2d from = (*origins)[i];
    const Eigen::Vector2d ray = map_points[i] - from;
    const double length = ray.norm() + options_.seen_beyond;
    if (length <= 0.0) continue;
    const Eigen::Vector2d dir = ray.normalized();
    for (double s = 0.0; s <= length; s += 0.5 * res) {
      const int c = cellIndex(from + s * dir);
      if (c >= 0) seen_[size_t(c)] = 1;
    }
  }
}

int LikelihoodField::cellIndex(const Eigen::Vector2d& p) const {
  const int x = int(std::floor((p.x() - origin_.x()) / options_.resolution));
  const int y = int(std::floor((p.y() - origin_.y()) / options_.resolution));
  if (x < 0 || y < 0 || x >= width_ || y >= height_) return -1;
  return y * width_ + x;
}

double LikelihoodField::distance(const Eigen::Vector2d& p) const {
  // Bilinear between the four nearest cell centres, so that the field is smooth below a cell.
  const double gx = (p.x() - origin_.x()) / options_.resolution - 0.5;
  const double gy = (p.y() - origin_.y()) / options_.resolution - 0.5;
  const int x0 = int(std::floor(gx)), y0 = int(std::floor(gy));
  if (x0 < 0 || y0 < 0 || x0 + 1 >= width_ || y0 + 1 >= height_) return options_.max_distance;
  const double fx = gx - x0, fy = gy - y0;
  const float* row0 = &distance_[size_t(y0) * size_t(width_) + size_t(x0)];
  const float* row1 = row0 + width_;
  return (1 - fy) * ((1 - fx) * row0[0] + fx * row0[1]) + fy * ((1 - fx) * row1[0] + fx * row1[1]);
}

bool LikelihoodField::seen(const Eigen::Vector2d& p) const {
  if (seen_.empty()) return true;
  const int c = cellIndex(p);
  return c >= 0 && seen_[size_t(c)] != 0;
}

double LikelihoodField::logLikelihood(const geometry::Pose2& pose,
                                      const std::vector<Eigen::Vector2d>& points) const {
  const double inv_two_sigma2 = 1.0 / (2.0 * options_.sigma * options_.sigma);
  double sum = 0.0;
  size_t counted = 0;
  for (const auto& p : points) {
    const Eigen::Vector2d q = pose * p;
    if (!seen(q)) continue;
    const double d = distance(q);
    sum += std::log(std::exp(-d * d * inv_two_sigma2) + options_.random_floor);
    ++counted;
  }
  if (points.empty()) return 0.0;
  const size_t at_least = std::max<size_t>(1, points.size() / 4);
  if (counted < at_least) {  // the missing ones as if they had hit nothing
    sum += double(at_least - counted) *
           std::log(std::exp(-options_.max_distance * options_.max_distance * inv_two_sigma2) +
                    options_.random_floor);
    counted = at_least;
  }
  return sum * double(points.size()) / double(counted);
}

}  // namespace cicerone::topology
