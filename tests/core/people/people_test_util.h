#pragma once

#include <Eigen/Core>
#include <cmath>
#include <limits>
#include <vector>

#include "core/sensors/laser_scan.h"

namespace cicerone::people::testing {

struct Disc {
  Eigen::Vector2d center;
  double radius;
};

/// A 361-beam, 180° scan (laser frame) of discs in front of a straight wall at x = wall_x.
inline sensors::LaserScan syntheticScan(const std::vector<Disc>& discs, double wall_x = 5.0,
                                        double t = 0.0) {
  sensors::LaserScan s;
  s.timestamp = t;
  s.angle_min = float(-M_PI / 2);
  s.angle_increment = float(M_PI / 360);
  s.range_min = 0.05f;
  s.range_max = 80.0f;
  s.ranges.resize(361);
  for (int i = 0; i < 361; ++i) {
    const double a = s.angle_min + i * double(s.angle_increment);
    const Eigen::Vector2d d(std::cos(a), std::sin(a));
    double r = d.x() > 1e-6 ? wall_x / d.x() : std::numeric_limits<double>::infinity();
    for (const Disc& c : discs) {
      // Ray-circle intersection: |t d - c|² = ρ².
      const double b = d.dot(c.center);
      const double disc = b * b - c.center.squaredNorm() + c.radius * c.radius;
      if (disc < 0) continue;
      const double t0 = b - std::sqrt(disc);
      if (t0 > 0 && t0 < r) r = t0;
    }
    s.ranges[size_t(i)] = std::isfinite(r) ? float(r) : 100.0f;
  }
  return s;
}

}  // namespace cicerone::people::testing
