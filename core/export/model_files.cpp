#include "core/export/model_files.h"

#include <filesystem>
#include <fstream>

namespace cicerone::exporting {

std::string textureFileName(const std::string& model_path, const SceneTexture& texture) {
  return std::filesystem::path(model_path).stem().string() + "_" + texture.name + ".png";
}

Status writeTextureFiles(const ExhibitScene& scene, const std::string& model_path) {
  const std::filesystem::path dir = std::filesystem::path(model_path).parent_path();
  for (const auto& texture : scene.textures) {
    if (auto s = writeBytes((dir / textureFileName(model_path, texture)).string(), texture.png); !s)
      return s;
  }
  return Ok{};
}

Status writeBytes(const std::string& path, const std::vector<std::uint8_t>& bytes) {
  std::ofstream out(path, std::ios::binary);
  if (!out) return Error{"cannot write " + path};
  out.write(reinterpret_cast<const char*>(bytes.data()),
            static_cast<std::streamsize>(bytes.size()));
  out.close();
  if (!out) return Error{"cannot write " + path + " (disk full?)"};
  return Ok{};
}

}  // namespace cicerone::exporting
