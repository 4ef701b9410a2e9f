#include "core/people/leg_detector.h"

#include <cmath>
#include <limits>
#include <numbers>

namespace cicerone::people {

void LegDetector::detect(const sensors::LaserScan& scan, std::vector<LegCandidate>& out) const {
  out.clear();
  const int n = int(scan.ranges.size());
  if (n < 3 || !(scan.angle_increment != 0.0f)) return;
  const double sin_step = std::sin(std::abs(double(scan.angle_increment)));
  constexpr double kNoReturn = std::numeric_limits<double>::infinity();
  // A beam with no return counts as infinitely far: a leg seen against open space still has
  // a depth jump at its edges.
  auto range = [&](int i) -> double {
    return scan.isValid(size_t(i)) ? double(scan.ranges[size_t(i)]) : kNoReturn;
  };
  auto tau = [&](double s) {
    return std::max(options_.beta * s * sin_step, options_.min_threshold);
  };

  int j = 0;
  while (j < n) {
    const double sj = range(j);
    if (!std::isfinite(sj)) {
      ++j;
      continue;
    }
    // Grow the interval while neighbours lie on one continuous surface (eq. 4).
    int m = j;
    while (m + 1 < n && std::isfinite(range(m + 1)) &&
           std::abs(range(m) - range(m + 1)) <= tau(range(m)))
      ++m;
    const int next = m + 1;
    // Both edges must jump away from the laser (eqs. 3 and 5); at the scan's borders the
    // background is unknown, so the interval is not taken.
    const bool left_edge = j > 0 && range(j - 1) - range(j) > tau(range(j));
    const bool right_edge = m + 1 < n && range(m + 1) - range(m) > tau(range(m));
    if (left_edge && right_edge) {
      const Eigen::Vector2d pj = scan.point(size_t(j)).cast<double>();
      const Eigen::Vector2d pm = scan.point(size_t(m)).cast<double>();
      Eigen::Vector2d mean = Eigen::Vector2d::Zero();
      double mean_range = 0.0;
      for (int i = j; i <= m; ++i) {
        mean += scan.point(size_t(i)).cast<double>();
        mean_range += range(i);
      }
      mean /= double(m - j + 1);
      mean_range /= double(m - j + 1);
      // The end points are beam centres: the object reaches about half a beam spacing beyond
      // each, which matters at range where a leg spans only two or three beams.
      const double spacing = mean_range * sin_step;
      const double chord = (pj - pm).norm();
      const double width = chord + spacing;
      // What the object could measure: with one or two beams (a leg at range) its edges may lie
      // up to a whole beam spacing beyond the end points.
      const double widest = chord + (m - j < 2 ? 2.0 : 1.0) * spacing;
      const bool in_range = mean_range >= options_.min_range && mean_range <= options_.max_range;
      const bool one_leg =
          widest >= options_.min_width - options_.width_tolerance && chord <= options_.max_width;
      const bool both =
          !one_leg && width > options_.max_width && width <= options_.max_both_legs_width;
      if (in_range && (one_leg || both)) {
        LegCandidate c;
        // The visible arc's centroid lies ≈ (π/4)·radius in front of a cylinder's axis.
        const double depth = both ? 0.25 * options_.max_width : std::numbers::pi / 8.0 * width;
        const double norm = mean.norm();
        c.position = norm > 0.0 ? Eigen::Vector2d(mean * ((norm + depth) / norm)) : mean;
        c.width = width;
        c.first_beam = j;
        c.last_beam = m;
        c.both_legs = both;
        out.push_back(c);
      }
    }
    j = next;
  }
}

}  // namespace cicerone::people
