#pragma once

#include <Eigen/Geometry>

#include "core/geometry/pose2.h"

namespace cicerone::geometry {

/// A rigid transform in space; same frame convention as Pose2.
using Pose3 = Eigen::Isometry3d;

/// Lifts a planar pose to space at height z (rotation about +z).
inline Pose3 liftToPose3(const Pose2& p, double z = 0.0) {
  Pose3 t = Pose3::Identity();
  t.translate(Eigen::Vector3d(p.x(), p.y(), z));
  t.rotate(Eigen::AngleAxisd(p.theta(), Eigen::Vector3d::UnitZ()));
  return t;
}

/// Projects a spatial pose to the plane (drops z, roll and pitch).
inline Pose2 projectToPose2(const Pose3& t) {
  const Eigen::Vector3d x_axis = t.linear().col(0);
  return {t.translation().x(), t.translation().y(), std::atan2(x_axis.y(), x_axis.x())};
}

}  // namespace cicerone::geometry
