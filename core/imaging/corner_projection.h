#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <optional>
#include <vector>

#include "core/imaging/vertical_lines.h"

namespace cicerone::imaging {

/// The pinhole camera's horizontal geometry: enough to place a vertical line.
struct PinholeColumns {
  double fx = 500.0;
  double cx = 319.5;
  int width = 640;
};

/// Where a floor-plan corner (a vertical line through `cornerInMap`, map frame x, y) appears in
/// an image taken with the camera at `T_map_camera` (camera frame x right, y down, z forward):
/// the image column of its point at the camera's height, or nothing when it is behind the
/// camera or outside the image (more than `margin` px beyond either border).
std::optional<double> predictCornerColumn(const Eigen::Isometry3d& T_map_camera,
                                          const PinholeColumns& camera,
                                          const Eigen::Vector2d& cornerInMap, double margin = 0.0);

/// One plan corner seen in one image: where the poses put it, and the detected vertical line
/// nearest that column within the tolerance, if any.
struct CornerSighting {
  int image = 0;
  int corner = 0;
  double predictedColumn = 0.0;
  std::optional<double> lineColumn;  // the vertical line it lands on
};

/// Which image sees which corner (paper §4.2: from the SLAM poses and the camera's field of
/// view), each matched to the image's vertical lines (lines[k] for image k; may be empty).
std::vector<CornerSighting> sightCorners(const std::vector<Eigen::Isometry3d>& T_map_camera,
                                         const PinholeColumns& camera,
                                         const std::vector<Eigen::Vector2d>& corners,
                                         const std::vector<std::vector<VerticalLine>>& lines,
                                         double tolerance = 15.0);

}  // namespace cicerone::imaging
