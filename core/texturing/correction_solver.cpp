#include "core/texturing/correction_solver.h"

#include <Eigen/SparseCholesky>
#include <algorithm>

namespace cicerone::texturing {

double correctionResidual(const CorrectionMeasurement& m, const std::vector<Eigen::Vector3d>& x) {
  Eigen::Vector2d r = m.Jb * x[size_t(m.b)] - m.value;
  if (m.a >= 0) r -= m.Ja * x[size_t(m.a)];
  if (m.along_only) r.y() = 0.0;
  return r.norm();
}

std::vector<Eigen::Vector3d> solveCorrections(int views, std::vector<CorrectionMeasurement>& measurements,
                                              const std::vector<Eigen::Vector3d>& prior, const Eigen::Vector3d& prior_sigma,
                                              double reject) {
  std::vector<Eigen::Vector3d> x(prior);
  if (views == 0) return x;
  const int n = 3 * views;
  const Eigen::Vector3d wp = prior_sigma.cwiseInverse().cwiseAbs2();
  for (auto& m : measurements)  // a view seen edge-on has no finite motion: no measurement
    if (!m.Ja.allFinite() || !m.Jb.allFinite() || !m.value.allFinite() || !(m.sigma > 0.0)) m.inlier = false;
  for (int round = 0; round < 20; ++round) {
    // Normal equations; each view couples only with the views it was measured against, so the
    // system is sparse (a face can have a few hundred views).
    std::vector<Eigen::Triplet<double>> t;
    Eigen::VectorXd rhs = Eigen::VectorXd::Zero(n);
    for (int k = 0; k < views; ++k)
      for (int p = 0; p < 3; ++p) {
        t.emplace_back(3 * k + p, 3 * k + p, wp(p));
        rhs(3 * k + p) += wp(p) * prior[size_t(k)](p);
      }
    for (const auto& m : measurements) {
      if (!m.inlier) continue;
      const double w = 1.0 / (m.sigma * m.sigma);
      const int rows = m.along_only ? 1 : 2;
      // Residual r = [Jb, -Ja] [x_b; x_a] - value.
      Eigen::Matrix<double, 2, 6> A;
      A << m.Jb, -m.Ja;
      const Eigen::Matrix<double, 6, 6> AtA = w * A.topRows(rows).transpose() * A.topRows(rows);
      const Eigen::Matrix<double, 6, 1> Atb = w * A.topRows(rows).transpose() * m.value.head(rows);
      const int base[2] = {3 * m.b, m.a >= 0 ? 3 * m.a : -1};
      for (int bi = 0; bi < 2; ++bi) {
        if (base[bi] < 0) continue;
        rhs.segment<3>(base[bi]) += Atb.segment<3>(3 * bi);
        for (int bj = 0; bj < 2; ++bj) {
          if (base[bj] < 0) continue;
          for (int r = 0; r < 3; ++r)
            for (int c = 0; c < 3; ++c) t.emplace_back(base[bi] + r, base[bj] + c, AtA(3 * bi + r, 3 * bj + c));
        }
      }
    }
    Eigen::SparseMatrix<double> N(n, n);
    N.setFromTriplets(t.begin(), t.end());
    Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> solver(N);
    if (solver.info() != Eigen::Success) return prior;
    const Eigen::VectorXd solution = solver.solve(rhs);
    for (int k = 0; k < views; ++k) x[size_t(k)] = solution.segment<3>(3 * k);
    // An outlier drags its neighbours' residuals up too: reject only the worst ones each round.
    double worst = 0.0;
    for (const auto& m : measurements)
      if (m.inlier) worst = std::max(worst, correctionResidual(m, x));
    if (worst <= reject) break;
    for (auto& m : measurements)
      if (m.inlier && correctionResidual(m, x) > std::max(reject, 0.5 * worst)) m.inlier = false;
  }
  return x;
}

}  // namespace cicerone::texturing
