#include "core/texturing/face_corner_lines.h"

#include <Eigen/LU>
#include <algorithm>
#include <cmath>

#include "core/imaging/gray_from_rgb.h"

namespace cicerone::texturing {
namespace {

constexpr double kMinDepth = 0.05;   // m, as in face_views.cpp
constexpr double kBorderPx = 4.0;    // an end nearer the image border than this is not looked for

}  // namespace

FaceCornerLines findCornerLines(const std::vector<FaceView>& views, const WallFace& face,
                                const std::vector<PosedFrame>& frames, double tolerance_px, LinesOfFrame& lines_of) {
  FaceCornerLines out;
  for (const FaceView& v : views) {
    const double eye_row = std::clamp((face.height - v.camera.centre.z()) / face.sv - 0.5, 0.0, face.rows - 1.0);
    for (int end = 0; end < 2; ++end) {
      const bool reaches = end == 0 ? v.j0 == 0 && !v.hidden.front() : v.j1 == face.width && !v.hidden.back();
      if (!reaches) continue;
      const double j_end = end == 0 ? -0.5 : face.width - 0.5;
      const Eigen::Vector3d p = v.H * Eigen::Vector3d(j_end, eye_row, 1.0);
      if (p.z() <= kMinDepth) continue;
      const double x = p.x() / p.z(), y = p.y() / p.z();
      if (x < kBorderPx || x > v.camera.width - 1 - kBorderPx || y < 0.0 || y > v.camera.height - 1) continue;
      ++out.sightings;
      auto found = lines_of.find(v.frame);
      if (found == lines_of.end())
        found = lines_of.emplace(v.frame, imaging::findVerticalLines(imaging::grayFromRgb(*frames[size_t(v.frame)].frame.image))).first;
      const imaging::VerticalLine* best = nullptr;
      for (const auto& l : found->second)
        if (std::abs(l.x - x) <= tolerance_px && (!best || std::abs(l.x - x) < std::abs(best->x - x))) best = &l;
      if (!best) continue;
      const Eigen::Vector3d t = v.H.inverse() * Eigen::Vector3d(best->x, y, 1.0);
      if (std::abs(t.z()) < 1e-12) continue;
      out.lines.push_back({v.frame, end, (t.x() / t.z() + 0.5) * face.su, x, best->x});
    }
  }
  return out;
}

}  // namespace cicerone::texturing
