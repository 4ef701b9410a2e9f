#include "core/texturing/face_views.h"

#include <algorithm>
#include <cmath>

#include "core/geometry/pose3.h"

namespace cicerone::texturing {
namespace {

constexpr double kMinDepth = 0.05;  // m in front of the camera

double distanceToSegment(const Eigen::Vector2d& p, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  const Eigen::Vector2d e = b - a;
  const double t = std::clamp((p - a).dot(e) / std::max(1e-12, e.squaredNorm()), 0.0, 1.0);
  return (a + t * e - p).norm();
}

}  // namespace

std::optional<FaceView> viewOfFace(const WallFace& face, const modeling::FloorPlan& plan,
                                   const PosedFrame& posed, int index, const TexturingOptions& options) {
  if (!posed.frame.image || posed.frame.image->width <= 1 || posed.frame.image->height <= 1) return std::nullopt;
  FaceView v;
  v.frame = index;
  v.camera = MapCamera::make(posed.frame, geometry::liftToPose3(posed.T_map_base));
  v.camera.width = posed.frame.image->width;
  v.camera.height = posed.frame.image->height;
  const Eigen::Vector2d c(v.camera.centre.x(), v.camera.centre.y());
  if ((c - face.a).dot(face.normal) < kMinDepth) return std::nullopt;  // behind the face
  if (distanceToSegment(c, face.a, face.b) > options.max_distance) return std::nullopt;
  v.H = texelToImage(face, v.camera);

  // The reachable rectangle, from a sparse sample of the grid (about every 5 cm): first the
  // columns at the bottom, the camera's height and the top (cheap, and enough to reject most
  // images), then every row of the columns in view.
  const int sj = std::max(1, int(0.05 / face.su)), si = std::max(1, int(0.05 / face.sv));
  auto inView = [&](int j, int i) {
    const Eigen::Vector3d p = v.H * Eigen::Vector3d(j, i, 1.0);
    if (p.z() <= kMinDepth) return false;
    const double x = p.x() / p.z(), y = p.y() / p.z();
    return x >= 0.0 && y >= 0.0 && x <= v.camera.width - 1 && y <= v.camera.height - 1;
  };
  const int eye_row = std::clamp(int((face.height - v.camera.centre.z()) / face.sv), 0, face.rows - 1);
  int j0 = face.width, j1 = -1, i0 = face.rows, i1 = -1;
  for (int j = 0;; j = std::min(j + sj, face.width - 1)) {
    for (const int i : {0, eye_row, face.rows - 1}) {
      if (inView(j, i)) {
        j0 = std::min(j0, j), j1 = std::max(j1, j);
        break;
      }
    }
    if (j == face.width - 1) break;
  }
  if (j1 < 0) return std::nullopt;
  const int c0 = std::max(0, j0 - sj), c1 = std::min(face.width - 1, j1 + sj);
  j0 = face.width, j1 = -1;
  for (int j = c0;; j = std::min(j + sj, c1)) {
    for (int i = 0;; i = std::min(i + si, face.rows - 1)) {
      if (inView(j, i)) {
        j0 = std::min(j0, j), j1 = std::max(j1, j);
        i0 = std::min(i0, i), i1 = std::max(i1, i);
      }
      if (i == face.rows - 1) break;
    }
    if (j == c1) break;
  }
  if (j1 < 0) return std::nullopt;
  v.j0 = std::max(0, j0 - sj), v.j1 = std::min(face.width, j1 + sj + 1);
  v.i0 = std::max(0, i0 - si), v.i1 = std::min(face.rows, i1 + si + 1);
  v.hidden = occludedColumns(face, plan, c, v.j0, v.j1);
  if (std::all_of(v.hidden.begin(), v.hidden.end(), [](bool h) { return h; })) return std::nullopt;
  return v;
}

double viewWeight(const FaceView& v, const WallFace& face, int j, int i, double min_cos, bool& seen) {
  seen = false;
  if (v.hidden[size_t(j - v.j0)]) return 0.0;
  const Eigen::Vector3d p = v.H * Eigen::Vector3d(j, i, 1.0);
  if (p.z() <= kMinDepth) return 0.0;
  const double x = p.x() / p.z(), y = p.y() / p.z();
  const double w = v.camera.width - 1, h = v.camera.height - 1;
  if (x < 0.0 || y < 0.0 || x > w || y > h) return 0.0;
  seen = true;
  const Eigen::Vector2d q = face.columnPoint(j);
  const Eigen::Vector3d ray(v.camera.centre.x() - q.x(), v.camera.centre.y() - q.y(),
                            v.camera.centre.z() - face.rowHeight(i));
  const double cos = (ray.x() * face.normal.x() + ray.y() * face.normal.y()) / ray.norm();
  if (cos < min_cos) return 0.0;
  const double feather = (1.0 - std::abs(2.0 * x / w - 1.0)) * (1.0 - std::abs(2.0 * y / h - 1.0));
  return feather * cos;
}

}  // namespace cicerone::texturing
