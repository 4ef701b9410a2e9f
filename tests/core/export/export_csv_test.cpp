// The trajectory as CSV, and the one entry point's format names.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/export/export_2d.h"
#include "core/export/trajectory_csv.h"

using namespace cicerone;
using namespace cicerone::exporting;

TEST(ExportCsv, HeaderThenOnePoseALineInSecondsMetresAndRadians) {
  SessionResults results;
  results.trajectory = {{1700000000.123456, geometry::Pose2(1.5, -0.25, 0.5)},
                        {1700000000.2, geometry::Pose2(1.0 / 3.0, 2e-7, -3.0)}};
  const std::string path =
      (std::filesystem::path(CICERONE_ARTIFACTS_DIR) / "export_trajectory.csv").string();
  ASSERT_TRUE(writeExport2d(results, Format2d::Csv, path));
  std::ifstream in(path);
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  ASSERT_EQ(lines.size(), 3u);
  EXPECT_EQ(lines[0], "timestamp,x,y,theta");
  // Microseconds of a Unix timestamp survive.
  EXPECT_EQ(lines[1], "1700000000.123456,1.500000,-0.250000,0.500000000");
  std::istringstream row(lines[2]);
  std::vector<double> values;
  for (std::string field; std::getline(row, field, ',');) values.push_back(std::stod(field));
  ASSERT_EQ(values.size(), 4u);
  EXPECT_NEAR(values[0], 1700000000.2, 1e-6);
  EXPECT_NEAR(values[1], 1.0 / 3.0, 1e-6);
  EXPECT_NEAR(values[2], 0.0, 1e-6);
  EXPECT_NEAR(values[3], -3.0, 1e-9);
  EXPECT_EQ(trajectoryToCsv({}), "timestamp,x,y,theta\n");
}

TEST(Export2d, FormatNamesAsTheCommandLineTakesThem) {
  for (const char* name : {"svg", "png", "pgm", "json", "graphml", "csv"}) {
    const auto format = format2dFromName(name);
    ASSERT_TRUE(format) << name;
    EXPECT_STREQ(format2dName(*format), name);
  }
  EXPECT_FALSE(format2dFromName("SVG"));
  EXPECT_FALSE(format2dFromName("glb")) << "3D formats are not 2D exports";
}
