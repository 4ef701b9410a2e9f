#pragma once

#include <string>

namespace cicerone::sim {

/// True for the material names sampleMaterial understands (see texture.h).
bool isKnownMaterial(const std::string& material);
/// True for the painting styles samplePainting understands.
bool isKnownPaintingStyle(const std::string& style);

}  // namespace cicerone::sim
