// The occupancy map as PGM + YAML (ROS map_server) and PNG, read back and checked pixel by pixel
// against an image whose every pixel is known.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <opencv2/imgcodecs.hpp>
#include <sstream>

#include "core/export/export_2d.h"
#include "core/slam/map_writer.h"

using namespace cicerone;
using namespace cicerone::exporting;

namespace {

constexpr std::uint8_t U = slam::SubmapImage::kUnknownPixel;

/// 4 x 3 pixels of 0.1 m, pixel (0, 0)'s corner at (-1.5, 2.25); rows from the lowest y up.
std::shared_ptr<const slam::CompositeImage> analyticImage() {
  auto image = std::make_shared<slam::CompositeImage>();
  image->width = 4;
  image->height = 3;
  image->resolution = 0.1;
  image->origin = {-1.5, 2.25};
  image->pixels = std::make_shared<const std::vector<std::uint8_t>>(std::vector<std::uint8_t>{
      0, 254, U, 100,   // y in [2.25, 2.35): the bottom row
      U, U, 0, 0,       //
      254, 0, 128, U,   // the top row
  });
  return image;
}

/// map_server's view: the top row first, unknown as 205.
const std::vector<std::uint8_t> kExpectedRows = {254, 0, 128, 205,  //
                                                 205, 205, 0, 0,    //
                                                 0, 254, 205, 100};

std::string artifact(const std::string& name) {
  return (std::filesystem::path(CICERONE_ARTIFACTS_DIR) / name).string();
}

std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

SessionResults withImage() {
  SessionResults r;
  r.occupancy = analyticImage();
  return r;
}

}  // namespace

TEST(ExportOccupancy, PgmAndYamlFollowMapServer) {
  const std::string pgm_path = artifact("export_map.pgm");
  std::filesystem::remove(artifact("export_map.yaml"));
  ASSERT_TRUE(writeExport2d(withImage(), Format2d::Pgm, pgm_path));

  // P5, width, height, maxval, one whitespace, then the bytes.
  std::istringstream pgm(slurp(pgm_path));
  std::string magic;
  int w = 0, h = 0, maxval = 0;
  pgm >> magic >> w >> h >> maxval;
  pgm.get();
  EXPECT_EQ(magic, "P5");
  EXPECT_EQ(w, 4);
  EXPECT_EQ(h, 3);
  EXPECT_EQ(maxval, 255);
  std::vector<std::uint8_t> pixels(12);
  pgm.read(reinterpret_cast<char*>(pixels.data()), 12);
  ASSERT_TRUE(pgm);
  EXPECT_EQ(pgm.peek(), EOF) << "nothing after the pixels";
  EXPECT_EQ(pixels, kExpectedRows);

  std::istringstream yaml(slurp(artifact("export_map.yaml")));
  std::map<std::string, std::string> fields;
  for (std::string line; std::getline(yaml, line);) {
    const auto colon = line.find(": ");
    ASSERT_NE(colon, std::string::npos) << line;
    fields[line.substr(0, colon)] = line.substr(colon + 2);
  }
  EXPECT_EQ(fields["image"], "export_map.pgm") << "relative to the YAML, as map_server reads it";
  EXPECT_DOUBLE_EQ(std::stod(fields["resolution"]), 0.1);
  // The lower-left pixel's map position is the image's origin.
  double ox = 0, oy = 0, oyaw = 1;
  ASSERT_EQ(std::sscanf(fields["origin"].c_str(), "[%lf, %lf, %lf]", &ox, &oy, &oyaw), 3)
      << fields["origin"];
  EXPECT_DOUBLE_EQ(ox, -1.5);
  EXPECT_DOUBLE_EQ(oy, 2.25);
  EXPECT_EQ(oyaw, 0.0);
  EXPECT_EQ(fields["negate"], "0");
  EXPECT_DOUBLE_EQ(std::stod(fields["occupied_thresh"]), 0.65);
  EXPECT_DOUBLE_EQ(std::stod(fields["free_thresh"]), 0.196);
}

TEST(ExportOccupancy, PngHasTheSamePixels) {
  const std::string path = artifact("export_map.png");
  ASSERT_TRUE(writeExport2d(withImage(), Format2d::Png, path));
  const cv::Mat png = cv::imread(path, cv::IMREAD_UNCHANGED);
  ASSERT_FALSE(png.empty());
  ASSERT_EQ(png.type(), CV_8UC1) << "8-bit grey";
  ASSERT_EQ(png.cols, 4);
  ASSERT_EQ(png.rows, 3);
  std::vector<std::uint8_t> pixels;
  for (int y = 0; y < png.rows; ++y)
    for (int x = 0; x < png.cols; ++x) pixels.push_back(png.at<std::uint8_t>(y, x));
  EXPECT_EQ(pixels, kExpectedRows);
}

TEST(ExportOccupancy, NoMapYetIsAnErrorAndWritesNothing) {
  const std::string path = artifact("export_no_map.png");
  std::filesystem::remove(path);
  for (Format2d f : {Format2d::Png, Format2d::Pgm}) {
    auto s = writeExport2d(SessionResults{}, f, path);
    ASSERT_FALSE(s);
    EXPECT_NE(s.error().message.find("no occupancy map"), std::string::npos);
  }
  EXPECT_FALSE(std::filesystem::exists(path));
  SessionResults empty;
  empty.occupancy = std::make_shared<slam::CompositeImage>();
  auto s = writeExport2d(empty, Format2d::Pgm, artifact("export_empty.pgm"));
  ASSERT_FALSE(s);
  EXPECT_NE(s.error().message.find("empty"), std::string::npos);
}

// The SLAM grid goes through the same writer: its known cells, top row first, origin at the
// lower-left known cell's corner.
TEST(ExportOccupancy, AProbabilityGridThroughTheSameWriter) {
  slam::ProbabilityGrid grid(0.5, Eigen::Vector2d::Zero(), 16);
  const Eigen::Array2i occupied = grid.cellIndex({1.2, 0.2});
  const Eigen::Array2i free = grid.cellIndex({0.2, 1.2});
  grid.beginUpdate();  // unknown cells start at p = 0.5, log-odds 0
  ASSERT_TRUE(grid.applyLogOdds(occupied, slam::ProbabilityGrid::logOddsValue(0.9f)));
  ASSERT_TRUE(grid.applyLogOdds(free, slam::ProbabilityGrid::logOddsValue(0.1f)));
  const slam::RosMapImage map = slam::rosMapImage(grid);
  ASSERT_EQ(map.width, 3);
  ASSERT_EQ(map.height, 3);
  // Cells (8..10, 8..10) of 0.5 m from (-4, -4): free at the top left, occupied bottom right.
  EXPECT_EQ(map.pixels, (std::vector<std::uint8_t>{254, 205, 205,  //
                                                   205, 205, 205,  //
                                                   205, 205, 0}));
  EXPECT_NEAR(map.origin.x(), 0.0, 1e-12);
  EXPECT_NEAR(map.origin.y(), 0.0, 1e-12);
}
