#pragma once

#include <Eigen/Core>
#include <vector>

namespace cicerone::imaging {

/// Putative correspondences between two images: from[k] in the first image matches to[k] in the
/// second, pixel coordinates (origin at the top-left pixel's centre, x right, y down).
struct PointMatches {
  std::vector<Eigen::Vector2d> from;
  std::vector<Eigen::Vector2d> to;
  int featuresFrom = 0;  // how many keypoints/corners each image gave, for the report
  int featuresTo = 0;

  std::size_t size() const { return from.size(); }
};

}  // namespace cicerone::imaging
