#include "core/topology/particle_filter.h"

#include <algorithm>
#include <cmath>

namespace cicerone::topology {

ParticleFilter::ParticleFilter(const ParticleFilterOptions& options, std::uint64_t seed,
                               const geometry::Pose2& start)
    : options_(options), rng_(seed) {
  const int n = std::max(1, options_.particles);
  particles_.reserve(size_t(n));
  for (int m = 0; m < n; ++m) {
    const geometry::Pose2 noise(options_.initial_sigma_xy * gaussian_(rng_),
                                options_.initial_sigma_xy * gaussian_(rng_),
                                options_.initial_sigma_theta * gaussian_(rng_));
    particles_.push_back({start * noise, 1.0 / n});
  }
}

void ParticleFilter::predict(const geometry::Pose2& increment, double distance, double rotation) {
  const MotionNoise& k = options_.motion;
  const double along = k.along_per_metre * distance;
  const double across = k.across_per_metre * distance;
  const double turn = k.rotation_per_metre * distance + k.rotation_per_radian * rotation;
  for (Particle& p : particles_) {
    // Noise in the robot's frame at the end of the increment: a sampled odometry error.
    const geometry::Pose2 noise(along * gaussian_(rng_), across * gaussian_(rng_),
                                turn * gaussian_(rng_));
    p.pose = p.pose * increment * noise;
  }
}

void ParticleFilter::update(const LikelihoodField& map, const std::vector<Eigen::Vector2d>& scan) {
  if (scan.empty()) return;
  std::vector<double> log_w(particles_.size());
  double best = -1e300;
  for (size_t m = 0; m < particles_.size(); ++m) {
    log_w[m] = std::log(particles_[m].weight) +
               options_.likelihood_exponent * map.logLikelihood(particles_[m].pose, scan);
    best = std::max(best, log_w[m]);
  }
  double sum = 0.0;
  for (size_t m = 0; m < particles_.size(); ++m) {
    particles_[m].weight = std::exp(log_w[m] - best);
    sum += particles_[m].weight;
  }
  for (Particle& p : particles_) p.weight /= sum;
  if (effectiveSampleSize() < options_.resample_threshold * double(particles_.size())) resample();
}

double ParticleFilter::effectiveSampleSize() const {
  double sum2 = 0.0;
  for (const Particle& p : particles_) sum2 += p.weight * p.weight;
  return sum2 > 0.0 ? 1.0 / sum2 : 0.0;
}

void ParticleFilter::resample() {
  // Low-variance (systematic) resampling: one random offset, then evenly spaced picks.
  const size_t n = particles_.size();
  std::vector<Particle> next;
  next.reserve(n);
  const double step = 1.0 / double(n);
  double u = std::uniform_real_distribution<double>(0.0, step)(rng_);
  double cumulative = particles_[0].weight;
  size_t i = 0;
  for (size_t m = 0; m < n; ++m) {
    while (u > cumulative && i + 1 < n) cumulative += particles_[++i].weight;
    next.push_back({particles_[i].pose, step});
    u += step;
  }
  particles_ = std::move(next);
}

PoseWithCovariance ParticleFilter::estimate() const {
  double x = 0.0, y = 0.0, c = 0.0, s = 0.0;
  for (const Particle& p : particles_) {
    x += p.weight * p.pose.x();
    y += p.weight * p.pose.y();
    c += p.weight * std::cos(p.pose.theta());
    s += p.weight * std::sin(p.pose.theta());
  }
  PoseWithCovariance e{geometry::Pose2(x, y, std::atan2(s, c)), Eigen::Matrix3d::Zero()};
  for (const Particle& p : particles_) {
    const Eigen::Vector3d d(p.pose.x() - x, p.pose.y() - y,
                            geometry::angleDiff(p.pose.theta(), e.pose.theta()));
    e.covariance += p.weight * d * d.transpose();
  }
  return e;
}

}  // namespace cicerone::topology
