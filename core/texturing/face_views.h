#pragma once
// Internal to core/texturing: which images see a face, where, and with what weight.

#include <Eigen/Core>
#include <optional>
#include <vector>

#include "core/modeling/floor_plan.h"
#include "core/texturing/face_geometry.h"
#include "core/texturing/texture_plan.h"

namespace cicerone::texturing {

/// One image that sees a face: its homography onto the face's texel grid and the grid's
/// rectangle [j0, j1) x [i0, i1) that it can reach.
struct FaceView {
  int frame = 0;  ///< index into the frames given
  MapCamera camera;
  Eigen::Matrix3d H;  ///< texel -> pixel
  int j0 = 0, j1 = 0, i0 = 0, i1 = 0;
  std::vector<bool> hidden;  ///< per column j0 .. j1 - 1: another wall is in the way
};

/// The image's view of the face, or nullopt when it cannot see it (behind the face, too far,
/// out of the frustum, or hidden by other walls everywhere).
std::optional<FaceView> viewOfFace(const WallFace& face, const modeling::FloorPlan& plan,
                                   const PosedFrame& frame, int index, const TexturingOptions& options);

/// How much texel (j, i) takes from the view: feathering (1 at the image centre, 0 at its
/// border, Brown & Lowe's w(x) w(y)) times the cosine of the viewing angle; 0 below
/// options.min_cos. `seen` tells whether the camera saw the texel at all (in the frustum and
/// not hidden), whatever the angle.
double viewWeight(const FaceView& view, const WallFace& face, int j, int i, double min_cos, bool& seen);

}  // namespace cicerone::texturing
