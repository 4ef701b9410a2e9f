#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "core/common/result.h"
#include "core/export/exhibit_scene.h"

namespace cicerone::exporting {

/// The file name (no folder) of a texture written beside the model at `model_path`:
/// `<model stem>_<texture name>.png`, so two models in one folder do not share textures.
std::string textureFileName(const std::string& model_path, const SceneTexture& texture);

/// Writes every texture of the scene beside the model, under textureFileName().
Status writeTextureFiles(const ExhibitScene& scene, const std::string& model_path);

/// Writes bytes to a file; errors name the path (text goes through writeTextFile).
Status writeBytes(const std::string& path, const std::vector<std::uint8_t>& bytes);

}  // namespace cicerone::exporting
