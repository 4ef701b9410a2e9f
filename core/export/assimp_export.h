#pragma once

#include <string>

#include "core/common/result.h"
#include "core/export/exhibit_scene.h"
#include "core/export/model_axes.h"

namespace cicerone::exporting {

struct AssimpExportOptions {
  std::string format_id;  ///< assimp's exporter id: "obj", "ply", "plyb", ...
  UpAxis up = UpAxis::Y;
  bool triangles_only = false;  ///< leave out lines and points (PLY meshes have faces only)
  /// Write each texture as PNG beside the model (`<stem>_<texture>.png`) and refer to it by
  /// that name; formats that cannot hold textures leave this off.
  bool texture_files = false;
};

/// Exports the scene with assimp. Every node's mesh becomes a mesh of its own, named after the
/// node and moved to the node's place (exporters such as PLY ignore the node tree).
Status exportWithAssimp(const ExhibitScene& scene, const std::string& path,
                        const AssimpExportOptions& options);

}  // namespace cicerone::exporting
