#pragma once

#include <Eigen/Core>

namespace cicerone::exporting {

/// The map frame is z up (x east, y north). glTF, VRML 97, X3D and (by custom) OBJ are y up
/// with the viewer looking down -z: map x stays x, map z becomes y, map y becomes -z, a rotation
/// of -90 degrees about x (right-handed, so nothing is mirrored).
template <typename Scalar>
Eigen::Matrix<Scalar, 3, 1> mapToYUp(const Eigen::Matrix<Scalar, 3, 1>& p) {
  return {p.x(), p.z(), -p.y()};
}

/// Which way up a writer's file is.
enum class UpAxis { Y, Z };

template <typename Scalar>
Eigen::Matrix<Scalar, 3, 1> toAxes(const Eigen::Matrix<Scalar, 3, 1>& p, UpAxis up) {
  return up == UpAxis::Y ? mapToYUp(p) : p;
}

}  // namespace cicerone::exporting
