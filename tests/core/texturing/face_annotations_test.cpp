// What the mosaic panel draws over a face: each image's outline on it, and the vertical lines
// found where the face's ends should be.
#include <gtest/gtest.h>

#include <algorithm>
#include <optional>

#include "core/texturing/texture_plan.h"
#include "tests/core/texturing/synthetic_walls.h"

using namespace cicerone;
using namespace cicerone::texturing;
using namespace cicerone::texturing::testing;

namespace {

constexpr double kHeight = 3.0;

struct Box {
  double u0 = 1e9, u1 = -1e9, v0 = 1e9, v1 = -1e9;
};

Box bounds(const std::vector<FacePoint>& polygon) {
  Box b;
  for (const auto& p : polygon) {
    b.u0 = std::min(b.u0, p.u), b.u1 = std::max(b.u1, p.u);
    b.v0 = std::min(b.v0, p.v), b.v1 = std::max(b.v1, p.v);
  }
  return b;
}

/// A plain wall along +x at y = -2 and a second one meeting it at its end a, coming towards the
/// robot (x = 0), of another grey: the corner is a vertical step in the image.
std::vector<PatternedWall> corner(double grey_along, double grey_across) {
  return {{wall(1, {0.0, -2.0}, {6.0, -2.0}, kHeight), [=](double, double) { return grey_along; }},
          {wall(2, {0.0, 2.0}, {0.0, -2.0}, kHeight), [=](double, double) { return grey_across; }}};
}

/// The left face of the long wall, textured from one image the robot took at x (heading +x,
/// the camera looking at the wall 2 m away), posed as if it had been at `believed_x`.
std::optional<FaceTexture> faceSeenFrom(const std::vector<PatternedWall>& walls, double x, double believed_x,
                                        int subsamples = 4) {
  PosedFrame frame = render(walls, geometry::Pose2(x, 0.0, 0.0), 1.0, subsamples);
  frame.T_map_base = geometry::Pose2(believed_x, 0.0, 0.0);
  return textureFace(planOf(walls), 1, FaceSide::Left, {frame});
}

}  // namespace

// The side camera 2 m from the wall (f = 500, 640 x 480, 1.2 m up) covers 2 * 320 / 500 * 2 m
// along it and 2 * 240 / 500 * 2 m up, centred where it looks.
TEST(FaceAnnotations, ImageOutlineIsTheFrustumOnTheWall) {
  const auto walls = corner(120.0, 200.0);
  const auto face = faceSeenFrom(walls, 3.0, 3.0, 1);
  ASSERT_TRUE(face);
  ASSERT_EQ(face->outlines.size(), 1u);
  EXPECT_EQ(face->outlines[0].frame, 0);
  const Box b = bounds(face->outlines[0].polygon);
  EXPECT_NEAR(b.u0, 3.0 - 1.28, 1e-6);
  EXPECT_NEAR(b.u1, 3.0 + 1.28, 1e-6);
  EXPECT_NEAR(b.v0, kHeight - (1.2 + 0.96), 1e-6);
  EXPECT_NEAR(b.v1, kHeight - (1.2 - 0.96), 1e-6);
}

TEST(FaceAnnotations, OutlineStopsAtTheEndOfTheWall) {
  const auto walls = corner(120.0, 200.0);
  const auto face = faceSeenFrom(walls, 0.5, 0.5, 1);
  ASSERT_TRUE(face);
  const Box b = bounds(face->outlines.at(0).polygon);
  EXPECT_NEAR(b.u0, 0.0, 1e-9);
  EXPECT_NEAR(b.u1, 0.5 + 1.28, 1e-6);
}

// The corner is 1 m behind the camera along the wall: column 319.5 + 500 * 1 / 2 = 569.5.
TEST(FaceAnnotations, CornerLineLandsOnTheFaceEndWithTheTruePose) {
  const auto walls = corner(120.0, 200.0);
  const auto face = faceSeenFrom(walls, 1.0, 1.0);
  ASSERT_TRUE(face);
  EXPECT_EQ(face->corner_sightings, 1);
  ASSERT_EQ(face->corner_lines.size(), 1u);
  const CornerLine& c = face->corner_lines[0];
  EXPECT_EQ(c.end, 0);
  EXPECT_NEAR(c.predicted_px, 569.5, 1e-6);
  EXPECT_NEAR(c.detected_px, 569.5, 0.3);
  EXPECT_NEAR(c.u, 0.0, 0.002);
}

// The image taken 1 m from the corner, textured as if the robot had been 3 cm farther along
// the wall: the painted corner lands 3 cm into the face, which is the pose error there.
TEST(FaceAnnotations, CornerLineMeasuresThePoseErrorAlongTheWall) {
  const auto walls = corner(120.0, 200.0);
  const auto face = faceSeenFrom(walls, 1.0, 1.03);
  ASSERT_TRUE(face);
  ASSERT_EQ(face->corner_lines.size(), 1u);
  EXPECT_NEAR(face->corner_lines[0].predicted_px, 319.5 + 500.0 * 1.03 / 2.0, 1e-6);
  EXPECT_NEAR(face->corner_lines[0].u, 0.03, 0.002);
}

TEST(FaceAnnotations, CornerWithoutAnEdgeIsSightedButHasNoLine) {
  const auto walls = corner(150.0, 150.0);
  const auto face = faceSeenFrom(walls, 1.0, 1.0, 1);
  ASSERT_TRUE(face);
  EXPECT_EQ(face->corner_sightings, 1);
  EXPECT_TRUE(face->corner_lines.empty());
}

TEST(FaceAnnotations, ImageAwayFromTheEndsSightsNoCorner) {
  const auto walls = corner(120.0, 200.0);
  const auto face = faceSeenFrom(walls, 3.0, 3.0, 1);
  ASSERT_TRUE(face);
  EXPECT_EQ(face->corner_sightings, 0);
  EXPECT_TRUE(face->corner_lines.empty());
}
