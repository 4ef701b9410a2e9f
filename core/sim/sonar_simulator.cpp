#include "core/sim/sonar_simulator.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace cicerone::sim {

std::vector<geometry::Pose2> SonarModel::pioneerRing() {
  constexpr double kDeg = std::numbers::pi / 180.0;
  // x, y (mm) and heading (deg) of each transducer in the base frame.
  constexpr double kRing[16][3] = {
      {69, 136, 90},     {114, 119, 50},    {148, 78, 30},     {166, 27, 10},
      {166, -27, -10},   {148, -78, -30},   {114, -119, -50},  {69, -136, -90},
      {-157, -136, -90}, {-203, -119, -130}, {-237, -78, -150}, {-255, -27, -170},
      {-255, 27, 170},   {-237, 78, 150},   {-203, 119, 130},  {-157, 136, 90}};
  std::vector<geometry::Pose2> ring;
  for (const auto& s : kRing) ring.emplace_back(s[0] / 1000.0, s[1] / 1000.0, s[2] * kDeg);
  return ring;
}

SonarSimulator::SonarSimulator(const SonarModel& model, std::uint64_t seed)
    : model_(model), rng_(seed) {}

sensors::SonarRing SonarSimulator::ring(const StaticScene& scene, const geometry::Pose2& T_map_base,
                                        const std::vector<Circle>& legs, double timestamp) {
  sensors::SonarRing out;
  out.timestamp = timestamp;
  out.T_base_sonar = model_.T_base_sonar;
  out.max_range = float(model_.max_range);
  const int rays = std::max(1, model_.rays);
  for (const geometry::Pose2& T_base_sonar : model_.T_base_sonar) {
    const geometry::Pose2 T_map_sonar = T_map_base * T_base_sonar;
    const Eigen::Vector2d o = T_map_sonar.translation();
    double nearest = std::numeric_limits<double>::infinity();
    for (int k = 0; k < rays; ++k) {
      const double a = T_map_sonar.theta() +
                       (rays == 1 ? 0.0 : model_.half_beam * (2.0 * k / (rays - 1) - 1.0));
      const Eigen::Vector2d d(std::cos(a), std::sin(a));
      const RayHit h = scene.castRay(o, d, model_.max_range, model_.mount_height);
      if (h.kind != RayHit::Kind::None) nearest = std::min(nearest, h.t);
      for (const Circle& leg : legs) {
        const Eigen::Vector2d m = o - leg.center;
        const double b = m.dot(d);
        const double disc = b * b - (m.squaredNorm() - leg.radius * leg.radius);
        if (b > 0.0 || disc < 0.0) continue;
        const double t = -b - std::sqrt(disc);
        if (t >= 0.0) nearest = std::min(nearest, t);
      }
    }
    // One draw per transducer whatever it hears, so the noise does not depend on the scene.
    const double noise = rng_.gaussian() * model_.range_noise_sigma;
    const double r = nearest < model_.max_range ? std::max(0.0, nearest + noise)
                                                : std::numeric_limits<double>::infinity();
    out.ranges.push_back(float(r));
  }
  return out;
}

}  // namespace cicerone::sim
