#pragma once

#include <Eigen/Core>
#include <optional>
#include <vector>

#include "core/common/result.h"
#include "core/imaging/gray_image.h"
#include "core/imaging/registration.h"

namespace cicerone::imaging {

/// How a pair of consecutive images was aligned.
enum class PairSource {
  kHarrisNcc,       // Harris + NCC (windowed around the prior when there is one)
  kFallback,        // an invariant feature method (registration.method says which)
  kMedianOfTravel,  // no method was trusted: the median pixels-per-metre times the pair's travel
  kFailed,          // nothing to align it with
};

/// What is known of the robot's motion between the images (everything optional).
struct SequenceMotion {
  /// Per pair (n - 1 values): the robot's travel along the wall from image i to image i + 1, m
  /// (odometry or SLAM). Empty when unknown.
  std::vector<double> travel;
  /// The image shift (to - from, px) per metre of travel: fx / the camera's distance to the
  /// wall, signed (x > 0 for a camera looking right of a robot moving forward, where the wall
  /// content moves right in the image). With travel, it gives every pair its prior translation.
  std::optional<Eigen::Vector2d> pixelsPerMetre;
  /// Per pair (n - 1 values): the translation (px) the poses predict, when they are better known
  /// than a travel along a straight wall (a robot that turns between images). Each pair's
  /// prior then, instead of pixelsPerMetre * travel; the median rule still uses the travel.
  std::vector<Eigen::Vector2d> priors;
};

/// The fast path for an ordered image sequence taken along a wall (paper §4.2).
struct SequenceOptions {
  /// kAuto: Harris + NCC first, the fallbacks for the pairs where it fails. Any other method is
  /// used alone on every pair. Its guided refit applies to every accepted pair.
  RegistrationOptions registration;
  int threads = 2;
  /// Harris + NCC compares only corners this near where the prior translation puts them (px).
  double searchRadius = 40.0;
  /// A trustworthy attempt with this many inliers and this RMS error ends the search (Harris +
  /// NCC usually is one); otherwise the next method is tried, and the trustworthy attempt with
  /// the best inlier quality (inliers / (1 + RMS)) wins.
  int acceptInliers = 30;
  double acceptRms = 1.5;  // px; real photographs give 1-1.5 before the guided refit
  /// Tried in order for the pairs Harris + NCC does not register well enough.
  std::vector<RegistrationMethod> fallbacks{RegistrationMethod::kOrb, RegistrationMethod::kSift,
                                            RegistrationMethod::kAkaze};
  /// With an odometry prior, a fallback result farther than this from it (px) is rejected.
  double priorTolerance = 60.0;
  /// A pair with an image whose mean absolute gradient (grey levels per px) is below this is
  /// textureless: no method is tried on it, it goes to the median rule.
  double minMeanGradient = 1.5;
  bool alignTexturelessByMedian = true;
  /// The median rule only for textureless pairs; a textured pair that no method registers then
  /// stays kFailed (without odometry it more likely does not overlap at all).
  bool medianOnlyForTextureless = false;
  /// Each pair's homography replaced by the pure translation of the image centre (the paper's
  /// alignment by horizontal translation; a chain of 100+ full homographies drifts in
  /// perspective).
  bool translationOnly = false;
};

struct SequencePair {
  /// H maps image i to image i + 1. For the median rule H is that shift, with no matches or
  /// inliers, and trustworthy stays false (no method vouches for it; attempts says what failed).
  PairRegistration registration;
  PairSource source = PairSource::kFailed;
  std::optional<Eigen::Vector2d> prior;  // the prior translation used, px
  bool textureless = false;              // an image of the pair is below minMeanGradient
};

struct SequenceRegistration {
  std::vector<SequencePair> pairs;  // pair i: image i to image i + 1
  /// Median over the registered pairs of translation / travel (px per metre), or of the
  /// translations themselves when the travel is unknown; what the median rule used.
  std::optional<Eigen::Vector2d> medianPixelsPerMetre;
  std::optional<Eigen::Vector2d> medianTranslation;
  std::vector<int> alignedByMedian;  // pair indices
  double detectSeconds = 0.0;        // corner detection, all images
  double seconds = 0.0;              // the whole registration

  std::vector<Eigen::Matrix3d> homographies() const;
  int count(PairSource source) const;
  bool complete() const { return count(PairSource::kFailed) == 0; }
};

/// Registers images[i] to images[i + 1] for every i: corners detected once per image, pairs on
/// `threads` threads (OpenCV's own threading off meanwhile), textureless pairs by the median
/// rule. Fails only on bad input (fewer than two images, an empty image, a travel list of the
/// wrong length); a pair that nothing aligns is kFailed, not an error.
Result<SequenceRegistration> registerSequence(const std::vector<GrayImage>& images,
                                              const SequenceMotion& motion = {},
                                              const SequenceOptions& options = {});

/// One pair of a set of images to register: `from` to `to` (indices), with the translation
/// expected of it (px) when known.
struct PairRequest {
  int from = 0, to = 0;
  std::optional<Eigen::Vector2d> prior;
};

/// Any pairs of a set of images, not only consecutive ones (a mosaic closes its chain over
/// longer baselines that way): corners detected once per image used, pairs on `threads`
/// threads, each like a pair of registerSequence with its prior taken as the odometry's. No
/// median rule: a pair that nothing aligns is kFailed. Fails only on bad input (an index out
/// of range, an empty image used).
Result<std::vector<SequencePair>> registerPairs(const std::vector<GrayImage>& images,
                                                const std::vector<PairRequest>& requests,
                                                const SequenceOptions& options = {});

}  // namespace cicerone::imaging
