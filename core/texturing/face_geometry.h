#pragma once
// Internal to core/texturing: a wall face as a plane in the map frame, and its texel grid.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <vector>

#include "core/modeling/floor_plan.h"
#include "core/sensors/camera_frame.h"
#include "core/texturing/face_texture.h"

namespace cicerone::texturing {

/// A wall face and its texel grid: texel (j, i) has its centre at s = (j + 0.5) * su metres from
/// end a along the wall and at height z = height - (i + 0.5) * sv.
struct WallFace {
  int wall_index = 0;  ///< into plan.walls
  int wall_id = 0;
  FaceSide side = FaceSide::Right;
  Eigen::Vector2d a, b;
  Eigen::Vector2d direction;  ///< unit, a -> b
  Eigen::Vector2d normal;     ///< unit, out of the face (to its side)
  double length = 0.0, height = 0.0;
  int width = 0, rows = 0;  ///< texels
  double su = 0.0, sv = 0.0;

  /// The grid at `metres_per_pixel` (rounded so that it spans the face exactly).
  static WallFace make(const modeling::Wall& wall, int index, FaceSide side, double metres_per_pixel);
  Eigen::Vector2d columnPoint(double j) const { return a + direction * ((j + 0.5) * su); }
  double rowHeight(double i) const { return height - (i + 0.5) * sv; }
  /// Texel (j, i, 1) -> map point (x, y, z).
  Eigen::Matrix3d texelToMap() const;
};

/// A camera in the map frame.
struct MapCamera {
  Eigen::Matrix3d K;
  Eigen::Matrix3d R_camera_map;
  Eigen::Vector3d centre;  ///< in the map frame
  int width = 0, height = 0;

  static MapCamera make(const sensors::CameraFrame& frame, const Eigen::Isometry3d& T_map_base);
};

/// The plane-induced homography from texel (j, i) of the face to image pixels (OpenCV's
/// convention: integer coordinates at pixel centres). Its third row gives the texel's depth.
Eigen::Matrix3d texelToImage(const WallFace& face, const MapCamera& camera);

/// For each column j in [j0, j1): true where the 2D ray from the camera to the column's point
/// on the face crosses another wall of the plan first.
std::vector<bool> occludedColumns(const WallFace& face, const modeling::FloorPlan& plan,
                                  const Eigen::Vector2d& camera, int j0, int j1);

}  // namespace cicerone::texturing
