#pragma once

#include "core/export/exhibit_scene.h"
#include "core/slam/map_compositor.h"

namespace cicerone::exporting {

/// The occupancy map as a floor picture: an 8-bit grey PNG, first row the map's largest y (as
/// the map is seen from above), occupied black, free white, unknown mid grey; scaled down
/// (area average) when its longest side exceeds `max_size`.
SceneTexture occupancyTexture(const slam::CompositeImage& map, int max_size);

/// Cells at most this grey count as occupied (0 is certain, 254 certainly free).
inline constexpr std::uint8_t kOccupiedBelow = 64;

}  // namespace cicerone::exporting
