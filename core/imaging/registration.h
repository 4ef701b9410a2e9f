#pragma once

#include <Eigen/Core>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/common/result.h"
#include "core/imaging/feature_matcher.h"
#include "core/imaging/gray_image.h"
#include "core/imaging/guided_refinement.h"
#include "core/imaging/harris_ncc_matcher.h"
#include "core/imaging/homography_fit.h"

namespace cicerone::imaging {

/// kAuto tries every method and keeps the best by measured inlier quality.
enum class RegistrationMethod { kAuto, kHarrisNcc, kSift, kAkaze, kOrb };

std::string_view methodName(RegistrationMethod method);  // "auto", "harris", "sift", ...
std::optional<RegistrationMethod> parseMethod(std::string_view name);

struct RegistrationOptions {
  RegistrationMethod method = RegistrationMethod::kAuto;
  HarrisNccOptions harris;
  FeatureMatchOptions features;
  HomographyFitOptions fit;
  /// Applied to the chosen attempt: its homography refitted to corners located by NCC.
  GuidedRefinementOptions guided;
  /// A result is trustworthy with at least this many inliers, making at least this share of
  /// the putative matches, and a homography that does not fold or squash the image.
  int minInliers = 15;
  double minInlierRatio = 0.1;
};

/// What one method gave for a pair.
struct RegistrationAttempt {
  RegistrationMethod method = RegistrationMethod::kHarrisNcc;
  Eigen::Matrix3d H = Eigen::Matrix3d::Identity();  // pixel coordinates of "from" to "to", H(2,2)=1
  int matches = 0;                                  // putative matches before RANSAC
  int inliers = 0;
  double rmsError = 0.0;  // px, transfer error over the inliers
  bool trustworthy = false;
  std::string reason;  // why not trustworthy (empty when it is)
  double seconds = 0.0;

  /// The ranking among trustworthy attempts: many inliers, small error.
  double quality() const { return trustworthy ? double(inliers) / (1.0 + rmsError) : 0.0; }
};

/// The chosen attempt, every attempt made (one unless kAuto), and the translation of the image
/// centre that H implies (for the robot's sideways steps, x is the horizontal shift in px).
struct PairRegistration : RegistrationAttempt {
  Eigen::Vector2d translation = Eigen::Vector2d::Zero();
  /// True when guided matching refined the chosen method's homography (then H, inliers and
  /// rmsError are those of the refit; the method's own figures stay in attempts).
  bool guided = false;
  std::vector<RegistrationAttempt> attempts;
  double totalSeconds = 0.0;
};

/// One method's attempt from its putative matches: the robust fit and the trust checks (no
/// timing; seconds = 0).
RegistrationAttempt judgeMatches(RegistrationMethod method, const PointMatches& matches,
                                 const GrayImage& from, const GrayImage& to,
                                 const RegistrationOptions& options = {});

/// One method (not kAuto) on a pair: its matches, then judgeMatches, timed.
RegistrationAttempt attemptMethod(RegistrationMethod method, const GrayImage& from,
                                  const GrayImage& to, const RegistrationOptions& options = {});

/// The chosen attempt made final: the guided refit when enabled and trustworthy, and the
/// translation of the image centre (attempts and totalSeconds left empty).
PairRegistration finishRegistration(const RegistrationAttempt& chosen, const GrayImage& from,
                                    const GrayImage& to, const RegistrationOptions& options = {});

/// Registers `from` to `to`. Fails only on unusable input (an empty image); a pair that cannot
/// be registered gives a result with trustworthy = false and the reason, never a confident
/// wrong homography.
Result<PairRegistration> registerPair(const GrayImage& from, const GrayImage& to,
                                      const RegistrationOptions& options = {});

}  // namespace cicerone::imaging
