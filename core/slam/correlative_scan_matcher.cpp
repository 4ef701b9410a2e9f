#include "core/slam/correlative_scan_matcher.h"

#include "core/slam/scan_geometry.h"

#include <algorithm>
#include <cmath>

namespace cicerone::slam {
namespace {

/// Coarse angular steps are this many fine steps.
constexpr int kCoarseFactor = 4;

}  // namespace

CorrelativeScanMatcher::CorrelativeScanMatcher(const CorrelativeMatcherOptions& options)
    : options_(options) {}

ScanMatch CorrelativeScanMatcher::match(const geometry::Pose2& initial,
                                        const std::vector<Eigen::Vector2f>& points,
                                        const ProbabilityGrid& grid,
                                        const std::vector<float>& weights) const {
  ScanMatch best{initial, -1.0};
  if (points.empty()) return best;
  std::vector<float> w = weights;
  if (w.size() != points.size()) w.assign(points.size(), 1.0f);
  const double fine = angularSearchStep(grid.resolution(), points);
  const double coarse = kCoarseFactor * fine;
  // In the grid frame: the prediction's heading turns the scan's shape.
  const Eigen::Matrix2d penalty = degeneracyAwareWeight(
      rotateMatrix(translationInformation(points, w), initial.theta()),
      options_.translation_delta_cost_weight, options_.degenerate_translation_delta_cost_weight,
      options_.degenerate_ratio);
  std::vector<double> angles;
  std::vector<std::pair<double, double>> scores;
  const int n_coarse = int(std::ceil(options_.angular_window / coarse));
  for (int k = -n_coarse; k <= n_coarse; ++k) angles.push_back(k * coarse);
  search(initial, points, grid, w, penalty, angles, best, scores);
  if (best.score <= 0.0) return best;
  const double coarse_best = geometry::angleDiff(best.pose.theta(), initial.theta());
  angles.clear();
  for (int k = -kCoarseFactor + 1; k < kCoarseFactor; ++k) {
    if (k != 0) angles.push_back(coarse_best + k * fine);
  }
  search(initial, points, grid, w, penalty, angles, best, scores);
  // The angles are a lattice of one fine step around the prediction: where the score is flat
  // within a step the best angle stays at the prediction and keeps the odometry's heading error,
  // which the refinement's rotation prior would then hold. The parabola's vertex does not.
  const double best_angle = geometry::angleDiff(best.pose.theta(), initial.theta());
  auto scoreAt = [&](double a) -> double {
    for (const auto& [angle, score] : scores) {
      if (std::abs(angle - a) < 1e-3 * fine) return score;
    }
    return -1.0;
  };
  const double below = scoreAt(best_angle - fine), above = scoreAt(best_angle + fine);
  const double curvature = below - 2.0 * best.score + above;
  if (below >= 0.0 && above >= 0.0 && curvature < 0.0) {
    const double offset = std::clamp(0.5 * (below - above) / curvature, -0.5, 0.5) * fine;
    best.pose = geometry::Pose2(best.pose.x(), best.pose.y(), best.pose.theta() + offset);
  }
  return best;
}

void CorrelativeScanMatcher::search(const geometry::Pose2& initial,
                                    const std::vector<Eigen::Vector2f>& points,
                                    const ProbabilityGrid& grid, const std::vector<float>& weights,
                                    const Eigen::Matrix2d& penalty,
                                    const std::vector<double>& angles, ScanMatch& best,
                                    std::vector<std::pair<double, double>>& scores) const {
  const double res = grid.resolution();
  const int n = int(std::ceil(options_.linear_window / res));
  const int w = grid.width(), h = grid.height();
  const float unknown = options_.unknown_probability;
  std::vector<int> cx(points.size()), cy(points.size());
  double weight_sum = 0.0;
  for (float v : weights) weight_sum += v;
  if (weight_sum <= 0.0) return;
  for (double dtheta : angles) {
    const double theta = initial.theta() + dtheta;
    const double c = std::cos(theta), s = std::sin(theta);
    for (size_t i = 0; i < points.size(); ++i) {
      const double x = c * points[i].x() - s * points[i].y() + initial.x();
      const double y = s * points[i].x() + c * points[i].y() + initial.y();
      cx[i] = int(std::floor((x - grid.origin().x()) / res));
      cy[i] = int(std::floor((y - grid.origin().y()) / res));
    }
    const double angle_cost = options_.rotation_delta_cost_weight * dtheta * dtheta;
    double angle_best = -1.0;
    for (int dy = -n; dy <= n; ++dy) {
      for (int dx = -n; dx <= n; ++dx) {
        double sum = 0.0;
        for (size_t i = 0; i < points.size(); ++i) {
          const int x = cx[i] + dx, y = cy[i] + dy;
          sum += weights[i] * ((unsigned(x) < unsigned(w) && unsigned(y) < unsigned(h))
                                   ? grid.probabilityAtOr(y * w + x, unknown)
                                   : unknown);
        }
        const Eigen::Vector2d d(dx * res, dy * res);
        const double score = sum / weight_sum * std::exp(-(d.dot(penalty * d) + angle_cost));
        angle_best = std::max(angle_best, score);
        if (score > best.score) {
          best.score = score;
          best.pose = geometry::Pose2(initial.x() + dx * res, initial.y() + dy * res, theta);
        }
      }
    }
    scores.emplace_back(dtheta, angle_best);
  }
}

}  // namespace cicerone::slam
