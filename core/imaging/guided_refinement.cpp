#include "core/imaging/guided_refinement.h"

#include <Eigen/Dense>
#include <opencv2/imgproc.hpp>
#include <vector>

#include "core/imaging/cv_image_view.h"

namespace cicerone::imaging {
namespace {

// Offset of a peak from three samples of a parabola through them (in [-0.5, 0.5]).
double parabolaPeak(float left, float centre, float right) {
  const double denominator = double(left) - 2.0 * centre + right;
  if (std::abs(denominator) < 1e-9) return 0.0;
  return std::clamp(0.5 * (double(left) - right) / denominator, -0.5, 0.5);
}

}  // namespace

HomographyFit refineByGuidedMatching(const GrayImage& from, const GrayImage& to,
                                     const Eigen::Matrix3d& H, const GuidedRefinementOptions& o) {
  HomographyFit none;
  const int r = o.patchRadius, s = o.searchRadius;
  if (from.empty() || to.empty() || to.width < 2 * (r + s) + 3 || to.height < 2 * (r + s) + 3)
    return none;
  try {
    const cv::Mat target = cvView(to);
    const cv::Mat M = cvMatrix(H);
    cv::Mat warped, valid;
    cv::warpPerspective(cvView(from), warped, M, target.size(), cv::INTER_LINEAR,
                        cv::BORDER_CONSTANT);
    // Corners only where the warped image has content all around the patch (not on its edge).
    cv::warpPerspective(cv::Mat(from.height, from.width, CV_8UC1, cv::Scalar(255)), valid, M,
                        target.size(), cv::INTER_NEAREST, cv::BORDER_CONSTANT);
    cv::erode(
        valid, valid,
        cv::getStructuringElement(cv::MORPH_RECT, cv::Size(2 * (r + s) + 3, 2 * (r + s) + 3)));
    std::vector<cv::Point2f> corners;
    cv::goodFeaturesToTrack(warped, corners, o.maxCorners, 0.005, 6.0, valid, 3, true, 0.04);
    const Eigen::Matrix3d Hinv = H.inverse();
    PointMatches matches;
    const int side = 2 * r + 1, window = 2 * (r + s) + 1;
    for (const auto& c : corners) {
      const int x = int(std::lround(c.x)), y = int(std::lround(c.y));
      if (x - r - s < 0 || y - r - s < 0 || x + r + s >= target.cols || y + r + s >= target.rows)
        continue;
      const cv::Mat patch = warped(cv::Rect(x - r, y - r, side, side));
      const cv::Mat area = target(cv::Rect(x - r - s, y - r - s, window, window));
      cv::Mat score;
      cv::matchTemplate(area, patch, score, cv::TM_CCOEFF_NORMED);
      double best = 0.0;
      cv::Point at;
      cv::minMaxLoc(score, nullptr, &best, nullptr, &at);
      // A peak on the window's edge may lie outside it: not located.
      if (best < o.minNcc || at.x == 0 || at.y == 0 || at.x == score.cols - 1 ||
          at.y == score.rows - 1)
        continue;
      const double dx = parabolaPeak(score.at<float>(at.y, at.x - 1), score.at<float>(at.y, at.x),
                                     score.at<float>(at.y, at.x + 1));
      const double dy = parabolaPeak(score.at<float>(at.y - 1, at.x), score.at<float>(at.y, at.x),
                                     score.at<float>(at.y + 1, at.x));
      // The patch centre (x, y) of the warped image is exactly the point Hinv * (x, y) of "from".
      matches.from.push_back(applyHomography(Hinv, Eigen::Vector2d(x, y)));
      matches.to.emplace_back(x + (at.x - s) + dx, y + (at.y - s) + dy);
    }
    matches.featuresFrom = int(corners.size());
    matches.featuresTo = int(corners.size());
    HomographyFitOptions fitOptions;
    fitOptions.ransacThreshold = o.ransacThreshold;
    return fitHomography(matches, fitOptions);
  } catch (const cv::Exception&) {
    return none;
  }
}

}  // namespace cicerone::imaging
