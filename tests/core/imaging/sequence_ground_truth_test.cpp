// The fast sequence path on real photographs with ground truth: graf img1, img2, img3 as a
// sequence. Harris + NCC cannot follow graf's change of viewpoint, so these pairs exercise the
// invariant fallbacks; the #7 target (mean corner error <= 1.5 px) holds for them too.
#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <string>

#include "core/imaging/image_file.h"
#include "core/imaging/sequence_registration.h"
#include "tests/core/imaging/synthetic_texture.h"

namespace cicerone::imaging {
namespace {

Eigen::Matrix3d readMatrix(const std::string& path) {
  std::ifstream in(path);
  Eigen::Matrix3d H;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) in >> H(r, c);
  EXPECT_TRUE(bool(in)) << path;
  return H / H(2, 2);
}

TEST(SequenceGroundTruth, GrafAsASequenceIsRegisteredByTheFallbacksWithinOneAndAHalfPixels) {
  const std::string dir = std::string(CICERONE_DATASETS_DIR) + "/images/graf/";
  std::vector<GrayImage> images;
  for (int k = 1; k <= 3; ++k) {
    auto image = readGrayImage(dir + "img" + std::to_string(k) + ".png");
    ASSERT_TRUE(image.ok()) << image.error().message;
    images.push_back(std::move(*image));
  }
  const Eigen::Matrix3d h12 = readMatrix(dir + "H1to2p"), h13 = readMatrix(dir + "H1to3p");
  const Eigen::Matrix3d h23 = h13 * h12.inverse();
  const auto seq = registerSequence(images);
  ASSERT_TRUE(seq.ok());
  ASSERT_TRUE(seq->complete());
  EXPECT_TRUE(seq->alignedByMedian.empty());
  const Eigen::Matrix3d truth[] = {h12 / h12(2, 2), h23 / h23(2, 2)};
  for (std::size_t i = 0; i < 2; ++i) {
    const auto& r = seq->pairs[i].registration;
    const double error = testing::meanCornerError(r.H, truth[i], images[i].width, images[i].height);
    std::printf(
        "graf %zu->%zu sequence: %s%s, %d inliers, rms %.2f px, corner error %.2f px, "
        "%.2f s\n",
        i + 1, i + 2, std::string(methodName(r.method)).c_str(), r.guided ? " + guided" : "",
        r.inliers, r.rmsError, error, r.totalSeconds);
    EXPECT_TRUE(r.trustworthy) << r.reason;
    EXPECT_LE(error, 1.5) << "pair " << i + 1;
  }
}

}  // namespace
}  // namespace cicerone::imaging
