#include "core/texturing/view_correction.h"

#include <Eigen/Geometry>
#include <cmath>

namespace cicerone::texturing {

namespace {

MapCamera corrected(MapCamera cam, const WallFace& face, const ViewCorrection& c) {
  const Eigen::Vector2d move = c.along * face.direction + c.normal * face.normal;
  cam.centre += Eigen::Vector3d(move.x(), move.y(), 0.0);
  // R_map_camera' = Rz(yaw) R_map_camera, so R_camera_map' = R_camera_map Rz(yaw)^T.
  cam.R_camera_map = cam.R_camera_map * Eigen::AngleAxisd(c.yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix().transpose();
  return cam;
}

}  // namespace

void correctView(FaceView& view, const WallFace& face, const ViewCorrection& c) {
  view.camera = corrected(view.camera, face, c);
  view.H = texelToImage(face, view.camera);
}

Eigen::Vector2d contentMotion(const FaceView& view, const WallFace& face, const ViewCorrection& correction,
                              const Eigen::Vector2d& q) {
  // Only the camera moves: the view's other parts (its reach, the hidden columns) are not copied.
  const Eigen::Matrix3d H_moved = texelToImage(face, corrected(view.camera, face, correction));
  // Texel of q -> the pixel the view shows there -> the texel the corrected view shows it at.
  const Eigen::Vector3d texel(q.x() / face.su - 0.5, q.y() / face.sv - 0.5, 1.0);
  const Eigen::Vector3d there = H_moved.inverse() * (view.H * texel);
  return Eigen::Vector2d((there.x() / there.z() - texel.x()) * face.su, (there.y() / there.z() - texel.y()) * face.sv);
}

Eigen::Matrix<double, 2, 3> contentMotionJacobian(const FaceView& view, const WallFace& face, const Eigen::Vector2d& q) {
  // Central differences: the motion is smooth and these steps are far below a texel.
  constexpr double kStep[3] = {1e-4, 1e-4, 1e-5};  // m, m, rad
  Eigen::Matrix<double, 2, 3> J;
  for (int p = 0; p < 3; ++p) {
    Eigen::Vector3d d = Eigen::Vector3d::Zero();
    d(p) = kStep[p];
    J.col(p) = (contentMotion(view, face, ViewCorrection::of(d), q) - contentMotion(view, face, ViewCorrection::of(-d), q)) /
               (2.0 * kStep[p]);
  }
  return J;
}

}  // namespace cicerone::texturing
