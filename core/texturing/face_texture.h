#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "core/sensors/camera_frame.h"

namespace cicerone::texturing {

/// Which face of a wall: the one looking to the left of a -> b, or to the right.
enum class FaceSide { Left, Right };

const char* faceSideName(FaceSide side);  ///< "left" / "right"

/// One rectified wall face. The grid follows exporting::WallTexture: column 0 at end a, the last
/// column at end b, row 0 at the top of the wall (v = 1), the last row at the floor (v = 0); it
/// is the face as seen from the right-hand side of a -> b, so a left face reads mirrored, like
/// the simulator's wall textures.
struct FaceTexture {
  int wall_id = 0;
  FaceSide side = FaceSide::Right;
  /// How it was made: "direct" (where the poses say), "direct+aligned" (the images moved on the
  /// face to agree with their neighbours, TexturingOptions::align_images); a later "mosaic"
  /// method is chosen by quality.
  std::string method = "direct";
  double metres_per_pixel_u = 0.002;  ///< along the wall (wall length / width exactly)
  double metres_per_pixel_v = 0.002;  ///< up the wall (wall height / height exactly)
  sensors::RgbImage image;            ///< untextured texels hold the plain wall colour
  std::vector<std::uint8_t> textured;  ///< per texel, 1 where some image gave it texture
  std::vector<std::uint8_t> seen;      ///< per texel, 1 where some camera saw it (frustum, occlusion)
  /// Textured share of what was seen (1 when nothing was seen: nothing is missing).
  double coverage = 0.0;
  double seen_area = 0.0;      ///< m²
  double textured_area = 0.0;  ///< m²
  /// Photometric consistency: mean NCC (weighted by overlap) of every two overlapping rectified
  /// images over the texels both keep (occluders left out), in [-1, 1]; NaN when none overlap.
  double quality = 0.0;
  int quality_pairs = 0;  ///< image pairs that overlapped enough to count
  std::vector<int> frames;    ///< indices (into the frames given) of the images that were used
  std::vector<double> gains;  ///< the exposure gain applied to each of them
  /// Per image used, the refinement's displacement of its content on the face (m; u along the
  /// columns, a -> b; v along the rows, downwards): the image was shifted by minus that.
  /// Zero for the "direct" method.
  std::vector<double> offset_u, offset_v;
  int aligned_pairs = 0;  ///< image pairs whose measured shift the refinement used

  int width() const { return image.width; }
  int height() const { return image.height; }
  bool texturedAt(int x, int y) const { return textured[std::size_t(y) * std::size_t(image.width) + std::size_t(x)] != 0; }
};

}  // namespace cicerone::texturing
