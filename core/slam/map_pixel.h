#pragma once

#include <cstdint>

namespace cicerone::slam {

/// ROS map_server's value for unknown cells in an 8-bit map image.
inline constexpr std::uint8_t kRosUnknownPixel = 205;

/// map_server's default thresholds, as the map YAML states them.
inline constexpr double kRosOccupiedThreshold = 0.65;
inline constexpr double kRosFreeThreshold = 0.196;

/// The map_server value of a cell with occupancy probability p, used by the views and the map
/// files alike so that screen and files agree: 0 (occupied) above the occupied threshold, 254
/// (free) below the free one, a grey in between, which never reaches 205 (unknown).
inline std::uint8_t occupancyPixel(float p) {
  return p > float(kRosOccupiedThreshold) ? 0
         : p < float(kRosFreeThreshold)   ? 254
                                          : std::uint8_t(254.0f * (1.0f - p));
}

}  // namespace cicerone::slam
