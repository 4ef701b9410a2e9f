#include "core/export/occupancy_export.h"

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include "core/slam/map_writer.h"

namespace cicerone::exporting {

Status writeOccupancyPng(const slam::CompositeImage& image, const std::string& path) {
  slam::RosMapImage map = slam::rosMapImage(image);
  if (map.pixels.empty()) return Error{"cannot write " + path + ": the occupancy map is empty"};
  const cv::Mat mat(map.height, map.width, CV_8UC1, map.pixels.data());
  try {
    if (!cv::imwrite(path, mat)) return Error{"cannot write " + path};
  } catch (const cv::Exception& e) {
    return Error{"cannot write " + path + ": " + e.what()};
  }
  return Ok{};
}

Status writeOccupancyPgmYaml(const slam::CompositeImage& image, const std::string& pgm_path) {
  return slam::writePgmYaml(slam::rosMapImage(image), pgm_path);
}

}  // namespace cicerone::exporting
