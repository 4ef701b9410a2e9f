#pragma once
// Internal to core/imaging: OpenCV views of the plain image type. Not for other modules.

#include <opencv2/core.hpp>

#include "core/imaging/gray_image.h"

namespace cicerone::imaging {

/// A CV_8UC1 header over the image's pixels (no copy; valid while the image lives, read only).
inline cv::Mat cvView(const GrayImage& image) {
  return cv::Mat(image.height, image.width, CV_8UC1,
                 const_cast<std::uint8_t*>(image.pixels.data()));
}

}  // namespace cicerone::imaging
