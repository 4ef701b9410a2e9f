#include "core/imaging/registration.h"

#include <Eigen/Dense>
#include <array>
#include <chrono>
#include <cmath>

namespace cicerone::imaging {
namespace {

using Clock = std::chrono::steady_clock;

constexpr std::array kNames{std::pair{RegistrationMethod::kAuto, std::string_view("auto")},
                            std::pair{RegistrationMethod::kHarrisNcc, std::string_view("harris")},
                            std::pair{RegistrationMethod::kSift, std::string_view("sift")},
                            std::pair{RegistrationMethod::kAkaze, std::string_view("akaze")},
                            std::pair{RegistrationMethod::kOrb, std::string_view("orb")}};

std::array<Eigen::Vector2d, 4> imageCorners(const GrayImage& image) {
  const double w = image.width - 1.0, h = image.height - 1.0;
  return {Eigen::Vector2d(0, 0), Eigen::Vector2d(w, 0), Eigen::Vector2d(w, h),
          Eigen::Vector2d(0, h)};
}

double signedArea(const std::array<Eigen::Vector2d, 4>& q) {
  double a = 0.0;
  for (int i = 0; i < 4; ++i) {
    const auto& p = q[std::size_t(i)];
    const auto& n = q[std::size_t((i + 1) % 4)];
    a += p.x() * n.y() - n.x() * p.y();
  }
  return 0.5 * a;
}

// Empty when H is a plausible image-to-image mapping; otherwise why not.
std::string implausibility(const Eigen::Matrix3d& H, const GrayImage& from, const GrayImage& to) {
  const auto corners = imageCorners(from);
  std::array<Eigen::Vector2d, 4> mapped;
  for (std::size_t i = 0; i < 4; ++i) {
    const Eigen::Vector3d y = H * corners[i].homogeneous();
    if (y.z() <= 1e-9) return "the homography sends part of the image to infinity";
    mapped[i] = y.hnormalized();
  }
  // Convex and not mirrored: every turn of the mapped outline goes the same way as the original.
  const double sign = signedArea(corners) > 0 ? 1.0 : -1.0;
  for (std::size_t i = 0; i < 4; ++i) {
    const Eigen::Vector2d e1 = mapped[(i + 1) % 4] - mapped[i];
    const Eigen::Vector2d e2 = mapped[(i + 2) % 4] - mapped[(i + 1) % 4];
    if (sign * (e1.x() * e2.y() - e1.y() * e2.x()) <= 0) return "the homography folds the image";
  }
  const double ratio = std::abs(signedArea(mapped) / signedArea(corners));
  if (ratio < 1.0 / 50.0 || ratio > 50.0)
    return "the homography changes the area more than 50 times";
  // Some of the mapped outline must fall on the second image.
  Eigen::Vector2d lo = mapped[0], hi = mapped[0];
  for (const auto& m : mapped) {
    lo = lo.cwiseMin(m);
    hi = hi.cwiseMax(m);
  }
  if (hi.x() < 0 || hi.y() < 0 || lo.x() > to.width - 1.0 || lo.y() > to.height - 1.0)
    return "the images do not overlap";
  return {};
}

PointMatches matchesOf(RegistrationMethod method, const GrayImage& from, const GrayImage& to,
                       const RegistrationOptions& options) {
  switch (method) {
    case RegistrationMethod::kHarrisNcc:
      return matchHarrisNcc(from, to, options.harris);
    case RegistrationMethod::kSift:
      return matchFeatures(from, to, FeatureKind::kSift, options.features);
    case RegistrationMethod::kAkaze:
      return matchFeatures(from, to, FeatureKind::kAkaze, options.features);
    case RegistrationMethod::kOrb:
      return matchFeatures(from, to, FeatureKind::kOrb, options.features);
    case RegistrationMethod::kAuto:
      break;
  }
  return {};
}

}  // namespace

std::string_view methodName(RegistrationMethod method) {
  for (const auto& [m, name] : kNames)
    if (m == method) return name;
  return "?";
}

std::optional<RegistrationMethod> parseMethod(std::string_view name) {
  for (const auto& [m, n] : kNames)
    if (n == name) return m;
  return std::nullopt;
}

RegistrationAttempt judgeMatches(RegistrationMethod method, const PointMatches& matches,
                                 const GrayImage& from, const GrayImage& to,
                                 const RegistrationOptions& options) {
  RegistrationAttempt result;
  result.method = method;
  result.matches = int(matches.size());
  const HomographyFit fit = fitHomography(matches, options.fit);
  if (!fit.valid) {
    result.reason = "no homography: " + std::to_string(matches.size()) + " putative matches (" +
                    std::to_string(matches.featuresFrom) + " and " +
                    std::to_string(matches.featuresTo) + " features)";
    return result;
  }
  result.H = fit.H;
  result.inliers = fit.inliers;
  result.rmsError = fit.rmsError;
  if (fit.inliers < options.minInliers) {
    result.reason = "only " + std::to_string(fit.inliers) + " inliers (need " +
                    std::to_string(options.minInliers) + ")";
  } else if (double(fit.inliers) < options.minInlierRatio * double(matches.size())) {
    result.reason = "only " + std::to_string(fit.inliers) + " of " +
                    std::to_string(matches.size()) + " matches agree";
  } else {
    result.reason = implausibility(fit.H, from, to);
  }
  result.trustworthy = result.reason.empty();
  return result;
}

RegistrationAttempt attemptMethod(RegistrationMethod method, const GrayImage& from,
                                  const GrayImage& to, const RegistrationOptions& options) {
  const auto start = Clock::now();
  RegistrationAttempt result =
      judgeMatches(method, matchesOf(method, from, to, options), from, to, options);
  result.seconds = std::chrono::duration<double>(Clock::now() - start).count();
  return result;
}

PairRegistration finishRegistration(const RegistrationAttempt& chosen, const GrayImage& from,
                                    const GrayImage& to, const RegistrationOptions& options) {
  PairRegistration result;
  static_cast<RegistrationAttempt&>(result) = chosen;
  // Twice: the second warp, with the better homography, makes the patches look more alike.
  for (int round = 0; round < options.guided.rounds && result.trustworthy && options.guided.enabled;
       ++round) {
    const HomographyFit refit = refineByGuidedMatching(from, to, result.H, options.guided);
    if (!refit.valid || refit.inliers < options.minInliers ||
        !implausibility(refit.H, from, to).empty())
      break;
    result.H = refit.H;
    result.inliers = refit.inliers;
    result.rmsError = refit.rmsError;
    result.guided = true;
  }
  const Eigen::Vector2d centre((from.width - 1) / 2.0, (from.height - 1) / 2.0);
  result.translation = applyHomography(result.H, centre) - centre;
  return result;
}

Result<PairRegistration> registerPair(const GrayImage& from, const GrayImage& to,
                                      const RegistrationOptions& options) {
  if (from.empty()) return Error{"the first image is empty"};
  if (to.empty()) return Error{"the second image is empty"};
  const auto start = Clock::now();
  const std::vector<RegistrationMethod> methods =
      options.method == RegistrationMethod::kAuto
          ? std::vector{RegistrationMethod::kHarrisNcc, RegistrationMethod::kSift,
                        RegistrationMethod::kAkaze, RegistrationMethod::kOrb}
          : std::vector{options.method};
  std::vector<RegistrationAttempt> attempts;
  for (const RegistrationMethod m : methods)
    attempts.push_back(attemptMethod(m, from, to, options));
  // The best trustworthy attempt; if none is, the one with the most inliers, still untrusted.
  const RegistrationAttempt* best = &attempts.front();
  for (const auto& a : attempts) {
    const bool better = a.trustworthy != best->trustworthy ? a.trustworthy
                        : a.trustworthy                    ? a.quality() > best->quality()
                                                           : a.inliers > best->inliers;
    if (better) best = &a;
  }
  PairRegistration result = finishRegistration(*best, from, to, options);
  result.attempts = std::move(attempts);
  result.totalSeconds = std::chrono::duration<double>(Clock::now() - start).count();
  return result;
}

}  // namespace cicerone::imaging
