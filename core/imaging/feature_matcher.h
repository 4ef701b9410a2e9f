#pragma once

#include "core/imaging/gray_image.h"
#include "core/imaging/point_matches.h"

namespace cicerone::imaging {

/// Scale- and rotation-invariant features of OpenCV's features2d, for large changes of viewpoint.
enum class FeatureKind { kSift, kAkaze, kOrb };

struct FeatureMatchOptions {
  int maxFeatures = 4000;  // SIFT and ORB keep the strongest this many; AKAZE has no cap
  double ratio = 0.75;     // Lowe's ratio test: best match clearly better than the second
};

/// Keypoints and descriptors in both images, brute-force nearest neighbours (L2 for SIFT,
/// Hamming for the binary AKAZE and ORB descriptors), kept when they pass the ratio test.
PointMatches matchFeatures(const GrayImage& from, const GrayImage& to, FeatureKind kind,
                           const FeatureMatchOptions& options = {});

}  // namespace cicerone::imaging
