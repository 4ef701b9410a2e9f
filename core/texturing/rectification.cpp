#include "core/texturing/rectification.h"

#include <opencv2/imgproc.hpp>

namespace cicerone::texturing {

cv::Mat rectify(const FaceView& v, const sensors::RgbImage& image) {
  Eigen::Matrix3d shift = Eigen::Matrix3d::Identity();
  shift(0, 2) = v.j0;
  shift(1, 2) = v.i0;
  const Eigen::Matrix3d H = v.H * shift;
  cv::Mat m(3, 3, CV_64F);
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) m.at<double>(r, c) = H(r, c);
  const cv::Mat rgb(image.height, image.width, CV_8UC3, const_cast<std::uint8_t*>(image.pixels.data()));
  cv::Mat out;
  cv::warpPerspective(rgb, out, m, cv::Size(v.j1 - v.j0, v.i1 - v.i0), cv::INTER_LINEAR | cv::WARP_INVERSE_MAP,
                      cv::BORDER_CONSTANT);
  return out;
}

}  // namespace cicerone::texturing
