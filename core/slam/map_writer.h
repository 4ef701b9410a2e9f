#pragma once

#include <string>

#include "core/common/result.h"
#include "core/slam/probability_grid.h"

namespace cicerone::slam {

/// Writes PREFIX.pgm and PREFIX.yaml in the ROS map_server convention: 0 = occupied (black),
/// 254 = free, 205 = unknown; the first image row is the top (largest y); `origin` in the YAML
/// is the map position of the lower-left pixel.
Status writeMapPgmYaml(const ProbabilityGrid& grid, const std::string& prefix);

}  // namespace cicerone::slam
