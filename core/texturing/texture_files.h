#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "core/common/result.h"
#include "core/modeling/floor_plan.h"
#include "core/texturing/coverage.h"
#include "core/texturing/face_texture.h"

namespace cicerone::texturing {

/// A face's picture as a PNG in memory, scaled down (area averaging) so that its longest side
/// is at most `max_size` (WebGL's safe 4096 by default) for the 3D exports.
struct EncodedTexture {
  std::vector<std::uint8_t> png;
  int width = 0;
  int height = 0;
};
Result<EncodedTexture> encodePng(const FaceTexture& face, int max_size = 4096);

/// The face that shows each wall best (the most textured area), by wall id: the 3D exports lay
/// one picture over each wall's quad.
std::map<int, const FaceTexture*> bestFacePerWall(const std::vector<FaceTexture>& faces);

/// The file stem of a face: "wall_<id>_<left|right>".
std::string faceFileStem(const FaceTexture& face);

/// Writes into `dir` (created if missing): one PNG per face at full resolution
/// (wall_<id>_<side>.png), coverage.png (coverageImage), and textures.json: per face the
/// method, quality, coverage, areas, images and gains used, and the untextured regions.
Status writeTextureSet(const std::string& dir, const std::vector<FaceTexture>& faces,
                       const modeling::FloorPlan& plan, const CoverageQuery& query = {});

}  // namespace cicerone::texturing
