#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <random>
#include <vector>

#include "core/geometry/pose2.h"
#include "core/topology/likelihood_field.h"
#include "core/topology/pose_with_covariance.h"

namespace cicerone::topology {

/// How uncertain one odometry increment is: standard deviations that grow with the distance
/// and the rotation the wheels measured. Wide enough to cover a biased odometer (a wheel-scale
/// error of 0.5 % turns the heading by about 2° per metre on a 0.33 m wheel base).
struct MotionNoise {
  double along_per_metre = 0.05;      ///< m of error along the motion per m travelled
  double across_per_metre = 0.03;     ///< m sideways per m travelled
  double rotation_per_metre = 0.06;   ///< rad per m travelled
  double rotation_per_radian = 0.06;  ///< rad per rad turned
};

struct ParticleFilterOptions {
  int particles = 400;
  double initial_sigma_xy = 0.01;      ///< m: the filter starts at its node, known exactly
  double initial_sigma_theta = 0.005;  ///< rad
  MotionNoise motion;
  /// Exponent on each scan's likelihood: neighbouring beams are not independent, so the full
  /// product is far too sure of itself and would collapse the cloud onto one particle.
  double likelihood_exponent = 0.1;
  /// Resample when the effective sample size falls below this fraction of the particles.
  double resample_threshold = 0.5;
};

/// The particle filter of Algorithm 1 (Thrun et al.): a cloud of poses of the robot's base in
/// a node's frame, moved by odometry increments and weighted by scans against the node's local
/// map. Deterministic for a given seed.
class ParticleFilter {
 public:
  struct Particle {
    geometry::Pose2 pose;
    double weight = 1.0;
  };

  ParticleFilter(const ParticleFilterOptions& options, std::uint64_t seed,
                 const geometry::Pose2& start = {});

  /// Motion update with an odometry increment (in the robot's frame at the previous step);
  /// `distance` and `rotation` are how much the wheels moved, for the noise.
  void predict(const geometry::Pose2& increment, double distance, double rotation);
  /// Measurement update with a scan (points in the base frame) against a local map, then
  /// resampling if the weights have degenerated.
  void update(const LikelihoodField& map, const std::vector<Eigen::Vector2d>& scan);

  /// The weighted mean pose (circular mean of the heading) and the cloud's covariance.
  PoseWithCovariance estimate() const;
  const std::vector<Particle>& particles() const { return particles_; }
  double effectiveSampleSize() const;

 private:
  void resample();

  ParticleFilterOptions options_;
  std::mt19937_64 rng_;
  std::normal_distribution<double> gaussian_{0.0, 1.0};
  std::vector<Particle> particles_;  ///< weights sum to 1
};

}  // namespace cicerone::topology
