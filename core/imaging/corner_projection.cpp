#include "core/imaging/corner_projection.h"

#include <cmath>

namespace cicerone::imaging {

std::optional<double> predictCornerColumn(const Eigen::Isometry3d& T_map_camera,
                                          const PinholeColumns& camera,
                                          const Eigen::Vector2d& cornerInMap, double margin) {
  const double height = T_map_camera.translation().z();
  const Eigen::Vector3d p =
      T_map_camera.inverse() * Eigen::Vector3d(cornerInMap.x(), cornerInMap.y(), height);
  if (p.z() <= 1e-6) return std::nullopt;  // behind the camera
  const double u = camera.cx + camera.fx * p.x() / p.z();
  if (u < -0.5 - margin || u > camera.width - 0.5 + margin) return std::nullopt;
  return u;
}

std::vector<CornerSighting> sightCorners(const std::vector<Eigen::Isometry3d>& T_map_camera,
                                         const PinholeColumns& camera,
                                         const std::vector<Eigen::Vector2d>& corners,
                                         const std::vector<std::vector<VerticalLine>>& lines,
                                         double tolerance) {
  std::vector<CornerSighting> sightings;
  for (std::size_t k = 0; k < T_map_camera.size(); ++k)
    for (std::size_t c = 0; c < corners.size(); ++c) {
      const auto u = predictCornerColumn(T_map_camera[k], camera, corners[c]);
      if (!u) continue;
      CornerSighting s{int(k), int(c), *u, std::nullopt};
      if (k < lines.size())
        for (const VerticalLine& l : lines[k])
          if (std::abs(l.x - *u) <= tolerance &&
              (!s.lineColumn || std::abs(l.x - *u) < std::abs(*s.lineColumn - *u)))
            s.lineColumn = l.x;
      sightings.push_back(s);
    }
  return sightings;
}

}  // namespace cicerone::imaging
