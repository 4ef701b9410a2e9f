#pragma once
// Walls with known patterns rendered by an ideal pinhole camera, for exact expectations: each
// pixel is the average of n x n rays, each ray takes the pattern of the nearest wall it meets.

#include <Eigen/Geometry>
#include <cmath>
#include <functional>
#include <vector>

#include "core/geometry/pose3.h"
#include "core/modeling/floor_plan.h"
#include "core/texturing/texture_plan.h"

namespace cicerone::texturing::testing {

/// Grey level at s metres along a wall from a and z metres above the floor.
using Pattern = std::function<double(double s, double z)>;

struct PatternedWall {
  modeling::Wall wall;
  Pattern pattern;
};

/// 10 cm squares of grey 50 and 200, a corner of squares at s = 0, z = 0.
inline double checkerboard(double s, double z) {
  const long k = long(std::floor(s / 0.1)) + long(std::floor(z / 0.1));
  return (k & 1) ? 200.0 : 50.0;
}

inline modeling::Wall wall(int id, Eigen::Vector2d a, Eigen::Vector2d b, double height) {
  modeling::Wall w;
  w.id = id;
  w.a = a;
  w.b = b;
  w.height = height;
  return w;
}

/// The side camera of the simulated robot: optical axis 90 degrees right of the heading, level,
/// 1.2 m above the floor; 640 x 480, f = 500 px.
inline sensors::CameraFrame sideCamera() {
  sensors::CameraFrame f;
  Eigen::Matrix3d R;
  R.col(0) = Eigen::Vector3d(-1.0, 0.0, 0.0);  // image x: backwards
  R.col(1) = Eigen::Vector3d(0.0, 0.0, -1.0);  // image y: down
  R.col(2) = Eigen::Vector3d(0.0, -1.0, 0.0);  // optical axis: to the right of the heading
  f.T_base_camera.linear() = R;
  f.T_base_camera.translation() = Eigen::Vector3d(0.0, 0.0, 1.2);
  return f;
}

/// The image the camera on a robot at `pose` sees, each grey level times `gain`. An edge is
/// placed to 1 / subsamples of a pixel (4: up to 0.19 texels of 2 mm seen from 1.5 m).
inline PosedFrame render(const std::vector<PatternedWall>& walls, const geometry::Pose2& pose, double gain = 1.0,
                         int subsamples = 4) {
  PosedFrame out{sideCamera(), pose};
  const auto& K = out.frame.intrinsics;
  const Eigen::Isometry3d T = geometry::liftToPose3(pose) * out.frame.T_base_camera;
  auto image = std::make_shared<sensors::RgbImage>(K.width, K.height);
  const int kSub = subsamples;
  for (int y = 0; y < K.height; ++y) {
    for (int x = 0; x < K.width; ++x) {
      double sum = 0.0;
      for (int sy = 0; sy < kSub; ++sy) {
        for (int sx = 0; sx < kSub; ++sx) {
          const double px = x - 0.5 + (sx + 0.5) / kSub, py = y - 0.5 + (sy + 0.5) / kSub;
          const Eigen::Vector3d d = T.linear() * Eigen::Vector3d((px - K.cx) / K.fx, (py - K.cy) / K.fy, 1.0);
          const Eigen::Vector3d o = T.translation();
          double best = 1e9, value = 0.0;
          for (const auto& pw : walls) {
            const Eigen::Vector2d a = pw.wall.a, e = pw.wall.b - pw.wall.a;
            const Eigen::Vector2d n(-e.y(), e.x());
            const double den = n.x() * d.x() + n.y() * d.y();
            if (std::abs(den) < 1e-12) continue;
            const double t = n.dot(a - o.head<2>()) / den;
            if (t <= 0.0 || t >= best) continue;
            const Eigen::Vector3d p = o + t * d;
            const double s = (p.head<2>() - a).dot(e) / e.norm();
            if (s < 0.0 || s > e.norm() || p.z() < 0.0 || p.z() > pw.wall.height) continue;
            best = t;
            value = pw.pattern(s, p.z());
          }
          sum += value;
        }
      }
      const auto v = std::uint8_t(std::clamp(std::lround(gain * sum / (kSub * kSub)), 0L, 255L));
      std::uint8_t* p = image->row(y) + 3 * x;
      p[0] = p[1] = p[2] = v;
    }
  }
  out.frame.image = image;
  return out;
}

inline modeling::FloorPlan planOf(const std::vector<PatternedWall>& walls) {
  modeling::FloorPlan plan;
  for (const auto& w : walls) plan.walls.push_back(w.wall);
  return plan;
}

}  // namespace cicerone::texturing::testing
