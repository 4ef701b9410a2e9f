#pragma once

#include <Eigen/Core>
#include <optional>
#include <vector>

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

/// One image's Harris corners (sub-pixel) with their patches, zero-mean and unit-norm, one per
/// row: the NCC of two corners is then the dot product of their rows. Detected once per image
/// and matched against both neighbours of a sequence.
struct HarrisCorners {
  std::vector<Eigen::Vector2d> points;
  Eigen::MatrixXf patches;
  /// How much texture the image has: its mean absolute Sobel gradient, grey levels per px.
  double meanGradient = 0.0;
};

/// Corners of one image (only maxCorners, qualityLevel, minDistance, harrisK, patchRadius used).
HarrisCorners detectHarrisCorners(const GrayImage& image, const HarrisNccOptions& options = {});

/// Mutual best NCC matches between two corner sets (translationGuess, searchRadius and minNcc
/// used).
PointMatches matchHarrisCorners(const HarrisCorners& from, const HarrisCorners& to,
                                const HarrisNccOptions& options = {});

/// Both steps on a pair of images.
PointMatches matchHarrisNcc(const GrayImage& from, const GrayImage& to,
                            const HarrisNccOptions& options = {});

}  // namespace cicerone::imaging
