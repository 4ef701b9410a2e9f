#pragma once

#include <Eigen/Core>
#include <vector>

#include "core/modeling/floor_plan.h"
#include "core/sensors/camera_frame.h"
#include "core/texturing/face_texture.h"

namespace cicerone::texturing {

/// A stretch of a wall face without texture, for a "missing texture, drive here again" overlay:
/// the stretch of the wall's line in the map frame, and the face it concerns.
struct UntexturedRegion {
  int wall_id = 0;
  FaceSide side = FaceSide::Right;
  Eigen::Vector2d from = Eigen::Vector2d::Zero();  ///< map frame, on the wall's line
  Eigen::Vector2d to = Eigen::Vector2d::Zero();
  double missing = 0.0;  ///< untextured share of the stretch's band, in [0, 1]
  bool never_seen = false;  ///< no camera saw this face at all
};

struct CoverageQuery {
  /// The band of the wall that must have texture (m above the floor): where exhibits hang and
  /// visitors look; the side camera at 1.2 m sees about 0.5-1.9 m from 1.5 m away.
  double band_bottom = 0.6;
  double band_top = 1.8;
  double max_missing = 0.5;  ///< a column whose band misses more than this is untextured
  double min_length = 0.05;  ///< m; shorter stretches are not reported
  /// Also report faces no camera saw, whole (both faces of a wall that has no texture at all;
  /// faces of textured walls that no camera saw are the far side, usually outside).
  bool unseen_walls = true;
};

/// The untextured stretches of the faces, and the walls of the plan no camera saw.
std::vector<UntexturedRegion> untexturedRegions(const std::vector<FaceTexture>& faces,
                                                const modeling::FloorPlan& plan,
                                                const CoverageQuery& query = {});

/// One picture of every face's coverage, one band per face from top to bottom, each scaled to
/// `metres_per_pixel`: the texture where there is texture, red where a camera saw the face but
/// gave no texture, dark grey where no camera saw it, with the face's name and coverage.
sensors::RgbImage coverageImage(const std::vector<FaceTexture>& faces, double metres_per_pixel = 0.01);

}  // namespace cicerone::texturing
