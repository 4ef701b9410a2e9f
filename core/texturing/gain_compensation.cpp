#include "core/texturing/gain_compensation.h"

#include <Eigen/Dense>

namespace cicerone::texturing {

std::vector<double> solveGains(int images, const std::vector<Overlap>& overlaps, double sigma_noise,
                               double sigma_gain) {
  if (images <= 0) return {};
  const double inv_n = 1.0 / (sigma_noise * sigma_noise), inv_g = 1.0 / (sigma_gain * sigma_gain);
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(images, images);
  Eigen::VectorXd b = Eigen::VectorXd::Zero(images);
  // The normal equations of the error above; each overlap counts for both of its images.
  auto add = [&](int i, int j, double n, double mi, double mj) {
    A(i, i) += n * (mi * mi * inv_n + inv_g);
    A(i, j) -= n * mi * mj * inv_n;
    b(i) += n * inv_g;
  };
  for (const auto& o : overlaps) {
    if (o.texels <= 0.0 || o.i == o.j) continue;
    add(o.i, o.j, o.texels, o.mean_i, o.mean_j);
    add(o.j, o.i, o.texels, o.mean_j, o.mean_i);
  }
  for (int i = 0; i < images; ++i) {
    if (A(i, i) == 0.0) {  // overlaps nothing: keep it as it is
      A(i, i) = 1.0;
      b(i) = 1.0;
    }
  }
  const Eigen::VectorXd g = A.ldlt().solve(b);
  return std::vector<double>(g.data(), g.data() + images);
}

}  // namespace cicerone::texturing
