#include "core/imaging/image_mosaic.h"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <filesystem>
#include <fstream>

#include "core/imaging/image_file.h"

namespace cicerone::imaging {
namespace {

const std::string kGraf = std::string(CICERONE_DATASETS_DIR) + "/images/graf/";

TEST(ChainToFirst, ComposesInversePairHomographies) {
  Eigen::Matrix3d a = Eigen::Matrix3d::Identity(), b = Eigen::Matrix3d::Identity();
  a(0, 2) = -100;  // image 1 -> 2: content moves left by 100 px
  b(0, 2) = -50;
  b(1, 2) = 7;
  const auto toFirst = chainToFirst({a, b});
  ASSERT_EQ(toFirst.size(), 3u);
  EXPECT_TRUE(toFirst[0].isIdentity());
  EXPECT_NEAR(toFirst[2](0, 2), 150, 1e-12);
  EXPECT_NEAR(toFirst[2](1, 2), -7, 1e-12);
}

TEST(WriteMosaic, TwoGrafViewsWithTheTrueHomographyGiveACanvasCoveringBoth) {
  std::ifstream in(kGraf + "H1to2p");
  Eigen::Matrix3d H;
  for (int i = 0; i < 9; ++i) in >> H(i / 3, i % 3);
  const std::string out = std::string(CICERONE_ARTIFACTS_DIR) + "/graf_1_2_true_mosaic.png";
  std::filesystem::remove(out);
  const auto summary = writeMosaic({kGraf + "img1.png", kGraf + "img2.png"}, {H}, out);
  ASSERT_TRUE(summary.ok()) << summary.error().message;
  EXPECT_GE(summary->width, 800);
  EXPECT_GE(summary->height, 640);
  const auto back = readGrayImage(out);
  ASSERT_TRUE(back.ok());
  EXPECT_EQ(back->width, summary->width);
}

TEST(WriteMosaic, BadInputIsAnErrorNamingTheProblem) {
  const std::string out = std::string(CICERONE_ARTIFACTS_DIR) + "/bad_mosaic.png";
  EXPECT_FALSE(writeMosaic({}, {}, out).ok());
  EXPECT_FALSE(writeMosaic({kGraf + "img1.png", kGraf + "img2.png"}, {}, out).ok());
  const auto notImage = writeMosaic({kGraf + "img1.png", kGraf + "PROVENANCE.md"},
                                    {Eigen::Matrix3d::Identity()}, out);
  ASSERT_FALSE(notImage.ok());
  EXPECT_NE(notImage.error().message.find("PROVENANCE.md"), std::string::npos);
  Eigen::Matrix3d huge = Eigen::Matrix3d::Identity();
  huge(0, 0) = huge(1, 1) = 1e-4;  // image 2 is image 1 shrunk 10000 times: canvas too big
  EXPECT_FALSE(writeMosaic({kGraf + "img1.png", kGraf + "img2.png"}, {huge}, out).ok());
}

}  // namespace
}  // namespace cicerone::imaging
