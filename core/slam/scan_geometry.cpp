#include "core/slam/scan_geometry.h"

#include <algorithm>
#include <cmath>

#include <Eigen/Eigenvalues>

namespace cicerone::slam {

Eigen::Matrix2d translationInformation(const std::vector<Eigen::Vector2f>& points,
                                       const std::vector<float>& weights) {
  Eigen::Matrix2d info = Eigen::Matrix2d::Zero();
  const size_t n = points.size();
  for (size_t i = 0; i < n; ++i) {
    const float w = i < weights.size() ? weights[i] : 1.0f;
    if (w <= 0.0f) continue;
    // Neighbours farther than a few beam spacings at this range are another surface.
    const float max_gap = std::max(0.3f, 0.1f * points[i].norm());
    const bool has_prev = i > 0 && (points[i - 1] - points[i]).norm() < max_gap;
    const bool has_next = i + 1 < n && (points[i + 1] - points[i]).norm() < max_gap;
    if (!has_prev && !has_next) continue;
    const Eigen::Vector2f tangent = (has_next ? points[i + 1] : points[i]) - (has_prev ? points[i - 1] : points[i]);
    const float length = tangent.norm();
    if (length <= 0.0f) continue;
    const Eigen::Vector2d normal(-tangent.y() / length, tangent.x() / length);
    info += double(w) * normal * normal.transpose();
  }
  return info;
}

Eigen::Matrix2d degeneracyAwareWeight(const Eigen::Matrix2d& information, double base,
                                      double degenerate, double ratio) {
  if (degenerate <= base || ratio <= 0.0) return base * Eigen::Matrix2d::Identity();
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eig(information);
  // No information at all: every direction is degenerate.
  const double best = std::max(eig.eigenvalues()(1), 1e-12);
  Eigen::Matrix2d w = Eigen::Matrix2d::Zero();
  for (int i = 0; i < 2; ++i) {
    const double share = std::clamp(eig.eigenvalues()(i) / best / ratio, 0.0, 1.0);
    const double weight = base + (degenerate - base) * (1.0 - share);
    w += weight * eig.eigenvectors().col(i) * eig.eigenvectors().col(i).transpose();
  }
  return w;
}

Eigen::Matrix2d rotateMatrix(const Eigen::Matrix2d& m, double angle) {
  const double c = std::cos(angle), s = std::sin(angle);
  Eigen::Matrix2d r;
  r << c, -s, s, c;
  return r * m * r.transpose();
}

}  // namespace cicerone::slam
