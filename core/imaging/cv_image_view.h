#pragma once
// Internal to core/imaging: OpenCV views of the plain image type. Not for other modules.

#include <Eigen/Core>
#include <opencv2/core.hpp>

#include "core/imaging/gray_image.h"

namespace cicerone::imaging {

/// A CV_8UC1 header over the image's pixels (no copy; valid while the image lives, read only).
inline cv::Mat cvView(const GrayImage& image) {
  return cv::Mat(image.height, image.width, CV_8UC1,
                 const_cast<std::uint8_t*>(image.pixels.data()));
}

/// A homography as OpenCV takes it (CV_64F, 3×3).
inline cv::Mat cvMatrix(const Eigen::Matrix3d& H) {
  cv::Mat m(3, 3, CV_64F);
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) m.at<double>(r, c) = H(r, c);
  return m;
}

}  // namespace cicerone::imaging
