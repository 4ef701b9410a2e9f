#include "core/imaging/harris_ncc_matcher.h"

#include <Eigen/Dense>
#include <algorithm>
#include <opencv2/imgproc.hpp>
#include <vector>

#include "core/imaging/cv_image_view.h"

namespace cicerone::imaging {
namespace {

double meanAbsoluteGradient(const cv::Mat& gray) {
  cv::Mat gx, gy;
  cv::Sobel(gray, gx, CV_16S, 1, 0);
  cv::Sobel(gray, gy, CV_16S, 0, 1);
  // Sobel's 3x3 kernel weighs the difference by 8 (2 px apart, weights 1-2-1).
  return (cv::mean(cv::abs(gx))[0] + cv::mean(cv::abs(gy))[0]) / 8.0;
}

HarrisCorners detect(const GrayImage& image, const HarrisNccOptions& o) {
  HarrisCorners corners;
  const int r = o.patchRadius;
  if (image.width < 2 * r + 3 || image.height < 2 * r + 3) return corners;
  const cv::Mat gray = cvView(image);
  corners.meanGradient = meanAbsoluteGradient(gray);
  std::vector<cv::Point2f> found;
  // Keep corners whose patch lies inside the image: mask out a border of r + 1 px.
  cv::Mat mask = cv::Mat::zeros(gray.size(), CV_8UC1);
  mask(cv::Rect(r + 1, r + 1, gray.cols - 2 * r - 2, gray.rows - 2 * r - 2)).setTo(255);
  cv::goodFeaturesToTrack(gray, found, o.maxCorners, o.qualityLevel, o.minDistance, mask, 3,
                          /*useHarrisDetector=*/true, o.harrisK);
  if (found.empty()) return corners;
  cv::cornerSubPix(gray, found, cv::Size(4, 4), cv::Size(-1, -1),
                   cv::TermCriteria(cv::TermCriteria::COUNT + cv::TermCriteria::EPS, 20, 0.01));
  cv::Mat grayF;
  gray.convertTo(grayF, CV_32F);
  const int side = 2 * r + 1;
  std::vector<Eigen::VectorXf> rows;
  for (const auto& c : found) {
    // Sub-pixel refinement can push a corner to the border: keep the patch inside.
    if (c.x < r + 1 || c.y < r + 1 || c.x > gray.cols - r - 2 || c.y > gray.rows - r - 2) continue;
    cv::Mat patch;
    cv::getRectSubPix(grayF, cv::Size(side, side), c, patch, CV_32F);
    Eigen::VectorXf v(side * side);
    for (int y = 0; y < side; ++y)
      for (int x = 0; x < side; ++x) v(y * side + x) = patch.at<float>(y, x);
    v.array() -= v.mean();
    const float norm = v.norm();
    if (norm < 1e-3f * float(side)) continue;  // a flat patch correlates with anything
    rows.push_back(v / norm);
    corners.points.emplace_back(c.x, c.y);
  }
  corners.patches.resize(Eigen::Index(rows.size()), side * side);
  for (std::size_t i = 0; i < rows.size(); ++i)
    corners.patches.row(Eigen::Index(i)) = rows[i].transpose();
  return corners;
}

// Scores of every corner of a with every corner of b; -1 where b's corner lies outside the
// search window. With a window, only the pairs inside it are correlated (b sorted by x).
Eigen::MatrixXf scores(const HarrisCorners& a, const HarrisCorners& b, const HarrisNccOptions& o) {
  if (o.searchRadius <= 0.0) return a.patches * b.patches.transpose();
  const Eigen::Vector2d guess = o.translationGuess.value_or(Eigen::Vector2d::Zero());
  Eigen::MatrixXf score = Eigen::MatrixXf::Constant(a.patches.rows(), b.patches.rows(), -1.0f);
  std::vector<std::size_t> byX(b.points.size());
  for (std::size_t j = 0; j < byX.size(); ++j) byX[j] = j;
  std::sort(byX.begin(), byX.end(),
            [&](std::size_t l, std::size_t r) { return b.points[l].x() < b.points[r].x(); });
  for (std::size_t i = 0; i < a.points.size(); ++i) {
    const Eigen::Vector2d expected = a.points[i] + guess;
    auto it = std::lower_bound(byX.begin(), byX.end(), expected.x() - o.searchRadius,
                               [&](std::size_t j, double x) { return b.points[j].x() < x; });
    for (; it != byX.end() && b.points[*it].x() <= expected.x() + o.searchRadius; ++it)
      if ((b.points[*it] - expected).norm() <= o.searchRadius)
        score(Eigen::Index(i), Eigen::Index(*it)) =
            a.patches.row(Eigen::Index(i)).dot(b.patches.row(Eigen::Index(*it)));
  }
  return score;
}

}  // namespace

HarrisCorners detectHarrisCorners(const GrayImage& image, const HarrisNccOptions& options) {
  if (image.empty()) return {};
  try {
    return detect(image, options);
  } catch (const cv::Exception&) {
    return {};
  }
}

PointMatches matchHarrisNcc(const GrayImage& from, const GrayImage& to,
                            const HarrisNccOptions& options) {
  if (from.empty() || to.empty()) return {};
  return matchHarrisCorners(detectHarrisCorners(from, options), detectHarrisCorners(to, options),
                            options);
}

PointMatches matchHarrisCorners(const HarrisCorners& a, const HarrisCorners& b,
                                const HarrisNccOptions& options) {
  PointMatches matches;
  matches.featuresFrom = int(a.points.size());
  matches.featuresTo = int(b.points.size());
  if (a.points.empty() || b.points.empty()) return matches;
  // Every NCC at once: one matrix product of the normalised patches (or those in the window).
  Eigen::MatrixXf score = scores(a, b, options);
  Eigen::VectorXi bestOfB(score.cols());
  for (Eigen::Index j = 0; j < score.cols(); ++j) score.col(j).maxCoeff(&bestOfB(j));
  for (Eigen::Index i = 0; i < score.rows(); ++i) {
    Eigen::Index j = 0;
    const float best = score.row(i).maxCoeff(&j);
    if (best < options.minNcc || bestOfB(j) != i) continue;  // weak or not mutual
    matches.from.push_back(a.points[std::size_t(i)]);
    matches.to.push_back(b.points[std::size_t(j)]);
  }
  return matches;
}

}  // namespace cicerone::imaging
