#pragma once

#include <string>

#include "core/common/result.h"
#include "core/export/exhibit_scene.h"
#include "core/export/session_results.h"

namespace cicerone::exporting {

/// The 3D model formats. Axes: glTF, OBJ, X3D and VRML are y up (the viewers' convention,
/// glTF's rule); the PLY files keep the map's z up (surveying and point-cloud tools).
enum class ModelFormat {
  Glb,            ///< glTF 2.0 binary, textures embedded, U-nodes' labels as node extras
  Obj,            ///< OBJ + MTL + PNG textures beside it (assimp)
  Ply,            ///< the triangle mesh, ASCII PLY (assimp)
  PlyPointCloud,  ///< occupied map cells (or plan points) as a binary PLY point cloud
  X3d,            ///< X3D 3.3 XML, PNG textures beside it
  Vrml,           ///< VRML 97 (.wrl), PNG textures beside it
};

/// "glb", "obj", "ply", "ply-points", "x3d", "wrl".
const char* modelFormatName(ModelFormat format);
/// Parses modelFormatName(); also accepts "gltf" for glb and "vrml" for wrl.
Result<ModelFormat> modelFormatFromName(const std::string& name);
/// The usual file extension with its dot (".glb", ".obj", ".ply", ".x3d", ".wrl").
const char* modelFormatExtension(ModelFormat format);

struct ModelOptions {
  SceneOptions scene;
  double point_spacing = 0.05;  ///< m between plan points, for the point cloud without a map
};

/// Writes the session's 3D model to `path` (and its texture files beside it where the format
/// keeps textures apart). Errors name the path.
Status writeModel(const SessionResults& results, ModelFormat format, const std::string& path,
                  const ModelOptions& options = {});

}  // namespace cicerone::exporting
