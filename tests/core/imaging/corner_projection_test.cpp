#include "core/imaging/corner_projection.h"

#include <gtest/gtest.h>

namespace cicerone::imaging {
namespace {

// The robot at (2, 1) heading +x, its camera 1.2 m up looking right (-y) at the wall y = 0:
// camera x (image right) is map -x, camera y (down) is map -z, camera z (optical axis) map -y.
Eigen::Isometry3d sideCamera(double x) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  Eigen::Matrix3d R;
  R.col(0) = Eigen::Vector3d(-1, 0, 0);
  R.col(1) = Eigen::Vector3d(0, 0, -1);
  R.col(2) = Eigen::Vector3d(0, -1, 0);
  T.linear() = R;
  T.translation() = Eigen::Vector3d(x, 1.0, 1.2);
  return T;
}

TEST(CornerProjection, APlanCornerLandsWhereThePinholePutsIt) {
  const PinholeColumns camera{500.0, 319.5, 640};
  // 0.5 m ahead along the wall, 1 m away: 0.5 / 1 * 500 px left of the centre.
  EXPECT_NEAR(*predictCornerColumn(sideCamera(2.0), camera, {2.5, 0.0}), 319.5 - 250.0, 1e-9);
  EXPECT_NEAR(*predictCornerColumn(sideCamera(2.0), camera, {1.5, 0.0}), 319.5 + 250.0, 1e-9);
  // Twice as far from the wall, half the offset.
  EXPECT_NEAR(*predictCornerColumn(sideCamera(2.0), camera, {2.5, -1.0}), 319.5 - 125.0, 1e-9);
  // Out of the field of view, and behind the camera.
  EXPECT_FALSE(predictCornerColumn(sideCamera(2.0), camera, {0.0, 0.0}).has_value());
  EXPECT_FALSE(predictCornerColumn(sideCamera(2.0), camera, {2.0, 2.0}).has_value());
  // Just outside the border, inside a margin.
  EXPECT_TRUE(predictCornerColumn(sideCamera(2.0), camera, {2.0 + 0.66, 0.0}, 20.0).has_value());
}

TEST(CornerProjection, EachImageSeesItsCornersOnItsNearestVerticalLine) {
  const PinholeColumns camera{500.0, 319.5, 640};
  const std::vector<Eigen::Isometry3d> poses{sideCamera(2.0), sideCamera(4.0)};
  const std::vector<Eigen::Vector2d> corners{{2.5, 0.0}, {4.2, 0.0}};
  // Image 0 has lines at 71.0 (the corner, predicted 69.5) and 90; image 1 none near 219.5.
  const std::vector<std::vector<VerticalLine>> lines{{{90.0}, {71.0}}, {{400.0}}};
  const auto seen = sightCorners(poses, camera, corners, lines);
  ASSERT_EQ(seen.size(), 2u);
  EXPECT_EQ(seen[0].image, 0);
  EXPECT_EQ(seen[0].corner, 0);
  EXPECT_NEAR(seen[0].predictedColumn, 69.5, 1e-9);
  ASSERT_TRUE(seen[0].lineColumn.has_value());
  EXPECT_DOUBLE_EQ(*seen[0].lineColumn, 71.0);
  EXPECT_EQ(seen[1].image, 1);
  EXPECT_EQ(seen[1].corner, 1);
  EXPECT_NEAR(seen[1].predictedColumn, 319.5 - 100.0, 1e-9);
  EXPECT_FALSE(seen[1].lineColumn.has_value());
}

}  // namespace
}  // namespace cicerone::imaging
