#pragma once
// Internal to core/texturing: one image rectified onto a face at the overlap resolution.

#include <opencv2/core.hpp>

namespace cicerone::texturing {

struct CoarseView {
  cv::Rect rect;   ///< in the coarse grid's texels
  cv::Mat rgb;     ///< CV_32FC3
  cv::Mat grey;    ///< CV_32F
  cv::Mat weight;  ///< CV_32F, 0 where the image is not taken
  cv::Mat keep;    ///< CV_8U, 0 where the image disagrees with the others (an occluder)
};

}  // namespace cicerone::texturing
