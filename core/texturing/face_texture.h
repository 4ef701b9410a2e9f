#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "core/sensors/camera_frame.h"

namespace cicerone::texturing {

/// Which face of a wall: the one looking to the left of a -> b, or to the right.
enum class FaceSide { Left, Right };

const char* faceSideName(FaceSide side);  ///< "left" / "right"

/// A point on a face, in metres: u along the wall from end a, v down from the top of the wall
/// (the texture's column and row directions).
struct FacePoint {
  double u = 0.0, v = 0.0;
};

/// Where one image lies on the face: the part of the face inside its frustum (a convex polygon;
/// walls of the plan in front of it are not cut out), after the refinement's shift.
struct ImageOutline {
  int frame = 0;  ///< index into the frames given
  std::vector<FacePoint> polygon;
};

/// A vertical line of an image found where one of the face's ends (a corner or the end of the
/// wall in the plan) should appear, and where that line lands on the face. Its distance from
/// the end (u = 0 or u = length) is the texture's placement error there, measured from the
/// images alone: what a curator sees as a painted corner off the model's corner.
struct CornerLine {
  int frame = 0;
  int end = 0;             ///< 0: end a (u = 0), 1: end b (u = length)
  double u = 0.0;          ///< m along the face where the line lands
  double predicted_px = 0.0;  ///< the end's image column from the pose
  double detected_px = 0.0;   ///< the line's image column
};

/// How the feature mosaic registered a face's images (paper §4.2), each with the next, the 4th
/// and the 16th after it in time.
struct MosaicChain {
  int pairs = 0;        ///< pairs that share enough of the face to be registered
  int harris = 0;       ///< registered by Harris + NCC
  int invariant = 0;    ///< by an invariant feature method (ORB, SIFT, AKAZE)
  int textureless = 0;  ///< too plain to register
  /// Neighbours too plain to register, aligned by the paper's median rule: the median over the
  /// registered neighbours of measured / predicted translation, times their own prediction.
  int median_rule = 0;
  int failed = 0;       ///< textured, but no method trusted
};

/// One way of placing a face's images, and how well it did, measured from the images alone in
/// three independent ways: the shift still left between overlapping rectified images (4 mm
/// grid, 25 cm tiles, NCC: what the refinement fits), the disagreement with the homographies
/// registered between the raw images (what the mosaic fits), and the offset of the corner
/// lines from the plan's ends. The face keeps the candidate with the smallest score.
struct PlacementCandidate {
  std::string method;  ///< "direct", "direct+aligned" or "mosaic"
  double overlap_residual = 0.0;  ///< m, median over the tiles (NaN when none was measurable)
  int overlap_tiles = 0;
  double feature_residual = 0.0;  ///< m, median over the registered pairs' points (NaN: none)
  int feature_points = 0;
  double corner_residual = 0.0;   ///< m, median over the corner lines (NaN when none was found)
  int corner_count = 0;
  /// m: the root sum of squares of the three (of those measured); NaN when none was.
  double misregistration = 0.0;
  /// m: how far the way moved the images from where their poses put them (rms over the images,
  /// at each image's centre); zero for the direct method.
  double departure = 0.0;
  /// What the choice minimises: misregistration and departure, each over what is expected of
  /// it (TexturingOptions::choice_image_sigma, choice_pose_sigma), in quadrature. The images
  /// alone cannot see a whole group of them slid along a plain wall; the poses can.
  double score = 0.0;
};

/// One rectified wall face. The grid follows exporting::WallTexture: column 0 at end a, the last
/// column at end b, row 0 at the top of the wall (v = 1), the last row at the floor (v = 0); it
/// is the face as seen from the right-hand side of a -> b, so a left face reads mirrored, like
/// the simulator's wall textures.
struct FaceTexture {
  int wall_id = 0;
  FaceSide side = FaceSide::Right;
  /// How its images were placed: "direct" (where the poses say), "direct+aligned" (the cameras
  /// corrected to agree with their neighbours on the face, TexturingOptions::align_images) or
  /// "mosaic" (by the features registered between consecutive images,
  /// TexturingOptions::mosaic_images); the candidate with the smallest misregistration.
  std::string method = "direct";
  std::vector<PlacementCandidate> candidates;  ///< every method tried, the chosen one among them
  MosaicChain mosaic;  ///< when the mosaic was tried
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
  /// Per image used, the refinement's correction on the face (m; u along the columns, a -> b;
  /// v along the rows, downwards): its content was moved by that, which is minus the
  /// displacement its pose gave it. Zero for the "direct" method.
  std::vector<double> offset_u, offset_v;
  int aligned_pairs = 0;  ///< image pairs whose measured shift the refinement used
  std::vector<ImageOutline> outlines;  ///< per image used, in the order of `frames`
  std::vector<CornerLine> corner_lines;
  int corner_sightings = 0;  ///< images that see one of the face's ends (with a line or not)

  int width() const { return image.width; }
  /// u of end a (0) or end b (the face's length).
  double endU(int end) const { return end == 0 ? 0.0 : image.width * metres_per_pixel_u; }
  int height() const { return image.height; }
  bool texturedAt(int x, int y) const { return textured[std::size_t(y) * std::size_t(image.width) + std::size_t(x)] != 0; }
};

}  // namespace cicerone::texturing
