#pragma once

#include <Eigen/Core>
#include <cstddef>

namespace cicerone::modeling {

/// The sufficient statistics of a point set for a total-least-squares line: count, mean and
/// scatter matrix. Two sets merge exactly (Chan et al.'s pairwise update), so lines that are
/// merged across thousands of scans are refitted over all their points without revisiting them.
class LineFit {
 public:
  void add(const Eigen::Vector2d& p);
  void merge(const LineFit& other);

  std::size_t count() const { return n_; }
  const Eigen::Vector2d& mean() const { return mean_; }
  /// Unit direction of the best line (largest spread); x axis for fewer than two points.
  Eigen::Vector2d direction() const;
  /// Unit normal of the best line.
  Eigen::Vector2d normal() const {
    const Eigen::Vector2d d = direction();
    return {-d.y(), d.x()};
  }
  /// Root mean square distance of the points from the best line.
  double rms() const;
  /// Signed distance of p from the best line.
  double distance(const Eigen::Vector2d& p) const { return normal().dot(p - mean_); }
  /// Position of p along the best line, from the mean.
  double along(const Eigen::Vector2d& p) const { return direction().dot(p - mean_); }
  Eigen::Vector2d pointAt(double s) const { return mean_ + s * direction(); }

 private:
  std::size_t n_ = 0;
  Eigen::Vector2d mean_ = Eigen::Vector2d::Zero();
  Eigen::Matrix2d scatter_ = Eigen::Matrix2d::Zero();  ///< sum of (p - mean)(p - mean)^T
};

}  // namespace cicerone::modeling
