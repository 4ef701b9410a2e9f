#include "core/export/occupancy_texture.h"

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "core/slam/map_writer.h"

namespace cicerone::exporting {

SceneTexture occupancyTexture(const slam::CompositeImage& map, int max_size) {
  SceneTexture texture;
  texture.name = "floor";
  // The map_server picture: first row the top, unknown cells the usual grey.
  slam::RosMapImage picture = slam::rosMapImage(map);
  if (picture.pixels.empty()) return texture;
  cv::Mat grey = cv::Mat(picture.height, picture.width, CV_8UC1, picture.pixels.data()).clone();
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
