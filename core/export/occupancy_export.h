#pragma once

#include <string>

#include "core/common/result.h"
#include "core/slam/map_compositor.h"

namespace cicerone::exporting {

/// The occupancy map as an 8-bit grey PNG, as map_server would draw it: black occupied, white
/// free, grey (205) unknown, the top row the largest y.
Status writeOccupancyPng(const slam::CompositeImage& image, const std::string& path);

/// The occupancy map as PGM + YAML for ROS map_server (slam::writePgmYaml): `pgm_path`, and the
/// YAML beside it with the extension .yaml.
Status writeOccupancyPgmYaml(const slam::CompositeImage& image, const std::string& pgm_path);

}  // namespace cicerone::exporting
