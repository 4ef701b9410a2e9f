#include "core/export/occupancy_texture.h"

#include <algorithm>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

namespace cicerone::exporting {

SceneTexture occupancyTexture(const slam::CompositeImage& map, int max_size) {
  SceneTexture texture;
  texture.name = "floor";
  if (map.width <= 0 || map.height <= 0 || !map.pixels ||
      map.pixels->size() < static_cast<std::size_t>(map.width) * map.height)
    return texture;
  // The map's rows go from the lowest y up; a picture's first row is its top.
  cv::Mat grey(map.height, map.width, CV_8UC1);
  for (int r = 0; r < map.height; ++r) {
    const std::uint8_t* src = map.pixels->data() + static_cast<std::size_t>(r) * map.width;
    std::uint8_t* dst = grey.ptr<std::uint8_t>(map.height - 1 - r);
    std::transform(src, src + map.width, dst, [](std::uint8_t v) {
      return v == slam::SubmapImage::kUnknownPixel ? kUnknownGrey : v;
    });
  }
  const int longest = std::max(map.width, map.height);
  if (max_size > 0 && longest > max_size) {
    const double k = static_cast<double>(max_size) / longest;
    cv::Mat small;
    cv::resize(grey, small, cv::Size(), k, k, cv::INTER_AREA);
    grey = small;
  }
  cv::imencode(".png", grey, texture.png);
  texture.width = grey.cols;
  texture.height = grey.rows;
  return texture;
}

}  // namespace cicerone::exporting
