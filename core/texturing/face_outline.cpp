#include "core/texturing/face_outline.h"

#include <array>

namespace cicerone::texturing {
namespace {

constexpr double kMinDepth = 0.05;  // m, as in face_views.cpp

/// Sutherland-Hodgman: keeps the part of the polygon where c . (j, i, 1) >= 0.
std::vector<Eigen::Vector2d> clip(const std::vector<Eigen::Vector2d>& polygon, const Eigen::Vector3d& c) {
  std::vector<Eigen::Vector2d> out;
  auto side = [&](const Eigen::Vector2d& p) { return c.x() * p.x() + c.y() * p.y() + c.z(); };
  for (size_t k = 0; k < polygon.size(); ++k) {
    const Eigen::Vector2d& p = polygon[k];
    const Eigen::Vector2d& q = polygon[(k + 1) % polygon.size()];
    const double sp = side(p), sq = side(q);
    if (sp >= 0.0) out.push_back(p);
    if ((sp >= 0.0) != (sq >= 0.0)) out.push_back(p + (q - p) * (sp / (sp - sq)));
  }
  return out;
}

}  // namespace

std::vector<FacePoint> outlineOnFace(const FaceView& view, const WallFace& face) {
  // Texel centres are integers, so the face spans [-0.5, width - 0.5] x [-0.5, rows - 0.5].
  std::vector<Eigen::Vector2d> polygon = {{-0.5, -0.5}, {face.width - 0.5, -0.5},
                                          {face.width - 0.5, face.rows - 0.5}, {-0.5, face.rows - 0.5}};
  const Eigen::Vector3d x = view.H.row(0).transpose(), y = view.H.row(1).transpose(), z = view.H.row(2).transpose();
  const double w = view.camera.width - 0.5, h = view.camera.height - 0.5;
  // With depth > 0, "pixel x >= -0.5" is "x + 0.5 z >= 0", and so on: linear in the texel.
  const std::array<Eigen::Vector3d, 5> bounds = {z - Eigen::Vector3d(0.0, 0.0, kMinDepth), x + 0.5 * z, w * z - x,
                                                 y + 0.5 * z, h * z - y};
  for (const auto& b : bounds) {
    polygon = clip(polygon, b);
    if (polygon.empty()) return {};
  }
  std::vector<FacePoint> out;
  out.reserve(polygon.size());
  for (const auto& p : polygon) out.push_back({(p.x() + 0.5) * face.su, (p.y() + 0.5) * face.sv});
  return out;
}

}  // namespace cicerone::texturing
