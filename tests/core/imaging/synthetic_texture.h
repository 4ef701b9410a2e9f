#pragma once
// Test images with an exact geometry: a wall of random overlapping rectangles defined in
// continuous coordinates, so a view through any homography is rendered directly (no resampling
// error), with 3x3 supersampling against aliasing.

#include <Eigen/Dense>
#include <random>
#include <vector>

#include "core/imaging/gray_image.h"

namespace cicerone::imaging::testing {

struct Rect {
  double x0, y0, x1, y1;
  int grey;
};

class SyntheticWall {
 public:
  SyntheticWall(double width, double height, int count, unsigned seed) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> ux(-50, width + 50), uy(-50, height + 50), size(6, 60);
    std::uniform_int_distribution<int> grey(20, 235);
    for (int i = 0; i < count; ++i) {
      const double x = ux(rng), y = uy(rng);
      rects_.push_back({x, y, x + size(rng), y + size(rng), grey(rng)});
    }
  }

  double greyAt(double x, double y) const {
    double g = 128.0;
    for (const auto& r : rects_)  // later rectangles cover earlier ones
      if (x >= r.x0 && x < r.x1 && y >= r.y0 && y < r.y1) g = r.grey;
    return g;
  }

  /// The view whose pixel p shows the wall point H_view_to_wall * p.
  GrayImage render(int width, int height, const Eigen::Matrix3d& viewToWall) const {
    GrayImage image;
    image.width = width;
    image.height = height;
    image.pixels.resize(std::size_t(width) * std::size_t(height));
    for (int y = 0; y < height; ++y)
      for (int x = 0; x < width; ++x) {
        double sum = 0.0;
        for (int sy = -1; sy <= 1; ++sy)
          for (int sx = -1; sx <= 1; ++sx) {
            const Eigen::Vector3d p = viewToWall * Eigen::Vector3d(x + sx / 3.0, y + sy / 3.0, 1.0);
            sum += greyAt(p.x() / p.z(), p.y() / p.z());
          }
        image.pixels[std::size_t(y) * std::size_t(width) + std::size_t(x)] =
            std::uint8_t(sum / 9.0 + 0.5);
      }
    return image;
  }

 private:
  std::vector<Rect> rects_;
};

inline GrayImage randomNoise(int width, int height, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_int_distribution<int> grey(0, 255);
  GrayImage image{width, height,
                  std::vector<std::uint8_t>(std::size_t(width) * std::size_t(height))};
  for (auto& p : image.pixels) p = std::uint8_t(grey(rng));
  return image;
}

/// Mean distance between the image's four corners mapped by H and by the reference.
inline double meanCornerError(const Eigen::Matrix3d& H, const Eigen::Matrix3d& reference, int width,
                              int height) {
  double sum = 0.0;
  for (const Eigen::Vector2d& c :
       {Eigen::Vector2d(0, 0), Eigen::Vector2d(width - 1, 0),
        Eigen::Vector2d(width - 1, height - 1), Eigen::Vector2d(0, height - 1)})
    sum +=
        ((H * c.homogeneous()).hnormalized() - (reference * c.homogeneous()).hnormalized()).norm();
  return sum / 4.0;
}

}  // namespace cicerone::imaging::testing
