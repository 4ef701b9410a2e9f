#pragma once

#include <Eigen/Core>
#include <vector>

#include "core/geometry/segment.h"

namespace cicerone::geometry {

/// A simple polygon given by its vertices in order (closed implicitly).
struct Polygon2 {
  std::vector<Eigen::Vector2d> vertices;

  double signedArea() const;
  bool contains(const Eigen::Vector2d& p) const;
  std::vector<Segment2> edges() const;
  Eigen::Vector2d centroid() const;
};

}  // namespace cicerone::geometry
