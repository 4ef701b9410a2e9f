#include "core/imaging/feature_matcher.h"

#include <opencv2/features2d.hpp>
#include <vector>

#include "core/imaging/cv_image_view.h"

namespace cicerone::imaging {
namespace {

cv::Ptr<cv::Feature2D> makeDetector(FeatureKind kind, const FeatureMatchOptions& o) {
  switch (kind) {
    case FeatureKind::kSift:
      return cv::SIFT::create(o.maxFeatures);
    case FeatureKind::kAkaze:
      return cv::AKAZE::create();
    case FeatureKind::kOrb:
      return cv::ORB::create(o.maxFeatures);
  }
  return cv::SIFT::create(o.maxFeatures);
}

}  // namespace

PointMatches matchFeatures(const GrayImage& from, const GrayImage& to, FeatureKind kind,
                           const FeatureMatchOptions& options) {
  PointMatches matches;
  // Below this the detectors' scale pyramids have nothing to work on (and AKAZE can throw).
  constexpr int kMinSide = 16;
  if (from.empty() || to.empty() || from.width < kMinSide || from.height < kMinSide ||
      to.width < kMinSide || to.height < kMinSide)
    return matches;
  try {
    const cv::Ptr<cv::Feature2D> detector = makeDetector(kind, options);
    std::vector<cv::KeyPoint> keysA, keysB;
    cv::Mat descA, descB;
    detector->detectAndCompute(cvView(from), cv::noArray(), keysA, descA);
    detector->detectAndCompute(cvView(to), cv::noArray(), keysB, descB);
    matches.featuresFrom = int(keysA.size());
    matches.featuresTo = int(keysB.size());
    if (keysA.size() < 2 || keysB.size() < 2) return matches;
    const int norm = kind == FeatureKind::kSift ? cv::NORM_L2 : cv::NORM_HAMMING;
    cv::BFMatcher matcher(norm);
    std::vector<std::vector<cv::DMatch>> knn;
    matcher.knnMatch(descA, descB, knn, 2);
    for (const auto& pair : knn) {
      if (pair.size() < 2 || pair[0].distance >= options.ratio * pair[1].distance) continue;
      const cv::Point2f& p = keysA[std::size_t(pair[0].queryIdx)].pt;
      const cv::Point2f& q = keysB[std::size_t(pair[0].trainIdx)].pt;
      matches.from.emplace_back(p.x, p.y);
      matches.to.emplace_back(q.x, q.y);
    }
  } catch (const cv::Exception&) {
    return PointMatches{};
  }
  return matches;
}

}  // namespace cicerone::imaging
