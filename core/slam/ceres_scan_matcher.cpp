#include "core/slam/ceres_scan_matcher.h"

#include "core/slam/scan_geometry.h"

#include <ceres/ceres.h>
#include <ceres/cubic_interpolation.h>

#include <algorithm>
#include <cmath>
#include <utility>
#include <vector>


namespace cicerone::slam {
namespace {

/// The grid as Ceres' interpolator sees it: row = y cell, column = x cell, value = 1 - p.
/// Unknown and outside cells cost 1 - unknown_probability.
struct FreeSpaceGrid {
  enum { DATA_DIMENSION = 1 };
  FreeSpaceGrid(const ProbabilityGrid& g, float unknown) : grid(g), unknown(unknown) {}
  void GetValue(int row, int column, double* f) const {
    *f = 1.0 - grid.probabilityOr(Eigen::Array2i(column, row), unknown);
  }
  const ProbabilityGrid& grid;
  float unknown;
};

class OccupiedSpaceCost {
 public:
  OccupiedSpaceCost(std::vector<double> scale, const std::vector<Eigen::Vector2f>& points,
                    const ProbabilityGrid& grid, float unknown)
      : scale_(std::move(scale)),
        points_(points),
        grid_(grid),
        adapter_(grid, unknown),
        interpolator_(adapter_) {}

  template <typename T>
  bool operator()(const T* pose, T* residual) const {
    const T c = ceres::cos(pose[2]), s = ceres::sin(pose[2]);
    const double inv_res = 1.0 / grid_.resolution();
    for (size_t i = 0; i < points_.size(); ++i) {
      const T x = c * double(points_[i].x()) - s * double(points_[i].y()) + pose[0];
      const T y = s * double(points_[i].x()) + c * double(points_[i].y()) + pose[1];
      // Cell centres sit at integer interpolation coordinates.
      const T col = (x - grid_.origin().x()) * inv_res - 0.5;
      const T row = (y - grid_.origin().y()) * inv_res - 0.5;
      interpolator_.Evaluate(row, col, &residual[i]);
      residual[i] = scale_[i] * residual[i];
    }
    return true;
  }

 private:
  std::vector<double> scale_;  ///< per point
  const std::vector<Eigen::Vector2f>& points_;
  const ProbabilityGrid& grid_;
  FreeSpaceGrid adapter_;
  ceres::BiCubicInterpolator<FreeSpaceGrid> interpolator_;
};

/// sqrt(W) (t - t_prior) for a symmetric 2x2 square-root weight.
struct TranslationDeltaCost {
  template <typename T>
  bool operator()(const T* pose, T* residual) const {
    const T dx = pose[0] - x, dy = pose[1] - y;
    residual[0] = w(0, 0) * dx + w(0, 1) * dy;
    residual[1] = w(1, 0) * dx + w(1, 1) * dy;
    return true;
  }
  Eigen::Matrix2d w;
  double x, y;
};

struct RotationDeltaCost {
  template <typename T>
  bool operator()(const T* pose, T* residual) const {
    residual[0] = weight * (pose[2] - theta);
    return true;
  }
  double weight, theta;
};

}  // namespace

CeresScanMatcher::CeresScanMatcher(const CeresMatcherOptions& options) : options_(options) {}

Eigen::Matrix2d CeresScanMatcher::translationPriorWeight(const ceres::CostFunction& occupied,
                                                         const double* pose) const {
  const double base = options_.translation_weight;
  if (options_.degenerate_translation_weight <= base) return base * Eigen::Matrix2d::Identity();
  // What the scan says about the translation (Gauss-Newton information, rotation marginalised
  // out). Along a direction it constrains less than degenerate_ratio times the best one (a
  // corridor's axis), the odometry prior grows towards degenerate_translation_weight.
  const int n = occupied.num_residuals();
  std::vector<double> residuals(static_cast<size_t>(n)), jacobian(3 * static_cast<size_t>(n));
  double* jacobians[1] = {jacobian.data()};
  const double* parameters[1] = {pose};
  if (!occupied.Evaluate(parameters, residuals.data(), jacobians))
    return base * Eigen::Matrix2d::Identity();
  const Eigen::Map<const Eigen::Matrix<double, Eigen::Dynamic, 3, Eigen::RowMajor>> J(
      jacobian.data(), n, 3);
  const Eigen::Matrix3d H = J.transpose() * J;
  Eigen::Matrix2d Ht = H.topLeftCorner<2, 2>();
  if (H(2, 2) > 1e-12) Ht -= H.topRightCorner<2, 1>() * H.bottomLeftCorner<1, 2>() / H(2, 2);
  return degeneracyAwareWeight(Ht, base, options_.degenerate_translation_weight,
                               options_.degenerate_ratio);
}

geometry::Pose2 CeresScanMatcher::match(const geometry::Pose2& prior,
                                        const geometry::Pose2& initial,
                                        const std::vector<Eigen::Vector2f>& points,
                                        const ProbabilityGrid& grid,
                                        const std::vector<float>& weights) const {
  if (points.empty()) return initial;
  // Residual i is sqrt(w_i / sum w) (1 - p_i): the cost is the weighted mean per point.
  std::vector<double> scale(points.size(), 1.0);
  if (weights.size() == points.size()) {
    for (size_t i = 0; i < points.size(); ++i) scale[i] = weights[i];
  }
  double weight_sum = 0.0;
  for (double v : scale) weight_sum += v;
  if (weight_sum <= 0.0) return initial;
  for (double& v : scale) v = options_.occupied_space_weight * std::sqrt(v / weight_sum);
  // Unwrapped angle near the initial one, so that the prior's rotation residual is continuous.
  double pose[3] = {initial.x(), initial.y(), initial.theta()};
  const double prior_theta = initial.theta() + geometry::angleDiff(prior.theta(), initial.theta());
  ceres::Problem::Options problem_options;
  ceres::Problem problem(problem_options);
  auto* occupied = new ceres::AutoDiffCostFunction<OccupiedSpaceCost, ceres::DYNAMIC, 3>(
      new OccupiedSpaceCost(std::move(scale), points, grid,
                            std::max(options_.unknown_probability, grid.lowestProbability())),
      int(points.size()));
  problem.AddResidualBlock(occupied, nullptr, pose);
  const Eigen::Matrix2d sqrt_weight =
      options_.geometric_degeneracy
          ? degeneracyAwareWeight(
                rotateMatrix(translationInformation(points, weights), initial.theta()),
                options_.translation_weight, options_.degenerate_translation_weight,
                options_.degenerate_ratio)
          : translationPriorWeight(*occupied, pose);
  problem.AddResidualBlock(new ceres::AutoDiffCostFunction<TranslationDeltaCost, 2, 3>(
                               new TranslationDeltaCost{sqrt_weight, prior.x(), prior.y()}),
                           nullptr, pose);
  problem.AddResidualBlock(new ceres::AutoDiffCostFunction<RotationDeltaCost, 1, 3>(
                               new RotationDeltaCost{options_.rotation_weight, prior_theta}),
                           nullptr, pose);
  ceres::Solver::Options solver_options;
  solver_options.linear_solver_type = ceres::DENSE_QR;
  solver_options.max_num_iterations = options_.max_iterations;
  solver_options.num_threads = 1;
  solver_options.logging_type = ceres::SILENT;
  solver_options.minimizer_progress_to_stdout = false;
  ceres::Solver::Summary summary;
  ceres::Solve(solver_options, &problem, &summary);
  return geometry::Pose2(pose[0], pose[1], pose[2]);
}

}  // namespace cicerone::slam
