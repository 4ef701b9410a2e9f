#pragma once
// Walls with known patterns rendered by an ideal pinhole camera, for exact expectations: each
// pixel is the average of n x n rays, each ray takes the pattern of the nearest wall it meets.

#include <Eigen/Geometry>
#include <cmath>
#include <cstdint>
#include <functional>
#include <numbers>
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

/// A lattice value in [0, 1) from its indices (integer hash, no period).
inline double latticeValue(long i, long k) {
  std::uint64_t h = std::uint64_t(i) * 0x9E3779B97F4A7C15ull ^ (std::uint64_t(k) + 0x632BE59BD9B4E019ull) * 0xC2B2AE3D27D4EB4Full;
  h ^= h >> 31;
  h *= 0xBF58476D1CE4E5B9ull;
  h ^= h >> 29;
  return double(h >> 11) / double(1ull << 53);
}

/// Non-repeating texture: bilinear value noise on a 3 cm lattice, grey 40 .. 210 (a periodic
/// pattern like the checkerboard would let a shift by one period match as well).
inline double valueNoise(double s, double z) {
  const double x = s / 0.03, y = z / 0.03;
  const long i = long(std::floor(x)), k = long(std::floor(y));
  const double fx = x - double(i), fy = y - double(k);
  const double v = (1 - fx) * (1 - fy) * latticeValue(i, k) + fx * (1 - fy) * latticeValue(i + 1, k) +
                   (1 - fx) * fy * latticeValue(i, k + 1) + fx * fy * latticeValue(i + 1, k + 1);
  return 40.0 + 170.0 * v;
}

/// Mean |texture - pattern| over the textured texels of the band z in [0.6, 1.8] m.
inline double meanAbsError(const FaceTexture& f, const Pattern& pattern, double wall_height) {
  double sum = 0.0;
  long n = 0;
  for (int i = 0; i < f.height(); ++i) {
    const double z = wall_height - (i + 0.5) * f.metres_per_pixel_v;
    if (z < 0.6 || z > 1.8) continue;
    for (int j = 0; j < f.width(); ++j) {
      if (!f.texturedAt(j, i)) continue;
      sum += std::abs(double(f.image.row(i)[3 * j]) - pattern((j + 0.5) * f.metres_per_pixel_u, z));
      ++n;
    }
  }
  return n ? sum / double(n) : 1e9;
}

inline modeling::FloorPlan planOf(const std::vector<PatternedWall>& walls) {
  modeling::FloorPlan plan;
  for (const auto& w : walls) plan.walls.push_back(w.wall);
  return plan;
}

/// The robot drives along a 5 m wall (id 4; camera looking +y at its right face from 1.5 m),
/// six images 0.4 m apart, the poses given off along the wall by up to 3 cm (15 texels), zero
/// on average.
struct PoseErrorDrive {
  std::vector<PatternedWall> walls;
  std::vector<PosedFrame> frames;
  std::vector<double> pose_error;  ///< m along x, per image
  std::vector<geometry::Pose2> truth;
};

inline PoseErrorDrive poseErrorDrive(const Pattern& pattern, double wall_height) {
  PoseErrorDrive d;
  d.walls = {{wall(4, {0.0, 0.0}, {5.0, 0.0}, wall_height), pattern}};
  d.pose_error = {0.03, -0.02, 0.01, -0.03, 0.025, -0.015};
  for (size_t k = 0; k < d.pose_error.size(); ++k) {
    const double x = 1.5 + 0.4 * double(k);
    d.truth.emplace_back(x, -1.5, std::numbers::pi);
    PosedFrame f = render(d.walls, d.truth.back());
    f.T_map_base = geometry::Pose2(x + d.pose_error[k], -1.5, std::numbers::pi);
    d.frames.push_back(std::move(f));
  }
  return d;
}

}  // namespace cicerone::texturing::testing
