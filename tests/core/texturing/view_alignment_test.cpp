#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "core/texturing/texture_plan.h"
#include "tests/core/texturing/synthetic_walls.h"

using namespace cicerone;
using namespace cicerone::texturing;
using namespace cicerone::texturing::testing;

namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kWallHeight = 2.5;

/// The refinement alone (the mosaic has tests of its own).
TexturingOptions aligned() {
  TexturingOptions o;
  o.align_images = true;
  o.mosaic_images = false;
  return o;
}

}  // namespace

TEST(ViewAlignment, RecoversKnownPoseOffsetsAndTheBlendMatchesTheWall) {
  const PoseErrorDrive d = poseErrorDrive(valueNoise, kWallHeight);
  const auto faces = texturePlan(planOf(d.walls), d.frames, aligned());
  ASSERT_EQ(faces.size(), 1u);
  const FaceTexture& f = faces.front();
  EXPECT_EQ(f.method, "direct+aligned");
  ASSERT_EQ(f.frames.size(), d.pose_error.size());
  ASSERT_EQ(f.offset_u.size(), f.frames.size());
  EXPECT_GE(f.aligned_pairs, 5);
  // A pose too far along +x displaces the wall's content by +error on the face; the
  // refinement's correction is -error.
  for (size_t k = 0; k < f.frames.size(); ++k) {
    const double truth = -d.pose_error[size_t(f.frames[k])];
    EXPECT_NEAR(f.offset_u[k] / f.metres_per_pixel_u, truth / f.metres_per_pixel_u, 0.3) << "image " << f.frames[k];
    EXPECT_NEAR(f.offset_v[k] / f.metres_per_pixel_v, 0.0, 0.3) << "image " << f.frames[k];
  }
  TexturingOptions direct;
  direct.align_images = false;
  direct.mosaic_images = false;
  const auto unaligned = texturePlan(planOf(d.walls), d.frames, direct);
  ASSERT_EQ(unaligned.size(), 1u);
  EXPECT_EQ(unaligned.front().method, "direct");
  // The same images with their true poses: the best the blend can do.
  std::vector<PosedFrame> exact = d.frames;
  for (size_t k = 0; k < exact.size(); ++k) exact[k].T_map_base = d.truth[k];
  const auto ideal = texturePlan(planOf(d.walls), exact, direct);
  ASSERT_EQ(ideal.size(), 1u);
  const double err_aligned = meanAbsError(f, valueNoise, kWallHeight), err_direct = meanAbsError(unaligned.front(), valueNoise, kWallHeight);
  const double err_ideal = meanAbsError(ideal.front(), valueNoise, kWallHeight);
  EXPECT_LT(err_aligned, err_ideal + 1.0) << "direct " << err_direct << ", true poses " << err_ideal;
  EXPECT_GT(err_direct, err_ideal + 5.0) << "the pose error is visible without the refinement";
}

// Plain plaster with a slow shading: nothing to measure, so no image moves.
TEST(ViewAlignment, TexturelessWallMovesNoImage) {
  const auto plaster = [](double s, double z) { return 150.0 + 10.0 * z + 4.0 * s; };
  const PoseErrorDrive d = poseErrorDrive(plaster, kWallHeight);
  const auto faces = texturePlan(planOf(d.walls), d.frames, aligned());
  ASSERT_EQ(faces.size(), 1u);
  const FaceTexture& f = faces.front();
  EXPECT_EQ(f.method, "direct");
  EXPECT_EQ(f.aligned_pairs, 0);
  for (size_t k = 0; k < f.frames.size(); ++k) {
    EXPECT_EQ(f.offset_u[k], 0.0);
    EXPECT_EQ(f.offset_v[k], 0.0);
  }
}

// True poses: the refinement finds nothing to correct (within a tenth of a texel).
TEST(ViewAlignment, ExactPosesStayPut) {
  PoseErrorDrive d = poseErrorDrive(valueNoise, kWallHeight);
  for (size_t k = 0; k < d.frames.size(); ++k) d.frames[k].T_map_base = d.truth[k];
  const auto faces = texturePlan(planOf(d.walls), d.frames, aligned());
  ASSERT_EQ(faces.size(), 1u);
  const FaceTexture& f = faces.front();
  for (size_t k = 0; k < f.frames.size(); ++k) {
    EXPECT_NEAR(f.offset_u[k] / f.metres_per_pixel_u, 0.0, 0.1) << "image " << f.frames[k];
    EXPECT_NEAR(f.offset_v[k] / f.metres_per_pixel_v, 0.0, 0.1) << "image " << f.frames[k];
  }
}

// Every pose 3 cm too far along the wall, the same for all: the images agree with each other,
// so their overlaps cannot tell; the corner that the first images see can. With the corner
// lines as anchors every image moves back by the 3 cm (to a texel), and the painted corner lands
// on the plan's end; without them they stay where the poses put them.
TEST(ViewAlignment, CornerLinesAnchorTheImagesToThePlansEnd) {
  const std::vector<PatternedWall> walls = {{wall(4, {0.0, 0.0}, {5.0, 0.0}, kWallHeight), valueNoise},
                                            {wall(5, {0.0, -3.0}, {0.0, 0.0}, kWallHeight), [](double, double) { return 250.0; }}};
  std::vector<PosedFrame> frames;
  for (int k = 0; k < 5; ++k) {
    const double x = 0.5 + 0.4 * k;
    PosedFrame f = render(walls, {x, -1.5, kPi});
    f.T_map_base = geometry::Pose2(x + 0.03, -1.5, kPi);
    frames.push_back(std::move(f));
  }
  for (const bool anchored : {true, false}) {
    TexturingOptions o = aligned();
    o.anchor_corners = anchored;
    const auto face = textureFace(planOf(walls), 4, FaceSide::Right, frames, o);
    ASSERT_TRUE(face);
    ASSERT_EQ(face->method, "direct+aligned");
    for (size_t k = 0; k < face->frames.size(); ++k) {
      if (anchored)
        EXPECT_NEAR(face->offset_u[k], -0.03, face->metres_per_pixel_u) << "image " << face->frames[k];
      else
        EXPECT_NEAR(face->offset_u[k], 0.0, 0.005) << "image " << face->frames[k];
    }
    ASSERT_FALSE(face->corner_lines.empty());
    for (const auto& c : face->corner_lines)
      if (anchored)
        EXPECT_NEAR(c.u - face->endU(c.end), 0.0, 0.004) << "image " << c.frame;
      else
        EXPECT_NEAR(std::abs(c.u - face->endU(c.end)), 0.03, 0.004) << "image " << c.frame;
  }
}
