#pragma once

#include <string>

#include "core/sensors/camera_frame.h"
#include "core/sim/world.h"

namespace cicerone::sim {

/// The image on one segment of a wall: its base texture with the paintings that hang on it,
/// `pixels_per_metre` wide and high, row 0 at the top of the wall. Used by the simulated camera
/// and by the 3D views, so that both show the same museum. Deterministic. Column 0 is at the
/// segment's start point; the image reads unmirrored from the right-hand side of start -> end
/// (docs/world-format.md). Returns an empty image for a segment index out of range.
sensors::RgbImage renderWallSegmentTexture(const World& world, const Wall& wall, int segment,
                                           double pixels_per_metre);

/// A procedural material ("plaster", "brick", "stone", "wood", "marble", or "#rrggbb"),
/// sampled at (u, v) metres on the surface. Returns packed 0xRRGGBB.
unsigned sampleMaterial(const std::string& material, double u, double v);

}  // namespace cicerone::sim
