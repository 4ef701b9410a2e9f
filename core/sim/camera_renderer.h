#pragma once

#include <map>
#include <memory>
#include <string>
#include <vector>

#include "core/geometry/pose3.h"
#include "core/sensors/camera_frame.h"
#include "core/sim/simulator.h"
#include "core/sim/static_scene.h"

namespace cicerone::sim {

/// The side camera, rendered like a 2.5D ray caster: one horizontal ray per image column finds
/// the wall behind it and the solids in front, then each row gets the height at which its pixel
/// ray meets them (exact pinhole perspective for vertical surfaces). Walls use the same textures
/// as the 3D views (renderWallSegmentTexture), cached per segment.
class CameraRenderer {
 public:
  CameraRenderer(const World& world, const StaticScene& scene, const CameraModel& model);
  ~CameraRenderer();

  /// `extra`: moving solids (people), materials as "#rrggbb".
  std::shared_ptr<const sensors::RgbImage> render(const geometry::Pose2& T_map_base,
                                                  const std::vector<Solid>& extra);
  /// Camera in the base frame: optical axes x right, y down, z forward.
  geometry::Pose3 baseToCamera() const;

  static constexpr double kTexturePixelsPerMetre = 100.0;

 private:
  struct Prism;  // a solid prepared for rendering
  struct Span;   // one prism crossed by one column's ray
  const sensors::RgbImage& wallTexture(int wall_segment);
  const sensors::RgbImage& materialTile(const std::string& material);
  Prism prepare(const Solid& solid);
  /// Rows [y0, y1) of column x show the wall texture at u metres along its segment.
  void drawWallColumn(sensors::RgbImage& image, int x, int y0, int y1, const sensors::RgbImage& tex,
                      double u, double wall_height, double t, double rows_per_height,
                      int shade) const;

  const World& world_;
  const StaticScene& scene_;
  CameraModel model_;
  std::vector<std::unique_ptr<sensors::RgbImage>> wall_textures_;  ///< per wall segment, lazily
  std::map<std::string, sensors::RgbImage> tiles_;
  std::vector<Prism> static_prisms_;
};

}  // namespace cicerone::sim
