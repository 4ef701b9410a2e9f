#include "synthetic_scene.h"

#include <cmath>
#include <limits>

namespace cicerone::modeling::fixtures {

MapScan SyntheticScene::scan(const Eigen::Vector2d& origin, const std::vector<Circle>& legs,
                             std::mt19937& rng, double noise, double step, double max_range) const {
  MapScan s;
  s.origin = origin;
  s.angle_increment = step;
  std::normal_distribution<double> gauss(0.0, noise);
  const int beams = int(std::round(2 * M_PI / step));
  for (int i = 0; i < beams; ++i) {
    const Eigen::Vector2d dir(std::cos(i * step), std::sin(i * step));
    double best = std::numeric_limits<double>::infinity();
    for (const auto& w : walls)
      if (auto t = geometry::intersectRaySegment(origin, dir, w)) best = std::min(best, *t);
    for (const auto& c : legs)
      if (auto t = geometry::intersectRayCircle(origin, dir, c.centre, c.radius))
        best = std::min(best, *t);
    if (!(best < max_range)) continue;
    s.points.push_back(origin + dir * (best + gauss(rng)));
  }
  return s;
}

SyntheticScene roomWithGap(double w, double h, double gap_from, double gap_to) {
  SyntheticScene scene;
  scene.walls = {{{0, 0}, {gap_from, 0}},
                 {{gap_to, 0}, {w, 0}},
                 {{w, 0}, {w, h}},
                 {{w, h}, {0, h}},
                 {{0, h}, {0, 0}}};
  return scene;
}

}  // namespace cicerone::modeling::fixtures
