#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "core/common/result.h"
#include "core/export/exhibit_scene.h"

namespace cicerone::exporting {

/// The scene as glTF 2.0 binary (GLB), y up, textures embedded as PNG, node extras as given.
/// Written by hand: assimp 5.2's glb2 exporter drops node metadata (so no `extras` for the
/// U-nodes' labels) and declares extensions it does not use (KHR_materials_volume,
/// FB_ngon_encoding).
std::vector<std::uint8_t> glbBytes(const ExhibitScene& scene);
Status writeGlb(const ExhibitScene& scene, const std::string& path);

}  // namespace cicerone::exporting
