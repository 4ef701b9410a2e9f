#pragma once

#include <cstddef>
#include <memory>
#include <vector>

// VTK stays in the .cpp (compile time): only forward declarations here.
class vtkRenderer;
class vtkTransform;

namespace cicerone::modeling {
struct FloorPlan;
}
namespace cicerone::sensors {
struct RgbImage;
}

namespace cicerone::widgets {

/// One face of a plan wall with its camera texture. The image follows
/// exporting::WallTexture / texturing::FaceTexture: column 0 at end a, the last at end b, row 0
/// at the top of the wall, as seen from the right-hand side of a -> b (a left face reads
/// mirrored).
struct WallFaceImage {
  int wall_id = 0;
  bool left_face = false;
  std::shared_ptr<const sensors::RgbImage> image;
};

/// The camera textures on the plan's walls in the 3D view: one textured quad per face, 1 cm in
/// front of its wall on its own side and seen from that side only, so that the plain walls stay
/// underneath (and show where a face has no texture).
class TexturedWallsLayer {
 public:
  TexturedWallsLayer(vtkRenderer* renderer, vtkTransform* T_world_map);
  ~TexturedWallsLayer();

  /// Replaces every face; faces of walls the plan no longer has are left out.
  void setFaces(const modeling::FloorPlan& plan, const std::vector<WallFaceImage>& faces);
  void setVisible(bool visible);
  bool isVisible() const;
  std::size_t faceCount() const;

  /// Longest side of a texture on the GPU (px); larger ones are scaled down.
  static constexpr int kMaxTextureSide = 2048;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace cicerone::widgets
