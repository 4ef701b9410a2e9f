#include "core/imaging/homography_fit.h"

#include <Eigen/Dense>
#include <cmath>
#include <opencv2/calib3d.hpp>

namespace cicerone::imaging {
namespace {

// Hartley normalisation: centroid to the origin, mean distance sqrt(2). Keeps the DLT's normal
// equations well conditioned whatever the image size.
Eigen::Matrix3d normalisingTransform(const std::vector<Eigen::Vector2d>& points) {
  Eigen::Vector2d centroid = Eigen::Vector2d::Zero();
  for (const auto& p : points) centroid += p;
  centroid /= double(points.size());
  double meanDistance = 0.0;
  for (const auto& p : points) meanDistance += (p - centroid).norm();
  meanDistance /= double(points.size());
  const double s = meanDistance > 1e-12 ? std::sqrt(2.0) / meanDistance : 1.0;
  Eigen::Matrix3d T;
  T << s, 0, -s * centroid.x(), 0, s, -s * centroid.y(), 0, 0, 1;
  return T;
}

Eigen::Vector2d transformPoint(const Eigen::Matrix3d& T, const Eigen::Vector2d& p) {
  return applyHomography(T, p);
}

bool finite(const Eigen::Matrix3d& H) { return H.allFinite(); }

double rmsOver(const Eigen::Matrix3d& H, const std::vector<Eigen::Vector2d>& from,
               const std::vector<Eigen::Vector2d>& to) {
  if (from.empty()) return 0.0;
  double sum = 0.0;
  for (std::size_t k = 0; k < from.size(); ++k)
    sum += (applyHomography(H, from[k]) - to[k]).squaredNorm();
  return std::sqrt(sum / double(from.size()));
}

}  // namespace

Eigen::Vector2d applyHomography(const Eigen::Matrix3d& H, const Eigen::Vector2d& x) {
  const Eigen::Vector3d y = H * x.homogeneous();
  return y.hnormalized();
}

Eigen::Matrix3d homographyDlt(const std::vector<Eigen::Vector2d>& from,
                              const std::vector<Eigen::Vector2d>& to) {
  const Eigen::Matrix3d T1 = normalisingTransform(from);
  const Eigen::Matrix3d T2 = normalisingTransform(to);
  // Accumulate A^T A (9x9) directly: the null vector of A is its smallest eigenvector.
  Eigen::Matrix<double, 9, 9> AtA = Eigen::Matrix<double, 9, 9>::Zero();
  for (std::size_t k = 0; k < from.size(); ++k) {
    const Eigen::Vector2d p = transformPoint(T1, from[k]);
    const Eigen::Vector2d q = transformPoint(T2, to[k]);
    Eigen::Matrix<double, 9, 1> r1, r2;
    r1 << -p.x(), -p.y(), -1, 0, 0, 0, q.x() * p.x(), q.x() * p.y(), q.x();
    r2 << 0, 0, 0, -p.x(), -p.y(), -1, q.y() * p.x(), q.y() * p.y(), q.y();
    AtA += r1 * r1.transpose() + r2 * r2.transpose();
  }
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix<double, 9, 9>> solver(AtA);
  const Eigen::Matrix<double, 9, 1> h = solver.eigenvectors().col(0);
  Eigen::Matrix3d Hn;
  Hn << h(0), h(1), h(2), h(3), h(4), h(5), h(6), h(7), h(8);
  Eigen::Matrix3d H = T2.inverse() * Hn * T1;
  if (std::abs(H(2, 2)) > 1e-15) H /= H(2, 2);
  return H;
}

Eigen::Matrix3d refineHomography(const Eigen::Matrix3d& H0,
                                 const std::vector<Eigen::Vector2d>& from,
                                 const std::vector<Eigen::Vector2d>& to) {
  if (from.size() < 4) return H0;
  // Work in normalised coordinates (isotropic scalings, so the minimised error is the pixel
  // error up to one constant factor) with 8 parameters, h33 fixed to 1.
  const Eigen::Matrix3d T1 = normalisingTransform(from);
  const Eigen::Matrix3d T2 = normalisingTransform(to);
  Eigen::Matrix3d Hn = T2 * H0 * T1.inverse();
  if (std::abs(Hn(2, 2)) < 1e-12) return H0;
  Hn /= Hn(2, 2);
  std::vector<Eigen::Vector2d> p(from.size()), q(to.size());
  for (std::size_t k = 0; k < from.size(); ++k) {
    p[k] = transformPoint(T1, from[k]);
    q[k] = transformPoint(T2, to[k]);
  }
  auto cost = [&](const Eigen::Matrix3d& M) {
    double c = 0.0;
    for (std::size_t k = 0; k < p.size(); ++k) c += (applyHomography(M, p[k]) - q[k]).squaredNorm();
    return c;
  };
  double lambda = 1e-3;
  double current = cost(Hn);
  for (int iteration = 0; iteration < 50; ++iteration) {
    Eigen::Matrix<double, 8, 8> JtJ = Eigen::Matrix<double, 8, 8>::Zero();
    Eigen::Matrix<double, 8, 1> Jtr = Eigen::Matrix<double, 8, 1>::Zero();
    for (std::size_t k = 0; k < p.size(); ++k) {
      const double x = p[k].x(), y = p[k].y();
      const double w = Hn(2, 0) * x + Hn(2, 1) * y + 1.0;
      if (std::abs(w) < 1e-12) continue;
      const double u = (Hn(0, 0) * x + Hn(0, 1) * y + Hn(0, 2)) / w;
      const double v = (Hn(1, 0) * x + Hn(1, 1) * y + Hn(1, 2)) / w;
      Eigen::Matrix<double, 8, 1> ju, jv;
      ju << x / w, y / w, 1 / w, 0, 0, 0, -x * u / w, -y * u / w;
      jv << 0, 0, 0, x / w, y / w, 1 / w, -x * v / w, -y * v / w;
      JtJ += ju * ju.transpose() + jv * jv.transpose();
      Jtr += ju * (u - q[k].x()) + jv * (v - q[k].y());
    }
    Eigen::Matrix<double, 8, 8> A = JtJ;
    A.diagonal() *= 1.0 + lambda;
    const Eigen::Matrix<double, 8, 1> delta = A.ldlt().solve(-Jtr);
    if (!delta.allFinite()) break;
    Eigen::Matrix3d candidate = Hn;
    for (int i = 0; i < 8; ++i) candidate(i / 3, i % 3) += delta(i);
    const double next = cost(candidate);
    if (next < current) {
      const bool converged = current - next < 1e-12 * (1.0 + current);
      Hn = candidate;
      current = next;
      lambda = std::max(lambda / 10.0, 1e-12);
      if (converged || delta.norm() < 1e-12) break;
    } else {
      lambda *= 10.0;
      if (lambda > 1e8) break;
    }
  }
  Eigen::Matrix3d H = T2.inverse() * Hn * T1;
  if (std::abs(H(2, 2)) > 1e-15) H /= H(2, 2);
  return finite(H) ? H : H0;
}

HomographyFit fitHomography(const PointMatches& matches, const HomographyFitOptions& options) {
  HomographyFit fit;
  fit.inlier.assign(matches.size(), false);
  if (matches.size() < 4) return fit;
  std::vector<cv::Point2f> src, dst;
  src.reserve(matches.size());
  dst.reserve(matches.size());
  for (std::size_t k = 0; k < matches.size(); ++k) {
    src.emplace_back(float(matches.from[k].x()), float(matches.from[k].y()));
    dst.emplace_back(float(matches.to[k].x()), float(matches.to[k].y()));
  }
  // RANSAC only chooses the inliers here; the estimate itself is ours (DLT + LM below).
  std::vector<unsigned char> mask;
  cv::Mat ransacH;
  try {
    ransacH = cv::findHomography(src, dst, cv::RANSAC, options.ransacThreshold, mask,
                                 options.ransacIterations, options.ransacConfidence);
  } catch (const cv::Exception&) {
    return fit;
  }
  if (ransacH.empty() || mask.size() != matches.size()) return fit;

  Eigen::Matrix3d H = Eigen::Matrix3d::Identity();
  std::vector<bool> inlier(matches.size());
  for (std::size_t k = 0; k < matches.size(); ++k) inlier[k] = mask[k] != 0;
  // Twice: fit on the current inliers, then re-select them with the refined model.
  for (int round = 0; round < 2; ++round) {
    std::vector<Eigen::Vector2d> from, to;
    for (std::size_t k = 0; k < matches.size(); ++k) {
      if (!inlier[k]) continue;
      from.push_back(matches.from[k]);
      to.push_back(matches.to[k]);
    }
    if (from.size() < 5) return fit;  // the paper's "more than 4 points"
    H = refineHomography(homographyDlt(from, to), from, to);
    if (!finite(H)) return fit;
    for (std::size_t k = 0; k < matches.size(); ++k) {
      inlier[k] =
          (applyHomography(H, matches.from[k]) - matches.to[k]).norm() <= options.ransacThreshold;
    }
  }
  std::vector<Eigen::Vector2d> from, to;
  for (std::size_t k = 0; k < matches.size(); ++k) {
    if (!inlier[k]) continue;
    from.push_back(matches.from[k]);
    to.push_back(matches.to[k]);
  }
  if (from.size() < 5) return fit;
  fit.valid = true;
  fit.H = H;
  fit.inlier = inlier;
  fit.inliers = int(from.size());
  fit.rmsError = rmsOver(H, from, to);
  return fit;
}

}  // namespace cicerone::imaging
