#pragma once

#include <Eigen/Core>
#include <optional>

#include "core/imaging/gray_image.h"
#include "core/imaging/point_matches.h"

namespace cicerone::imaging {

/// The museum method's matcher (paper §4.2): Harris corners in both images, each corner of the
/// first paired with the corner of the second whose surrounding patch has the highest normalised
/// cross-correlation, kept only when the choice is mutual and the correlation high. Suits small
/// steps between images; not invariant to rotation or scale.
struct HarrisNccOptions {
  int maxCorners = 1500;
  double qualityLevel = 0.005;  // of the strongest Harris response
  double minDistance = 6.0;     // px between corners (non-maximum suppression)
  double harrisK = 0.04;
  int patchRadius = 7;  // patches are (2r+1)^2 px
  double minNcc = 0.8;
  /// Where corners of the first image are expected in the second, (to - from), if known
  /// (e.g. from odometry); with a search radius, only corners that near are compared.
  std::optional<Eigen::Vector2d> translationGuess;
  double searchRadius = 0.0;  // px; 0 compares every corner with every corner
};

PointMatches matchHarrisNcc(const GrayImage& from, const GrayImage& to,
                            const HarrisNccOptions& options = {});

}  // namespace cicerone::imaging
