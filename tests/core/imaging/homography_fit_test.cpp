#include "core/imaging/homography_fit.h"

#include <gtest/gtest.h>

#include <random>

namespace cicerone::imaging {
namespace {

Eigen::Matrix3d someHomography() {
  Eigen::Matrix3d H;
  H << 0.95, -0.08, 31.0, 0.06, 1.02, -12.0, 1.5e-4, -8e-5, 1.0;
  return H;
}

std::vector<Eigen::Vector2d> gridPoints() {
  std::vector<Eigen::Vector2d> points;
  for (int y = 0; y < 480; y += 40)
    for (int x = 0; x < 640; x += 40) points.emplace_back(x + 0.3 * y / 40.0, y);
  return points;
}

double maxTransferError(const Eigen::Matrix3d& H, const Eigen::Matrix3d& truth,
                        const std::vector<Eigen::Vector2d>& points) {
  double worst = 0.0;
  for (const auto& p : points)
    worst = std::max(worst, (applyHomography(H, p) - applyHomography(truth, p)).norm());
  return worst;
}

TEST(HomographyDlt, RecoversAnExactHomographyFromCleanCorrespondences) {
  const auto from = gridPoints();
  std::vector<Eigen::Vector2d> to;
  for (const auto& p : from) to.push_back(applyHomography(someHomography(), p));
  const Eigen::Matrix3d H = homographyDlt(from, to);
  EXPECT_LT(maxTransferError(H, someHomography(), from), 1e-6);
  EXPECT_DOUBLE_EQ(H(2, 2), 1.0);
}

TEST(HomographyRefinement, LowersTheReprojectionErrorOfTheLinearEstimateOnNoisyPoints) {
  const auto from = gridPoints();
  std::mt19937 rng(7);
  std::normal_distribution<double> noise(0.0, 0.7);
  std::vector<Eigen::Vector2d> to;
  for (const auto& p : from)
    to.push_back(applyHomography(someHomography(), p) + Eigen::Vector2d(noise(rng), noise(rng)));
  auto rms = [&](const Eigen::Matrix3d& H) {
    double s = 0;
    for (std::size_t k = 0; k < from.size(); ++k)
      s += (applyHomography(H, from[k]) - to[k]).squaredNorm();
    return std::sqrt(s / double(from.size()));
  };
  const Eigen::Matrix3d linear = homographyDlt(from, to);
  const Eigen::Matrix3d refined = refineHomography(linear, from, to);
  EXPECT_LE(rms(refined), rms(linear) + 1e-12);
  EXPECT_LT(maxTransferError(refined, someHomography(), from), 1.0);
}

TEST(HomographyFit, RejectsFortyPercentOutliersAndReportsTheInliers) {
  const auto clean = gridPoints();
  PointMatches matches;
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> anywhere(0.0, 640.0);
  for (std::size_t k = 0; k < clean.size(); ++k) {
    matches.from.push_back(clean[k]);
    const bool outlier = k % 5 < 2;
    matches.to.push_back(outlier ? Eigen::Vector2d(anywhere(rng), anywhere(rng))
                                 : applyHomography(someHomography(), clean[k]));
  }
  const HomographyFit fit = fitHomography(matches);
  ASSERT_TRUE(fit.valid);
  int good = 0;
  for (std::size_t k = 0; k < clean.size(); ++k) good += k % 5 < 2 ? 0 : 1;
  EXPECT_GE(fit.inliers, good);
  EXPECT_LE(fit.inliers, good + 3);  // a random point may land near the truth
  EXPECT_LT(fit.rmsError, 0.5);
  EXPECT_LT(maxTransferError(fit.H, someHomography(), clean), 0.01);
}

TEST(HomographyFit, FewerThanFivePointsGiveNoHomography) {
  PointMatches matches;
  for (int k = 0; k < 4; ++k) {
    matches.from.emplace_back(k * 10.0, k * k * 3.0);
    matches.to.emplace_back(k * 10.0 + 1, k * k * 3.0);
  }
  EXPECT_FALSE(fitHomography(matches).valid);
  EXPECT_FALSE(fitHomography(PointMatches{}).valid);
}

}  // namespace
}  // namespace cicerone::imaging
