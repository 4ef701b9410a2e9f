#include "core/texturing/occluder_rejection.h"

#include <algorithm>
#include <opencv2/imgproc.hpp>

namespace cicerone::texturing {
namespace {

struct Sample {
  float value[3];
  float weight;
  int view;
};

/// Each image one vote (a weighted median lets two well-placed images that see the occluder
/// outvote three that see the wall).
float median(std::vector<Sample>& s, int channel) {
  const auto mid = s.begin() + std::ptrdiff_t(s.size() / 2);
  std::nth_element(s.begin(), mid, s.end(),
                   [channel](const Sample& a, const Sample& b) { return a.value[channel] < b.value[channel]; });
  return mid->value[channel];
}

}  // namespace

void rejectInconsistent(std::vector<CoarseView>& views, const std::vector<double>& gains, double abs_threshold,
                        double rel_threshold) {
  if (views.empty()) return;
  cv::Rect all = views.front().rect;
  for (const auto& v : views) all |= v.rect;
  for (auto& v : views) v.keep = cv::Mat(v.rect.size(), CV_8U, cv::Scalar(1));
  std::vector<Sample> samples;
  std::vector<cv::Mat> reject(views.size());
  for (size_t k = 0; k < views.size(); ++k) reject[k] = cv::Mat::zeros(views[k].rect.size(), CV_8U);
  for (int y = all.y; y < all.y + all.height; ++y) {
    for (int x = all.x; x < all.x + all.width; ++x) {
      samples.clear();
      for (size_t k = 0; k < views.size(); ++k) {
        const auto& v = views[k];
        if (!v.rect.contains({x, y})) continue;
        const float w = v.weight.at<float>(y - v.rect.y, x - v.rect.x);
        if (w <= 0.f) continue;
        const cv::Vec3f c = v.rgb.at<cv::Vec3f>(y - v.rect.y, x - v.rect.x) * float(gains[k]);
        samples.push_back({{c[0], c[1], c[2]}, w, int(k)});
      }
      if (samples.size() < 3) continue;
      float ref[3];
      for (int ch = 0; ch < 3; ++ch) ref[ch] = median(samples, ch);
      for (const auto& s : samples) {
        for (int ch = 0; ch < 3; ++ch) {
          const double limit = std::max(abs_threshold, rel_threshold * ref[ch]);
          if (std::abs(s.value[ch] - ref[ch]) > limit) {
            const auto& v = views[size_t(s.view)];
            reject[size_t(s.view)].at<std::uint8_t>(y - v.rect.y, x - v.rect.x) = 1;
            break;
          }
        }
      }
    }
  }
  const cv::Mat grow = cv::getStructuringElement(cv::MORPH_RECT, {5, 5});
  for (size_t k = 0; k < views.size(); ++k) {
    cv::dilate(reject[k], reject[k], grow);
    views[k].keep.setTo(0, reject[k]);
  }
}

}  // namespace cicerone::texturing
