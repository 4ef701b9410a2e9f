#include "core/topology/local_map_matcher.h"

#include <cmath>
#include <numbers>

namespace cicerone::topology {

PoseWithCovariance matchLocalMaps(const LikelihoodField& reference,
                                  const std::vector<Eigen::Vector2d>& points,
                                  const MapMatchOptions& o) {
  // The coarse search scores half as many points as the fine one: it only has to find the peak.
  std::vector<Eigen::Vector2d> sample, coarse;
  for (size_t k = 0; k < points.size(); k += size_t(std::max(1, o.stride)))
    sample.push_back(points[k]);
  for (size_t k = 0; k < sample.size(); k += 2) coarse.push_back(sample[k]);
  // Coarse: the whole window.
  geometry::Pose2 best;
  double best_score = -1e300;
  const int n_xy = int(std::round(o.reach / o.coarse_step));
  const int n_turn = int(std::ceil(2.0 * std::numbers::pi / o.coarse_turn));
  for (int t = 0; t < n_turn; ++t) {
    for (int iy = -n_xy; iy <= n_xy; ++iy) {
      for (int ix = -n_xy; ix <= n_xy; ++ix) {
        const geometry::Pose2 pose(ix * o.coarse_step, iy * o.coarse_step, t * o.coarse_turn);
        const double score = reference.logLikelihood(pose, coarse);
        if (score > best_score) {
          best_score = score;
          best = pose;
        }
      }
    }
  }
  // Fine: around the best coarse pose, every pose weighted by its (tempered) likelihood.
  struct Scored {
    geometry::Pose2 pose;
    double log_weight;
  };
  std::vector<Scored> fine;
  const int m_xy = int(std::round(o.coarse_step / o.fine_step));
  const int m_turn = int(std::round(1.5 * o.coarse_turn / o.fine_turn));
  double top = -1e300;
  for (int t = -m_turn; t <= m_turn; ++t) {
    for (int iy = -m_xy; iy <= m_xy; ++iy) {
      for (int ix = -m_xy; ix <= m_xy; ++ix) {
        const geometry::Pose2 pose(best.x() + ix * o.fine_step, best.y() + iy * o.fine_step,
                                   best.theta() + t * o.fine_turn);
        const double lw = o.likelihood_exponent * reference.logLikelihood(pose, sample);
        fine.push_back({pose, lw});
        top = std::max(top, lw);
      }
    }
  }
  double sum = 0.0, x = 0.0, y = 0.0, dtheta = 0.0;
  for (const Scored& s : fine) {
    const double w = std::exp(s.log_weight - top);
    sum += w;
    x += w * s.pose.x();
    y += w * s.pose.y();
    dtheta += w * geometry::angleDiff(s.pose.theta(), best.theta());
  }
  PoseWithCovariance result{geometry::Pose2(x / sum, y / sum, best.theta() + dtheta / sum),
                            Eigen::Matrix3d::Zero()};
  for (const Scored& s : fine) {
    const double w = std::exp(s.log_weight - top) / sum;
    const Eigen::Vector3d d(s.pose.x() - result.pose.x(), s.pose.y() - result.pose.y(),
                            geometry::angleDiff(s.pose.theta(), result.pose.theta()));
    result.covariance += w * d * d.transpose();
  }
  return result;
}

}  // namespace cicerone::topology
