#include "core/imaging/harris_ncc_matcher.h"

#include <Eigen/Dense>
#include <opencv2/imgproc.hpp>
#include <vector>

#include "core/imaging/cv_image_view.h"

namespace cicerone::imaging {
namespace {

struct Corners {
  std::vector<Eigen::Vector2d> points;
  Eigen::MatrixXf patches;  // one zero-mean, unit-norm patch per row: NCC is then a dot product
};

Corners detectCorners(const GrayImage& image, const HarrisNccOptions& o) {
  Corners corners;
  const int r = o.patchRadius;
  if (image.width < 2 * r + 3 || image.height < 2 * r + 3) return corners;
  const cv::Mat gray = cvView(image);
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

}  // namespace

PointMatches matchHarrisNcc(const GrayImage& from, const GrayImage& to,
                            const HarrisNccOptions& options) {
  PointMatches matches;
  if (from.empty() || to.empty()) return matches;
  Corners a, b;
  try {
    a = detectCorners(from, options);
    b = detectCorners(to, options);
  } catch (const cv::Exception&) {
    return matches;
  }
  matches.featuresFrom = int(a.points.size());
  matches.featuresTo = int(b.points.size());
  if (a.points.empty() || b.points.empty()) return matches;
  // Every NCC at once: one matrix product of the normalised patches.
  Eigen::MatrixXf score = a.patches * b.patches.transpose();
  if (options.searchRadius > 0.0) {
    const Eigen::Vector2d guess = options.translationGuess.value_or(Eigen::Vector2d::Zero());
    for (Eigen::Index i = 0; i < score.rows(); ++i)
      for (Eigen::Index j = 0; j < score.cols(); ++j)
        if ((b.points[std::size_t(j)] - a.points[std::size_t(i)] - guess).norm() >
            options.searchRadius)
          score(i, j) = -1.0f;
  }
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
