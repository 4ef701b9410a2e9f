#include "core/sim/lidar_simulator.h"

#include <algorithm>
#include <cmath>

namespace cicerone::sim {

LidarSimulator::LidarSimulator(const LidarModel& model, std::uint64_t seed)
    : model_(model), rng_(seed) {
  const int n = model_.beamCount();
  beam_dirs_.reserve(size_t(n));
  for (int i = 0; i < n; ++i) {
    // Same float arithmetic as LaserScan::angle, so a beam lies where a consumer expects it.
    const float a = float(-0.5 * model_.fov) + float(i) * float(model_.angular_step);
    beam_dirs_.emplace_back(std::cos(double(a)), std::sin(double(a)));
  }
}

sensors::LaserScan LidarSimulator::scan(const StaticScene& scene, const geometry::Pose2& T_map_base,
                                        const std::vector<Circle>& legs, double timestamp,
                                        const geometry::Pose2& odometry_pose) {
  sensors::LaserScan s;
  s.timestamp = timestamp;
  s.angle_min = float(-0.5 * model_.fov);
  s.angle_increment = float(model_.angular_step);
  s.range_min = float(model_.min_range);
  s.range_max = float(model_.max_range);
  s.T_base_laser = model_.T_base_laser;
  s.has_odometry_pose = true;
  s.odometry_pose = odometry_pose;
  s.ranges.resize(beam_dirs_.size());

  const geometry::Pose2 T_map_laser = T_map_base * model_.T_base_laser;
  const Eigen::Vector2d o = T_map_laser.translation();
  const double c = std::cos(T_map_laser.theta()), sn = std::sin(T_map_laser.theta());
  const double max_range = model_.max_range;

  for (size_t i = 0; i < beam_dirs_.size(); ++i) {
    const Eigen::Vector2d& b = beam_dirs_[i];
    const Eigen::Vector2d d(c * b.x() - sn * b.y(), sn * b.x() + c * b.y());
    const RayHit h = scene.castRay(o, d, max_range, model_.mount_height);
    bool hit = h.kind != RayHit::Kind::None;
    double t = hit ? h.t : max_range;
    for (const Circle& leg : legs) {
      const Eigen::Vector2d m = o - leg.center;
      const double bb = m.dot(d);
      if (bb > 0.0) continue;  // behind the laser
      const double disc = bb * bb - (m.squaredNorm() - leg.radius * leg.radius);
      if (disc < 0.0) continue;
      const double tl = -bb - std::sqrt(disc);
      if (tl >= 0.0 && tl < t) {
        t = tl;
        hit = true;
      }
    }
    // Draw both numbers for every beam, so the noise sequence does not depend on what is seen.
    const double noise = rng_.gaussian() * model_.range_noise_sigma;
    const bool dropout = rng_.uniform() < model_.dropout_probability;
    double r = max_range;
    if (hit && !dropout) r = std::clamp(t + noise, 0.0, max_range);
    s.ranges[i] = float(r);
  }
  return s;
}

}  // namespace cicerone::sim
