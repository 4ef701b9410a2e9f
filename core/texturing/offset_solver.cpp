#include "core/texturing/offset_solver.h"

#include <Eigen/Dense>
#include <algorithm>

namespace cicerone::texturing {

std::vector<Eigen::Vector2d> solveOffsets(int images, std::vector<PairShift>& shifts,
                                          const std::vector<Eigen::Vector2d>& prior, double sigma_prior,
                                          double reject, int fixed) {
  const int n = images;
  std::vector<Eigen::Vector2d> out(prior);
  if (n == 0) return out;
  auto residual = [&](const PairShift& s) {
    Eigen::Vector2d r = out[size_t(s.b)] - out[size_t(s.a)] - s.shift;
    if (s.along_only) r.y() = 0.0;
    return r.norm();
  };
  for (int round = 0; round < 20; ++round) {
    // Normal equations, one system per axis (an along-only measurement weighs on x alone).
    const double wp = 1.0 / (sigma_prior * sigma_prior);
    Eigen::MatrixXd Ax = Eigen::MatrixXd::Identity(n, n) * wp, Ay = Ax;
    Eigen::VectorXd bx(n), by(n);
    for (int k = 0; k < n; ++k) bx(k) = prior[size_t(k)].x() * wp, by(k) = prior[size_t(k)].y() * wp;
    if (fixed >= 0 && fixed < n) {
      Ax(fixed, fixed) = Ay(fixed, fixed) = 1e12;
      bx(fixed) = prior[size_t(fixed)].x() * 1e12, by(fixed) = prior[size_t(fixed)].y() * 1e12;
    }
    auto add = [](Eigen::MatrixXd& A, Eigen::VectorXd& b, int i, int j, double w, double shift) {
      A(i, i) += w, A(j, j) += w, A(i, j) -= w, A(j, i) -= w;
      b(j) += w * shift;
      b(i) -= w * shift;
    };
    for (const auto& s : shifts) {
      if (!s.inlier) continue;
      const double w = 1.0 / (s.sigma * s.sigma);
      add(Ax, bx, s.a, s.b, w, s.shift.x());
      if (!s.along_only) add(Ay, by, s.a, s.b, w, s.shift.y());
    }
    const Eigen::VectorXd x = Ax.ldlt().solve(bx), y = Ay.ldlt().solve(by);
    for (int k = 0; k < n; ++k) out[size_t(k)] = Eigen::Vector2d(x(k), y(k));
    // An outlier drags its neighbours' residuals up too: reject only the worst ones each round.
    double worst = 0.0;
    for (const auto& s : shifts)
      if (s.inlier) worst = std::max(worst, residual(s));
    if (worst <= reject) break;
    for (auto& s : shifts)
      if (s.inlier && residual(s) > std::max(reject, 0.5 * worst)) s.inlier = false;
  }
  return out;
}

}  // namespace cicerone::texturing
