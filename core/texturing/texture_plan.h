#pragma once

#include <functional>
#include <optional>
#include <vector>

#include "core/geometry/pose2.h"
#include "core/modeling/floor_plan.h"
#include "core/sensors/camera_frame.h"
#include "core/texturing/face_texture.h"

namespace cicerone::texturing {

/// A camera image with the robot's pose in the map frame when it was taken (from SLAM's
/// optimised trajectory or ground truth).
struct PosedFrame {
  sensors::CameraFrame frame;
  geometry::Pose2 T_map_base;
};

struct TexturingOptions {
  double metres_per_pixel = 0.002;  ///< texture resolution on the wall
  /// Texels seen at a grazing angle are not taken: below this cosine between the face's normal
  /// and the viewing ray (0.26: beyond 75 degrees), and weighted by the cosine above it.
  double min_cos = 0.26;
  double max_distance = 8.0;  ///< m; images farther from the face are not used
  /// Exposure compensation: one gain per image, least squares over overlapping texels
  /// (Brown & Lowe); sigma_noise in grey levels, sigma_gain the prior on gain 1. The paper's
  /// sigma_gain = 0.1 pulls an image 30 % too dark only half way back (gain ratio 1.28 for
  /// 1.43); 0.5 still fixes the common scale and recovers the ratio to 1 %.
  bool exposure_compensation = true;
  double gain_sigma_noise = 10.0;
  double gain_sigma = 0.5;
  /// Things in front of the walls that the plan does not know (pillars, furniture, people)
  /// move across the wall from image to image: where an image differs from the median
  /// of the images at a texel by more than max(threshold, relative * median) grey levels in a
  /// colour channel (after gains), it is not taken there. Needs three images at the texel, most
  /// of which see the wall.
  bool reject_occluders = true;
  double occluder_threshold = 30.0;
  double occluder_relative = 0.2;
  /// Resolution of the pass that measures overlaps (gains, quality): coarse is enough for means.
  double overlap_metres_per_pixel = 0.01;
  /// Pose refinement on the wall (view_alignment.h): each image's displacement on the face is
  /// measured against its overlapping neighbours (NCC of the high-passed rectified images, 1 cm
  /// then 4 mm grid in tiles, sub-pixel) and the corner lines, and each camera's correction along
  /// the wall, away from it and in yaw solved jointly by least squares; then the face is
  /// rectified again from the corrected cameras. Simulator, SLAM's measured error of a tour
  /// (docs/texture.md): median placement 2.54 -> 1.49 px in the museum, 1.23 -> 1.53 px in the
  /// corridor; with exact poses 0.26 -> 0.54 px.
  bool align_images = true;
  /// The museum method's mosaic as another way of placing the images (mosaic_alignment.h):
  /// each image registered to the next by features, the chain anchored at the corner lines.
  /// When more than one way was tried, each face keeps the one with the smallest
  /// misregistration measured from its images (FaceTexture::candidates), the direct method's
  /// among them.
  bool mosaic_images = true;
  /// Without the choice, the direct method is not compared and the face keeps the last way tried
  /// that moved an image (the mosaic, else the refinement): to measure one way on its own.
  bool choose_by_misregistration = true;
  /// The choice's scale for each term (FaceTexture::candidates, PlacementCandidate::score): the
  /// images' misregistration against what registration resolves (a third of a 4 mm texel),
  /// and the images' departure from their poses against the error SLAM leaves (offline
  /// 0.95 cm, live 1.72 cm mean on a museum tour, docs/texture.md).
  double choice_image_sigma = 0.0015;
  double choice_pose_sigma = 0.015;
  /// The face's ends looked for in the images that see them (FaceTexture::corner_lines): the
  /// vertical line nearest where the pose puts an end, within this many pixels (15 px is 6 cm
  /// at 2 m with f = 500, over the 4 cm SLAM leaves).
  bool find_corner_lines = true;
  double corner_tolerance_px = 15.0;
  /// With align_images: the corner lines anchor the images that see a face end to the plan
  /// (sigma 3 mm along the wall), and through their overlaps the images linked to them.
  bool anchor_corners = true;
  int threads = 2;  ///< faces are textured in parallel
  /// Called (from the texturing threads, one call at a time) with the fraction of faces done;
  /// returning false cancels (the faces done so far are returned).
  std::function<bool(double)> progress;
};

/// The direct method: every face of the plan's walls that some camera saw is rectified from
/// every image that sees it through the plane-induced homography K R (I - C n^T / d) of the
/// camera pose, hidden texels (another wall of the plan crosses the ray first) and grazing views
/// left out, and blended with feathering and exposure compensation. Faces in plan order, the
/// left face before the right.
std::vector<FaceTexture> texturePlan(const modeling::FloorPlan& plan, const std::vector<PosedFrame>& frames,
                                     const TexturingOptions& options = {});

/// One face only (nullopt when no camera saw it).
std::optional<FaceTexture> textureFace(const modeling::FloorPlan& plan, int wall_id, FaceSide side,
                                       const std::vector<PosedFrame>& frames,
                                       const TexturingOptions& options = {});

}  // namespace cicerone::texturing
