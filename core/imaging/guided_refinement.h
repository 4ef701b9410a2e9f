#pragma once

#include <Eigen/Core>

#include "core/imaging/gray_image.h"
#include "core/imaging/homography_fit.h"

namespace cicerone::imaging {

/// Guided matching (Hartley & Zisserman §4.8): with a first homography known, the first image
/// is warped onto the second, so patches around its Harris corners look like the second image's
/// again whatever the change of viewpoint; each is located in the second image by normalised
/// cross-correlation in a small window (sub-pixel peak), and the homography is fitted again to
/// these correspondences. Scale-invariant keypoints are poorly localised at large scales; this
/// gives corner-accurate points for the final estimate.
struct GuidedRefinementOptions {
  bool enabled = true;
  int rounds = 2;
  int maxCorners = 2000;
  int patchRadius = 7;
  int searchRadius = 6;  // px around where the first homography puts each corner
  double minNcc = 0.85;
  double ransacThreshold = 2.0;
};

/// The refit, or valid = false when too few corners could be located.
HomographyFit refineByGuidedMatching(const GrayImage& from, const GrayImage& to,
                                     const Eigen::Matrix3d& H,
                                     const GuidedRefinementOptions& options = {});

}  // namespace cicerone::imaging
