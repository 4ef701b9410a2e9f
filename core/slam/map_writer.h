#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <vector>

#include "core/common/result.h"
#include "core/slam/map_compositor.h"
#include "core/slam/probability_grid.h"

namespace cicerone::slam {

/// An occupancy map as ROS map_server reads it: 0 = occupied (black), 254 = free, 205 = unknown,
/// the first row the top (largest y).
struct RosMapImage {
  int width = 0;
  int height = 0;
  double resolution = 0.05;                          ///< m per pixel
  Eigen::Vector2d origin = Eigen::Vector2d::Zero();  ///< map position of the lower-left pixel
  std::vector<std::uint8_t> pixels;                  ///< width * height, rows top first
};

/// The known cells of a grid (one unknown pixel if none is known).
RosMapImage rosMapImage(const ProbabilityGrid& grid);
/// A composite of submaps, rows flipped and its unknown pixels made 205.
RosMapImage rosMapImage(const CompositeImage& image);

/// Writes the PGM (binary P5) to `pgm_path` and its map_server YAML beside it (same name,
/// extension .yaml); `origin` in the YAML is the map position of the lower-left pixel.
Status writePgmYaml(const RosMapImage& map, const std::string& pgm_path);
/// The YAML sibling of a PGM path: map.pgm -> map.yaml.
std::string yamlPathFor(const std::string& pgm_path);

/// Writes PREFIX.pgm and PREFIX.yaml.
Status writeMapPgmYaml(const ProbabilityGrid& grid, const std::string& prefix);

}  // namespace cicerone::slam
