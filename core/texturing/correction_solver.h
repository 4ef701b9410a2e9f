#pragma once
// Internal to core/texturing: the views' pose corrections on a face from linear measurements of
// how their content must move (least squares with priors and outlier rejection).

#include <Eigen/Core>
#include <vector>

namespace cicerone::texturing {

/// One measurement, linear in the corrections x (along, normal, yaw) of views a and b:
/// Jb x_b - Ja x_a = value, each component with standard deviation sigma. a < 0: against the
/// plan (no Ja term): a corner line says where view b's content must go.
struct CorrectionMeasurement {
  int a = -1, b = 0;
  Eigen::Matrix<double, 2, 3> Ja = Eigen::Matrix<double, 2, 3>::Zero(), Jb = Eigen::Matrix<double, 2, 3>::Zero();
  Eigen::Vector2d value = Eigen::Vector2d::Zero();
  double sigma = 1.0;
  /// Only the first component (along the wall) is measured. A corner line says where an image
  /// lies along the wall, not up it.
  bool along_only = false;
  bool inlier = true;
};

/// The corrections minimising sum |(Jb x_b - Ja x_a - value) / sigma|^2 + sum |(x_k - prior_k) / prior_sigma|^2
/// (prior_sigma per component). The priors keep a view with no measurement where it is and
/// fix what the measurements cannot see. Measurements with a residual beyond `reject` (m) are
/// marked outliers and the system solved again, the worst first, until none is left; one that
/// is not finite is an outlier from the start.
std::vector<Eigen::Vector3d> solveCorrections(int views, std::vector<CorrectionMeasurement>& measurements,
                                              const std::vector<Eigen::Vector3d>& prior, const Eigen::Vector3d& prior_sigma,
                                              double reject);

/// The residual of one measurement for corrections x (m).
double correctionResidual(const CorrectionMeasurement& m, const std::vector<Eigen::Vector3d>& x);

}  // namespace cicerone::texturing
