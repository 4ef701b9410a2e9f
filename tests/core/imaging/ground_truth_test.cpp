// Registration accuracy on real photographs with ground-truth homographies (the Oxford affine
// sequences graf and boat): the #7 target is a mean corner error <= 1.5 px for 1->2 and 1->3.
#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <string>

#include "core/imaging/image_file.h"
#include "core/imaging/registration.h"
#include "tests/core/imaging/synthetic_texture.h"

namespace cicerone::imaging {
namespace {

using testing::meanCornerError;

const std::string kImages = std::string(CICERONE_DATASETS_DIR) + "/images/";

Eigen::Matrix3d readGroundTruth(const std::string& path) {
  std::ifstream in(path);
  Eigen::Matrix3d H;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) in >> H(r, c);
  EXPECT_TRUE(bool(in)) << path;
  return H / H(2, 2);
}

struct GroundTruthPair {
  const char* set;
  int to;
};

class GroundTruth : public ::testing::TestWithParam<GroundTruthPair> {};

TEST_P(GroundTruth, MeanCornerErrorIsWithinOneAndAHalfPixels) {
  const auto [set, to] = GetParam();
  const std::string dir = kImages + set + "/";
  const auto first = readGrayImage(dir + "img1.png");
  const auto other = readGrayImage(dir + "img" + std::to_string(to) + ".png");
  ASSERT_TRUE(first.ok()) << first.error().message;
  ASSERT_TRUE(other.ok()) << other.error().message;
  const Eigen::Matrix3d truth = readGroundTruth(dir + "H1to" + std::to_string(to) + "p");
  const auto result = registerPair(*first, *other);
  ASSERT_TRUE(result.ok());
  // Every method's figure, for docs/texture.md: which one wins where.
  for (const auto& a : result->attempts) {
    const double error =
        a.inliers > 0 ? meanCornerError(a.H, truth, first->width, first->height) : -1.0;
    std::printf(
        "%s 1->%d %-6s %-13s matches %5d inliers %5d rms %.3f px corner error %8.2f px %.2f s%s\n",
        set, to, std::string(methodName(a.method)).c_str(),
        a.trustworthy ? "trustworthy" : "untrustworthy", a.matches, a.inliers, a.rmsError, error,
        a.seconds, a.method == result->method ? "  <- chosen" : "");
  }
  ASSERT_TRUE(result->trustworthy) << result->reason;
  const double error = meanCornerError(result->H, truth, first->width, first->height);
  std::printf("%s 1->%d final: %s%s, %d inliers, rms %.3f px, corner error %.2f px, %.2f s\n", set,
              to, std::string(methodName(result->method)).c_str(),
              result->guided ? " + guided NCC" : "", result->inliers, result->rmsError, error,
              result->totalSeconds);
  RecordProperty("corner_error_px", std::to_string(error));
  RecordProperty("method", std::string(methodName(result->method)));
  EXPECT_LE(error, 1.5) << set << " 1->" << to << " with " << methodName(result->method);
}

INSTANTIATE_TEST_SUITE_P(OxfordAffine, GroundTruth,
                         ::testing::Values(GroundTruthPair{"graf", 2}, GroundTruthPair{"graf", 3},
                                           GroundTruthPair{"boat", 2}, GroundTruthPair{"boat", 3}),
                         [](const auto& info) {
                           return std::string(info.param.set) + "_1to" +
                                  std::to_string(info.param.to);
                         });

// The paper's method alone on the 40-degree view change it is not made for: measured, it finds
// 24 consistent corners there (and only 5 on graf 1->2); whenever it claims success it must be
// right.
TEST(GroundTruthHarris, OnGraf1To3IsEitherUntrustedOrAccurate) {
  RegistrationOptions options;
  options.method = RegistrationMethod::kHarrisNcc;
  const auto first = readGrayImage(kImages + "graf/img1.png");
  const auto third = readGrayImage(kImages + "graf/img3.png");
  ASSERT_TRUE(first.ok() && third.ok());
  const auto far = registerPair(*first, *third, options);
  ASSERT_TRUE(far.ok());
  std::printf("graf 1->3 harris only: %s, %d inliers, rms %.3f px, corner error %.2f px%s\n",
              far->trustworthy ? "trustworthy" : "untrustworthy", far->inliers, far->rmsError,
              meanCornerError(far->H, readGroundTruth(kImages + "graf/H1to3p"), first->width,
                              first->height),
              far->guided ? " (after guided NCC)" : "");
  if (far->trustworthy) {
    EXPECT_LE(meanCornerError(far->H, readGroundTruth(kImages + "graf/H1to3p"), first->width,
                              first->height),
              1.5);
  }
}

// What the mosaic chains: image 2 to image 3, against H1to3 * inverse(H1to2) (corners of image 2).
TEST(GroundTruthChain, Graf2To3MatchesTheComposedGroundTruth) {
  const auto second = readGrayImage(kImages + "graf/img2.png");
  const auto third = readGrayImage(kImages + "graf/img3.png");
  ASSERT_TRUE(second.ok() && third.ok());
  Eigen::Matrix3d truth =
      readGroundTruth(kImages + "graf/H1to3p") * readGroundTruth(kImages + "graf/H1to2p").inverse();
  truth /= truth(2, 2);
  const auto result = registerPair(*second, *third);
  ASSERT_TRUE(result.ok());
  ASSERT_TRUE(result->trustworthy) << result->reason;
  const double error = meanCornerError(result->H, truth, second->width, second->height);
  std::printf("graf 2->3 final: %s, %d inliers, corner error %.2f px\n",
              std::string(methodName(result->method)).c_str(), result->inliers, error);
  EXPECT_LE(error, 1.5);
}

TEST(ImageFile, NamesAMissingFileAndAFileThatIsNotAnImage) {
  const auto missing = readGrayImage(kImages + "graf/no_such_image.png");
  ASSERT_FALSE(missing.ok());
  EXPECT_NE(missing.error().message.find("no_such_image.png"), std::string::npos);
  const auto text = readGrayImage(kImages + "graf/PROVENANCE.md");
  ASSERT_FALSE(text.ok());
  EXPECT_NE(text.error().message.find("PROVENANCE.md"), std::string::npos);
  EXPECT_FALSE(readGrayImage(kImages + "graf").ok());  // a directory
}

}  // namespace
}  // namespace cicerone::imaging
