#include "core/texturing/view_correction.h"

#include <Eigen/Geometry>
#include <cmath>

namespace cicerone::texturing {

void correctView(FaceView& view, const WallFace& face, const ViewCorrection& c) {
  MapCamera& cam = view.camera;
  const Eigen::Vector2d move = c.along * face.direction + c.normal * face.normal;
  cam.centre += Eigen::Vector3d(move.x(), move.y(), 0.0);
  // R_map_camera' = Rz(yaw) R_map_camera, so R_camera_map' = R_camera_map Rz(yaw)^T.
  cam.R_camera_map = cam.R_camera_map * Eigen::AngleAxisd(c.yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix().transpose();
  view.H = texelToImage(face, cam);
}

Eigen::Vector2d contentMotion(const FaceView& view, const WallFace& face, const ViewCorrection& correction,
                              const Eigen::Vector2d& q) {
  FaceView moved = view;
  correctView(moved, face, correction);
  // Texel of q -> the pixel the view shows there -> the texel the corrected view shows it at.
  const Eigen::Vector3d texel(q.x() / face.su - 0.5, q.y() / face.sv - 0.5, 1.0);
  const Eigen::Vector3d there = moved.H.inverse() * (view.H * texel);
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
