#include "core/slam/ceres_scan_matcher.h"

#include <ceres/ceres.h>
#include <ceres/cubic_interpolation.h>

#include <algorithm>
#include <cmath>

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
  OccupiedSpaceCost(double scale, const std::vector<Eigen::Vector2f>& points,
                    const ProbabilityGrid& grid, float unknown)
      : scale_(scale),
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
      residual[i] = scale_ * residual[i];
    }
    return true;
  }

 private:
  double scale_;
  const std::vector<Eigen::Vector2f>& points_;
  const ProbabilityGrid& grid_;
  FreeSpaceGrid adapter_;
  ceres::BiCubicInterpolator<FreeSpaceGrid> interpolator_;
};

struct TranslationDeltaCost {
  template <typename T>
  bool operator()(const T* pose, T* residual) const {
    residual[0] = weight * (pose[0] - x);
    residual[1] = weight * (pose[1] - y);
    return true;
  }
  double weight, x, y;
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

geometry::Pose2 CeresScanMatcher::match(const geometry::Pose2& prior,
                                        const geometry::Pose2& initial,
                                        const std::vector<Eigen::Vector2f>& points,
                                        const ProbabilityGrid& grid) const {
  if (points.empty()) return initial;
  // Unwrapped angle near the initial one, so that the prior's rotation residual is continuous.
  double pose[3] = {initial.x(), initial.y(), initial.theta()};
  const double prior_theta = initial.theta() + geometry::angleDiff(prior.theta(), initial.theta());
  ceres::Problem::Options problem_options;
  ceres::Problem problem(problem_options);
  problem.AddResidualBlock(
      new ceres::AutoDiffCostFunction<OccupiedSpaceCost, ceres::DYNAMIC, 3>(
          new OccupiedSpaceCost(options_.occupied_space_weight / std::sqrt(double(points.size())),
                                points, grid,
                                std::max(options_.unknown_probability, grid.lowestProbability())),
          int(points.size())),
      nullptr, pose);
  problem.AddResidualBlock(new ceres::AutoDiffCostFunction<TranslationDeltaCost, 2, 3>(
                               new TranslationDeltaCost{options_.translation_weight, prior.x(),
                                                        prior.y()}),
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
