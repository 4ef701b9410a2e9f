#include "core/texturing/coverage.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <opencv2/imgproc.hpp>
#include <set>

namespace cicerone::texturing {

std::vector<UntexturedRegion> untexturedRegions(const std::vector<FaceTexture>& faces,
                                                const modeling::FloorPlan& plan, const CoverageQuery& query) {
  std::vector<UntexturedRegion> out;
  std::set<int> textured_walls;
  for (const auto& face : faces) {
    const modeling::Wall* wall = plan.findWall(face.wall_id);
    if (!wall || face.width() <= 0 || face.height() <= 0) continue;
    textured_walls.insert(face.wall_id);
    const double h = wall->height;
    const int r0 = std::clamp(int((h - std::min(query.band_top, h)) / face.metres_per_pixel_v), 0, face.height() - 1);
    const int r1 = std::clamp(int(std::ceil((h - query.band_bottom) / face.metres_per_pixel_v)), r0 + 1, face.height());
    const Eigen::Vector2d d = wall->direction();
    auto emit = [&](int j0, int j1, double missing) {
      if ((j1 - j0) * face.metres_per_pixel_u < query.min_length) return;
      out.push_back({face.wall_id, face.side, wall->a + d * (j0 * face.metres_per_pixel_u),
                     wall->a + d * (j1 * face.metres_per_pixel_u), missing / (j1 - j0), false});
    };
    int run = -1;
    double run_missing = 0.0;
    for (int j = 0; j <= face.width(); ++j) {
      double missing = 0.0;
      if (j < face.width()) {
        int bare = 0;
        for (int i = r0; i < r1; ++i) bare += face.texturedAt(j, i) ? 0 : 1;
        missing = double(bare) / double(r1 - r0);
      }
      const bool gap = j < face.width() && missing > query.max_missing;
      if (gap && run < 0) run = j, run_missing = 0.0;
      if (gap) run_missing += missing;
      if (!gap && run >= 0) {
        emit(run, j, run_missing);
        run = -1;
      }
    }
  }
  if (query.unseen_walls) {
    for (const auto& wall : plan.walls) {
      if (textured_walls.count(wall.id) || wall.length() < query.min_length) continue;
      out.push_back({wall.id, FaceSide::Left, wall.a, wall.b, 1.0, true});
      out.push_back({wall.id, FaceSide::Right, wall.a, wall.b, 1.0, true});
    }
  }
  return out;
}

sensors::RgbImage coverageImage(const std::vector<FaceTexture>& faces, double metres_per_pixel) {
  constexpr int kLabel = 18, kGap = 6;
  std::vector<cv::Mat> bands;
  int width = 320;
  for (const auto& face : faces) {
    const int w = std::max(1, int(std::lround(face.width() * face.metres_per_pixel_u / metres_per_pixel)));
    const int h = std::max(1, int(std::lround(face.height() * face.metres_per_pixel_v / metres_per_pixel)));
    cv::Mat tex(face.height(), face.width(), CV_8UC3, const_cast<std::uint8_t*>(face.image.pixels.data()));
    cv::Mat state(face.height(), face.width(), CV_8UC3);
    for (int i = 0; i < face.height(); ++i) {
      for (int j = 0; j < face.width(); ++j) {
        const size_t t = size_t(i) * size_t(face.width()) + size_t(j);
        state.at<cv::Vec3b>(i, j) = face.textured[t] ? tex.at<cv::Vec3b>(i, j)
                                   : face.seen[t]    ? cv::Vec3b(220, 40, 40)
                                                     : cv::Vec3b(60, 60, 60);
      }
    }
    cv::Mat small;
    cv::resize(state, small, cv::Size(w, h), 0, 0, cv::INTER_AREA);
    cv::Mat band(h + kLabel, std::max(w, 240), CV_8UC3, cv::Scalar(255, 255, 255));
    small.copyTo(band(cv::Rect(0, kLabel, w, h)));
    char label[96];
    std::snprintf(label, sizeof label, "wall %d %s: %.1f %% textured", face.wall_id,
                  faceSideName(face.side), 100.0 * face.coverage);
    cv::putText(band, label, {2, kLabel - 5}, cv::FONT_HERSHEY_SIMPLEX, 0.45, cv::Scalar(0, 0, 0), 1, cv::LINE_AA);
    width = std::max(width, band.cols);
    bands.push_back(band);
  }
  int height = kGap;
  for (const auto& b : bands) height += b.rows + kGap;
  cv::Mat all(height, width, CV_8UC3, cv::Scalar(255, 255, 255));
  int y = kGap;
  for (const auto& b : bands) {
    b.copyTo(all(cv::Rect(0, y, b.cols, b.rows)));
    y += b.rows + kGap;
  }
  sensors::RgbImage out(all.cols, all.rows);
  for (int r = 0; r < all.rows; ++r) std::copy(all.ptr<std::uint8_t>(r), all.ptr<std::uint8_t>(r) + 3 * all.cols, out.row(r));
  return out;
}

}  // namespace cicerone::texturing
