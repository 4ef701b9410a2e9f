#pragma once

// A room with known walls and a laser that sees it: test data for the SLAM tests.
#include <cmath>
#include <limits>
#include <numbers>
#include <vector>

#include "core/sensors/laser_scan.h"

namespace cicerone::slam::synthetic {

struct Wall {
  Eigen::Vector2d a, b;
};

/// An 10 m x 6 m room with an L-shaped inner obstacle and a pillar, so that no pose is ambiguous.
/// The walls are shifted off the 5 cm cell boundaries, as real walls are.
inline std::vector<Wall> roomWalls() {
  std::vector<Wall> walls{{{0, 0}, {10, 0}},   {{10, 0}, {10, 6}},  {{10, 6}, {0, 6}},  {{0, 6}, {0, 0}},
          {{6, 2}, {8, 2}},    {{8, 2}, {8, 3.5}},  {{2, 4}, {2.6, 4}}, {{2.6, 4}, {2.6, 4.6}},
          {{2.6, 4.6}, {2, 4.6}}, {{2, 4.6}, {2, 4}}};
  const Eigen::Vector2d shift(0.0123, 0.0311);
  for (auto& w : walls) w = {w.a + shift, w.b + shift};
  return walls;
}

/// A scan from `pose` (laser = base): by default 180 beams at 1 degree, like a SICK LMS 200.
/// Readings beyond max_range come back as max_range + 1 (a "no return").
inline sensors::LaserScan simulateScan(const std::vector<Wall>& walls, const geometry::Pose2& pose,
                                       float max_range = 80.0f, int beams = 180,
                                       double fov = std::numbers::pi) {
  sensors::LaserScan scan;
  scan.angle_min = float(-fov / 2);
  scan.angle_increment = float(fov / beams);
  scan.range_min = 0.01f;
  scan.range_max = max_range;
  for (int i = 0; i < beams; ++i) {
    const double a = pose.theta() + scan.angle_min + i * double(scan.angle_increment);
    const Eigen::Vector2d o = pose.translation(), d(std::cos(a), std::sin(a));
    double best = std::numeric_limits<double>::infinity();
    for (const auto& w : walls) {
      const Eigen::Vector2d e = w.b - w.a;
      const double den = d.x() * (-e.y()) - d.y() * (-e.x());
      if (std::abs(den) < 1e-12) continue;
      const Eigen::Vector2d r = w.a - o;
      const double t = (r.x() * (-e.y()) - r.y() * (-e.x())) / den;
      const double u = (d.x() * r.y() - d.y() * r.x()) / den;
      if (t > 0 && u >= 0 && u <= 1) best = std::min(best, t);
    }
    scan.ranges.push_back(best < max_range ? float(best) : max_range + 1.0f);
  }
  return scan;
}

}  // namespace cicerone::slam::synthetic
