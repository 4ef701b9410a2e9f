#pragma once

#include <Eigen/Core>
#include <vector>

#include "core/imaging/point_matches.h"

namespace cicerone::imaging {

struct HomographyFitOptions {
  double ransacThreshold = 3.0;  // px: a match farther than this from the model is an outlier
  int ransacIterations = 4000;
  double ransacConfidence = 0.999;
};

/// A homography fitted robustly to matches: RANSAC picks the inliers, a normalised DLT (linear
/// least squares over all inliers) gives the estimate, Levenberg-Marquardt on the inliers'
/// reprojection error refines it, and the inliers are re-selected once with the refined model.
struct HomographyFit {
  bool valid = false;  // false when fewer than 4 matches or a degenerate configuration
  Eigen::Matrix3d H = Eigen::Matrix3d::Identity();  // maps "from" to "to", H(2,2) = 1
  std::vector<bool> inlier;                         // per match
  int inliers = 0;
  double rmsError = 0.0;  // px, over the inliers
};

HomographyFit fitHomography(const PointMatches& matches, const HomographyFitOptions& options = {});

/// The linear least-squares homography (DLT with Hartley normalisation) through the given
/// correspondences (at least 4). Exposed for tests.
Eigen::Matrix3d homographyDlt(const std::vector<Eigen::Vector2d>& from,
                              const std::vector<Eigen::Vector2d>& to);

/// Levenberg-Marquardt refinement of H on the transfer error from -> to; returns the refined H.
Eigen::Matrix3d refineHomography(const Eigen::Matrix3d& H, const std::vector<Eigen::Vector2d>& from,
                                 const std::vector<Eigen::Vector2d>& to);

/// x mapped by H (homogeneous division).
Eigen::Vector2d applyHomography(const Eigen::Matrix3d& H, const Eigen::Vector2d& x);

}  // namespace cicerone::imaging
