#pragma once

#include <string>

#include "core/common/result.h"
#include "core/export/exhibit_scene.h"

namespace cicerone::exporting {

// VRML 97 and its XML successor X3D share one node model (Transform, Shape, IndexedFaceSet),
// so both are written by hand from the same walk over the scene: assimp cannot write VRML at
// all, and its X3D exporter keeps no node metadata (the U-nodes' labels) and writes textured
// files that do not re-import (see STACK.md). Both are y up, metres; textures are PNG files
// beside the model (textureFileName()), written by the write* functions.

/// The scene as a VRML 97 (.wrl) file: DEF names per wall and node, the U-nodes' labels in
/// WorldInfo, double-sided faces (solid FALSE).
std::string vrmlText(const ExhibitScene& scene, const std::string& model_path);
Status writeVrml(const ExhibitScene& scene, const std::string& path);

/// The scene as X3D 3.3 XML (Interchange profile), node extras as MetadataString nodes.
std::string x3dText(const ExhibitScene& scene, const std::string& model_path);
Status writeX3d(const ExhibitScene& scene, const std::string& path);

}  // namespace cicerone::exporting
