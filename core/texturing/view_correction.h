#pragma once
// Internal to core/texturing: a small correction of one camera's pose, expressed on a wall face,
// and what it does to the view's content there. SLAM's pose error moves an image on the wall
// in three ways: along the wall (a shift), away from it (a scale about the camera's foot point)
// and in yaw (a shift that grows towards the image's sides, with a slight keystone). A shift
// alone cannot undo the second and third, so the refinement solves for all three.

#include <Eigen/Core>

#include "core/texturing/face_geometry.h"
#include "core/texturing/face_views.h"

namespace cicerone::texturing {

/// The camera moved by `along` (m, along the face, a -> b) and `normal` (m, out of the face,
/// towards the camera's side), and turned by `yaw` (rad, counter-clockwise seen from above)
/// about its own centre.
struct ViewCorrection {
  double along = 0.0, normal = 0.0, yaw = 0.0;

  Eigen::Vector3d vector() const { return {along, normal, yaw}; }
  static ViewCorrection of(const Eigen::Vector3d& v) { return {v.x(), v.y(), v.z()}; }
};

/// The view as the corrected camera sees the face (its camera and homography).
void correctView(FaceView& view, const WallFace& face, const ViewCorrection& correction);

/// Where the content that the view shows at face point `q` (m along the face, m down from its
/// top edge) lands once the view is corrected: its motion in metres.
Eigen::Vector2d contentMotion(const FaceView& view, const WallFace& face, const ViewCorrection& correction,
                              const Eigen::Vector2d& q);

/// d contentMotion / d (along, normal, yaw) at `q`, for small corrections of `view`.
Eigen::Matrix<double, 2, 3> contentMotionJacobian(const FaceView& view, const WallFace& face, const Eigen::Vector2d& q);

}  // namespace cicerone::texturing
