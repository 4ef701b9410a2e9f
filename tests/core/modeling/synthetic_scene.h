#pragma once

#include <Eigen/Core>
#include <random>
#include <vector>

#include "core/geometry/segment.h"
#include "core/modeling/map_scan.h"

namespace cicerone::modeling::fixtures {

/// A plan-view scene for the extraction tests: walls as segments and people's legs as circles,
/// scanned by an ideal 360-degree laser with Gaussian range noise.
struct SyntheticScene {
  std::vector<geometry::Segment2> walls;
  struct Circle {
    Eigen::Vector2d centre;
    double radius;
  };

  /// One scan from `origin` (beams every `step` rad over the full circle) of the walls and of
  /// `legs`; returns beyond max_range are left out.
  MapScan scan(const Eigen::Vector2d& origin, const std::vector<Circle>& legs, std::mt19937& rng,
               double noise = 0.01, double step = 0.0087266, double max_range = 10.0) const;
};

/// A rectangular room [0, w] x [0, h] whose south wall (y = 0) has a gap [gap_from, gap_to].
SyntheticScene roomWithGap(double w, double h, double gap_from, double gap_to);

}  // namespace cicerone::modeling::fixtures
