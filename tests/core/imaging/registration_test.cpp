#include "core/imaging/registration.h"

#include <gtest/gtest.h>

#include <random>

#include "tests/core/imaging/synthetic_texture.h"

namespace cicerone::imaging {
namespace {

using testing::meanCornerError;
using testing::randomNoise;
using testing::SyntheticWall;

constexpr int kWidth = 320;
constexpr int kHeight = 240;

// View A looks at the wall through the identity; view B through viewBToWall.
struct ViewPair {
  GrayImage a, b;
  Eigen::Matrix3d aToB;
};

ViewPair makePair(const Eigen::Matrix3d& viewBToWall, unsigned seed = 11) {
  const SyntheticWall wall(kWidth * 2, kHeight * 2, 900, seed);
  return {wall.render(kWidth, kHeight, Eigen::Matrix3d::Identity()),
          wall.render(kWidth, kHeight, viewBToWall),
          viewBToWall.inverse() / viewBToWall.inverse()(2, 2)};
}

RegistrationOptions only(RegistrationMethod method) {
  RegistrationOptions options;
  options.method = method;
  return options;
}

TEST(Registration, RecoversAKnownPerspectiveWarpWithEveryMethod) {
  Eigen::Matrix3d bToWall;
  const double c = std::cos(0.04), s = std::sin(0.04);
  bToWall << 1.03 * c, -s, 22.0, s, 1.03 * c, 9.0, 1e-4, 5e-5, 1.0;
  const ViewPair pair = makePair(bToWall);
  for (const auto method : {RegistrationMethod::kHarrisNcc, RegistrationMethod::kSift,
                            RegistrationMethod::kAkaze, RegistrationMethod::kOrb}) {
    const auto result = registerPair(pair.a, pair.b, only(method));
    ASSERT_TRUE(result.ok());
    EXPECT_TRUE(result->trustworthy) << methodName(method) << ": " << result->reason;
    EXPECT_LT(meanCornerError(result->H, pair.aToB, kWidth, kHeight), 1.0) << methodName(method);
    EXPECT_EQ(result->method, method);
  }
}

TEST(Registration, AutoReportsEveryAttemptAndKeepsTheBestTrustworthyOne) {
  Eigen::Matrix3d bToWall;
  bToWall << 1, 0, 15.0, 0, 1, 4.0, 0, 0, 1;
  const ViewPair pair = makePair(bToWall, 5);
  const auto result = registerPair(pair.a, pair.b);
  ASSERT_TRUE(result.ok());
  ASSERT_EQ(result->attempts.size(), 4u);
  EXPECT_TRUE(result->trustworthy);
  const RegistrationAttempt* chosen = nullptr;
  for (const auto& a : result->attempts)
    if (a.method == result->method) chosen = &a;
  ASSERT_NE(chosen, nullptr);
  for (const auto& a : result->attempts) EXPECT_LE(a.quality(), chosen->quality() + 1e-12);
  EXPECT_LT(meanCornerError(result->H, pair.aToB, kWidth, kHeight), 0.5);
}

TEST(Registration, APureHorizontalStepGivesThatTranslation) {
  // The robot moves 37.5 px to the right along the wall: what was at x is now at x - 37.5.
  Eigen::Matrix3d bToWall = Eigen::Matrix3d::Identity();
  bToWall(0, 2) = 37.5;
  const ViewPair pair = makePair(bToWall, 21);
  const auto result = registerPair(pair.a, pair.b, only(RegistrationMethod::kHarrisNcc));
  ASSERT_TRUE(result.ok());
  ASSERT_TRUE(result->trustworthy) << result->reason;
  EXPECT_NEAR(result->translation.x(), -37.5, 0.2);
  EXPECT_NEAR(result->translation.y(), 0.0, 0.2);
  EXPECT_NEAR(result->H(0, 2), -37.5, 0.5);
  EXPECT_LT(result->rmsError, 0.5);
}

TEST(Registration, APriorTranslationWithASearchWindowGivesTheSameStep) {
  Eigen::Matrix3d bToWall = Eigen::Matrix3d::Identity();
  bToWall(0, 2) = 37.5;
  const ViewPair pair = makePair(bToWall, 21);
  RegistrationOptions options = only(RegistrationMethod::kHarrisNcc);
  options.harris.translationGuess = Eigen::Vector2d(-33.0, 2.0);  // odometry: roughly 33 px
  options.harris.searchRadius = 12.0;
  const auto result = registerPair(pair.a, pair.b, options);
  ASSERT_TRUE(result.ok());
  ASSERT_TRUE(result->trustworthy) << result->reason;
  EXPECT_NEAR(result->translation.x(), -37.5, 0.2);
  // A wrong prior that excludes the true step finds nothing trustworthy, not a wrong step.
  options.harris.translationGuess = Eigen::Vector2d(40.0, 0.0);
  options.harris.searchRadius = 5.0;
  const auto wrong = registerPair(pair.a, pair.b, options);
  ASSERT_TRUE(wrong.ok());
  EXPECT_FALSE(wrong->trustworthy) << wrong->inliers << " inliers, step " << wrong->translation.x();
}

TEST(Registration, UnrelatedRandomImagesAreNeverTrusted) {
  for (unsigned seed = 0; seed < 3; ++seed) {
    const GrayImage a = randomNoise(kWidth, kHeight, 100 + seed);
    const GrayImage b = randomNoise(kWidth, kHeight, 200 + seed);
    const auto result = registerPair(a, b);
    ASSERT_TRUE(result.ok());
    EXPECT_FALSE(result->trustworthy) << "seed " << seed << " " << methodName(result->method) << " "
                                      << result->inliers << " inliers";
    for (const auto& attempt : result->attempts) {
      EXPECT_FALSE(attempt.trustworthy) << methodName(attempt.method);
      EXPECT_FALSE(attempt.reason.empty());
    }
  }
}

TEST(Registration, TwoDifferentWallsAreNotTrusted) {
  const SyntheticWall one(kWidth, kHeight, 600, 1), two(kWidth, kHeight, 600, 2);
  const auto result = registerPair(one.render(kWidth, kHeight, Eigen::Matrix3d::Identity()),
                                   two.render(kWidth, kHeight, Eigen::Matrix3d::Identity()));
  ASSERT_TRUE(result.ok());
  EXPECT_FALSE(result->trustworthy) << methodName(result->method) << " " << result->inliers;
}

TEST(Registration, MethodNamesRoundTrip) {
  for (const auto m :
       {RegistrationMethod::kAuto, RegistrationMethod::kHarrisNcc, RegistrationMethod::kSift,
        RegistrationMethod::kAkaze, RegistrationMethod::kOrb})
    EXPECT_EQ(parseMethod(methodName(m)), m);
  EXPECT_FALSE(parseMethod("surf").has_value());
}

// Garbage in: an error or an untrusted result, never a crash.
TEST(RegistrationFuzz, EmptyTinyFlatAndOddImagesNeverCrash) {
  EXPECT_FALSE(registerPair(GrayImage{}, randomNoise(50, 50, 1)).ok());
  EXPECT_FALSE(registerPair(randomNoise(50, 50, 1), GrayImage{}).ok());
  GrayImage inconsistent{10, 10, std::vector<std::uint8_t>(5)};  // fewer pixels than it claims
  EXPECT_FALSE(registerPair(inconsistent, inconsistent).ok());

  std::mt19937 rng(42);
  std::uniform_int_distribution<int> side(1, 90);
  std::vector<GrayImage> odd{randomNoise(1, 1, 1),
                             randomNoise(3, 3, 2),
                             randomNoise(1, 400, 3),
                             randomNoise(400, 1, 4),
                             randomNoise(16, 16, 5),
                             randomNoise(17, 23, 6),
                             GrayImage{60, 40, std::vector<std::uint8_t>(2400, 0)},
                             GrayImage{60, 40, std::vector<std::uint8_t>(2400, 255)}};
  for (int i = 0; i < 12; ++i) odd.push_back(randomNoise(side(rng), side(rng), 1000 + unsigned(i)));
  for (std::size_t i = 0; i < odd.size(); ++i) {
    const auto self = registerPair(odd[i], odd[i]);
    ASSERT_TRUE(self.ok());
    const auto other = registerPair(odd[i], odd[(i + 1) % odd.size()]);
    ASSERT_TRUE(other.ok());
    EXPECT_FALSE(other->trustworthy && other->H.hasNaN());
    EXPECT_TRUE(other->H.allFinite());
  }
}

}  // namespace
}  // namespace cicerone::imaging
