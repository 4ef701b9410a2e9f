#include "core/texturing/offset_solver.h"

#include <Eigen/Dense>
#include <algorithm>

namespace cicerone::texturing {

std::vector<Eigen::Vector2d> solveOffsets(int images, std::vector<PairShift>& shifts,
                                          const std::vector<Eigen::Vector2d>& prior, double sigma_prior,
                                          double reject) {
  const int n = images;
  std::vector<Eigen::Vector2d> out(prior);
  if (n == 0) return out;
  for (int round = 0; round < 20; ++round) {
    // Normal equations; x and y share the matrix.
    Eigen::MatrixXd A = Eigen::MatrixXd::Identity(n, n) / (sigma_prior * sigma_prior);
    Eigen::MatrixXd b(n, 2);
    for (int k = 0; k < n; ++k) b.row(k) = prior[size_t(k)].transpose() / (sigma_prior * sigma_prior);
    for (const auto& s : shifts) {
      if (!s.inlier) continue;
      const double w = 1.0 / (s.sigma * s.sigma);
      A(s.a, s.a) += w, A(s.b, s.b) += w, A(s.a, s.b) -= w, A(s.b, s.a) -= w;
      b.row(s.b) += w * s.shift.transpose();
      b.row(s.a) -= w * s.shift.transpose();
    }
    const Eigen::MatrixXd x = A.ldlt().solve(b);
    for (int k = 0; k < n; ++k) out[size_t(k)] = x.row(k).transpose();
    // An outlier drags its neighbours' residuals up too: reject only the worst ones each round.
    double worst = 0.0;
    for (const auto& s : shifts)
      if (s.inlier) worst = std::max(worst, (out[size_t(s.b)] - out[size_t(s.a)] - s.shift).norm());
    if (worst <= reject) break;
    for (auto& s : shifts)
      if (s.inlier && (out[size_t(s.b)] - out[size_t(s.a)] - s.shift).norm() > std::max(reject, 0.5 * worst))
        s.inlier = false;
  }
  return out;
}

}  // namespace cicerone::texturing
