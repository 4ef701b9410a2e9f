#include "core/export/model_export.h"

#include "core/export/assimp_export.h"
#include "core/export/glb_writer.h"
#include "core/export/point_cloud_ply.h"
#include "core/export/web3d_writers.h"

namespace cicerone::exporting {

const char* modelFormatName(ModelFormat format) {
  switch (format) {
    case ModelFormat::Glb:
      return "glb";
    case ModelFormat::Obj:
      return "obj";
    case ModelFormat::Ply:
      return "ply";
    case ModelFormat::PlyPointCloud:
      return "ply-points";
    case ModelFormat::X3d:
      return "x3d";
    case ModelFormat::Vrml:
      return "wrl";
  }
  return "?";
}

Result<ModelFormat> modelFormatFromName(const std::string& name) {
  for (ModelFormat f : {ModelFormat::Glb, ModelFormat::Obj, ModelFormat::Ply,
                        ModelFormat::PlyPointCloud, ModelFormat::X3d, ModelFormat::Vrml})
    if (name == modelFormatName(f)) return f;
  if (name == "gltf") return ModelFormat::Glb;
  if (name == "vrml") return ModelFormat::Vrml;
  return Error{"unknown 3D model format \"" + name + "\" (glb, obj, ply, ply-points, x3d, wrl)"};
}

const char* modelFormatExtension(ModelFormat format) {
  switch (format) {
    case ModelFormat::Glb:
      return ".glb";
    case ModelFormat::Obj:
      return ".obj";
    case ModelFormat::Ply:
    case ModelFormat::PlyPointCloud:
      return ".ply";
    case ModelFormat::X3d:
      return ".x3d";
    case ModelFormat::Vrml:
      return ".wrl";
  }
  return "";
}

Status writeModel(const SessionResults& results, ModelFormat format, const std::string& path,
                  const ModelOptions& options) {
  if (format == ModelFormat::PlyPointCloud) {
    const auto points = sessionPoints(results, options.point_spacing);
    if (points.empty())
      return Error{"cannot write " + path + ": the session has no map and no walls yet"};
    return writePointCloudPly(points, path);
  }
  const ExhibitScene scene = buildExhibitScene(results, options.scene);
  switch (format) {
    case ModelFormat::Glb:
      return writeGlb(scene, path);
    case ModelFormat::Obj:
      return exportWithAssimp(scene, path,
                              {.format_id = "obj", .up = UpAxis::Y, .texture_files = true});
    case ModelFormat::Ply:
      return exportWithAssimp(scene, path,
                              {.format_id = "ply", .up = UpAxis::Z, .triangles_only = true});
    case ModelFormat::X3d:
      return writeX3d(scene, path);
    case ModelFormat::Vrml:
      return writeVrml(scene, path);
    case ModelFormat::PlyPointCloud:
      break;
  }
  return Error{"cannot write " + path + ": unsupported format"};
}

}  // namespace cicerone::exporting
