#include "core/texturing/face_geometry.h"

#include <algorithm>
#include <cmath>

#include "core/geometry/pose3.h"

namespace cicerone::texturing {

WallFace WallFace::make(const modeling::Wall& wall, int index, FaceSide side, double metres_per_pixel) {
  WallFace f;
  f.wall_index = index;
  f.wall_id = wall.id;
  f.side = side;
  f.a = wall.a;
  f.b = wall.b;
  f.direction = wall.direction();
  const Eigen::Vector2d left(-f.direction.y(), f.direction.x());
  f.normal = side == FaceSide::Left ? left : Eigen::Vector2d(-left);
  f.length = wall.length();
  f.height = wall.height;
  f.width = std::max(1, int(std::lround(f.length / metres_per_pixel)));
  f.rows = std::max(1, int(std::lround(f.height / metres_per_pixel)));
  f.su = f.length / f.width;
  f.sv = f.height / f.rows;
  return f;
}

Eigen::Matrix3d WallFace::texelToMap() const {
  Eigen::Matrix3d M;
  M.col(0) = Eigen::Vector3d(direction.x(), direction.y(), 0.0) * su;
  M.col(1) = Eigen::Vector3d(0.0, 0.0, -sv);
  const Eigen::Vector2d origin = a + direction * (0.5 * su);
  M.col(2) = Eigen::Vector3d(origin.x(), origin.y(), height - 0.5 * sv);
  return M;
}

MapCamera MapCamera::make(const sensors::CameraFrame& frame, const Eigen::Isometry3d& T_map_base) {
  const Eigen::Isometry3d T_map_camera = T_map_base * frame.T_base_camera;
  MapCamera c;
  const auto& in = frame.intrinsics;
  c.K << in.fx, 0.0, in.cx, 0.0, in.fy, in.cy, 0.0, 0.0, 1.0;
  c.R_camera_map = T_map_camera.linear().transpose();
  c.centre = T_map_camera.translation();
  c.width = in.width;
  c.height = in.height;
  return c;
}

Eigen::Matrix3d texelToImage(const WallFace& face, const MapCamera& camera) {
  // x_image ~ K R (X - C), X = M (j, i, 1): subtracting C from M's last column keeps it linear.
  Eigen::Matrix3d M = face.texelToMap();
  M.col(2) -= camera.centre;
  return camera.K * camera.R_camera_map * M;
}

std::vector<bool> occludedColumns(const WallFace& face, const modeling::FloorPlan& plan,
                                  const Eigen::Vector2d& camera, int j0, int j1) {
  std::vector<bool> hidden(size_t(std::max(0, j1 - j0)), false);
  auto cross = [](const Eigen::Vector2d& u, const Eigen::Vector2d& v) { return u.x() * v.y() - u.y() * v.x(); };
  constexpr double kEndSlack = 0.01;  // m before the face: a wall meeting it at a corner hides nothing
  for (size_t w = 0; w < plan.walls.size(); ++w) {
    if (int(w) == face.wall_index) continue;
    const auto& other = plan.walls[w];
    const Eigen::Vector2d e = other.b - other.a;
    if (e.squaredNorm() < 1e-12) continue;
    // Quick reject: both ends of the other wall on the far side of the face's plane.
    if ((other.a - face.a).dot(face.normal) <= 0.0 && (other.b - face.a).dot(face.normal) <= 0.0) continue;
    for (int j = j0; j < j1; ++j) {
      if (hidden[size_t(j - j0)]) continue;
      const Eigen::Vector2d p = face.columnPoint(j);
      const Eigen::Vector2d r = p - camera;
      const double den = cross(r, e);
      if (std::abs(den) < 1e-12) continue;
      const Eigen::Vector2d q = other.a - camera;
      const double t = cross(q, e) / den;  // along the ray, 1 at the face
      const double s = cross(q, r) / den;  // along the other wall
      const double slack = kEndSlack / std::max(1e-6, r.norm());
      if (t > 1e-6 && t < 1.0 - slack && s >= 0.0 && s <= 1.0) hidden[size_t(j - j0)] = true;
    }
  }
  return hidden;
}

}  // namespace cicerone::texturing
