// The feature mosaic as a way of placing a face's images, and the choice among the ways by the
// misregistration measured from the images.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <set>

#include "core/texturing/texture_plan.h"
#include "tests/core/texturing/synthetic_walls.h"

using namespace cicerone;
using namespace cicerone::texturing;
using namespace cicerone::texturing::testing;

namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kWallHeight = 2.5;

/// The mosaic alone against the direct method.
TexturingOptions mosaicOnly() {
  TexturingOptions o;
  o.align_images = false;
  o.mosaic_images = true;
  return o;
}

const PlacementCandidate* candidate(const FaceTexture& f, const std::string& method) {
  for (const auto& c : f.candidates)
    if (c.method == method) return &c;
  return nullptr;
}

}  // namespace

// Each image registered to the next by Harris + NCC: the chain says where every image lies
// relative to the others, which undoes the poses' errors (zero on average, so the weak prior
// keeps the common position) to half a texel.
TEST(MosaicAlignment, RegisteredChainUndoesKnownPoseErrors) {
  const PoseErrorDrive d = poseErrorDrive(valueNoise, kWallHeight);
  const auto faces = texturePlan(planOf(d.walls), d.frames, mosaicOnly());
  ASSERT_EQ(faces.size(), 1u);
  const FaceTexture& f = faces.front();
  EXPECT_EQ(f.method, "mosaic");
  EXPECT_EQ(f.mosaic.pairs, 5);
  EXPECT_EQ(f.mosaic.harris, 5);
  EXPECT_EQ(f.mosaic.failed + f.mosaic.textureless, 0);
  EXPECT_EQ(f.aligned_pairs, 5);
  ASSERT_EQ(f.offset_u.size(), d.pose_error.size());
  for (size_t k = 0; k < f.frames.size(); ++k) {
    const double truth = -d.pose_error[size_t(f.frames[k])];
    EXPECT_NEAR(f.offset_u[k] / f.metres_per_pixel_u, truth / f.metres_per_pixel_u, 0.5) << "image " << f.frames[k];
    EXPECT_NEAR(f.offset_v[k] / f.metres_per_pixel_v, 0.0, 0.5) << "image " << f.frames[k];
  }
  // The choice was measured: the poses' placement leaves the images centimetres apart.
  ASSERT_EQ(f.candidates.size(), 2u);
  const PlacementCandidate *direct = candidate(f, "direct"), *mosaic = candidate(f, "mosaic");
  ASSERT_TRUE(direct && mosaic);
  EXPECT_GT(direct->overlap_residual, 0.01);
  EXPECT_LT(mosaic->overlap_residual, 0.001);
  EXPECT_GT(mosaic->overlap_tiles, 10);
  EXPECT_LT(mosaic->misregistration, direct->misregistration);
}

// Every pose 3 cm too far along the wall: the images agree with each other, so the chain alone
// cannot tell; the corner lines cut it at the plan's end and every image moves back by 3 cm.
TEST(MosaicAlignment, CornerLinesPlaceTheChainAtThePlansEnd) {
  const std::vector<PatternedWall> walls = {{wall(4, {0.0, 0.0}, {5.0, 0.0}, kWallHeight), valueNoise},
                                            {wall(5, {0.0, -3.0}, {0.0, 0.0}, kWallHeight), [](double, double) { return 250.0; }}};
  std::vector<PosedFrame> frames;
  for (int k = 0; k < 5; ++k) {
    const double x = 0.5 + 0.4 * k;
    PosedFrame f = render(walls, {x, -1.5, kPi});
    f.T_map_base = geometry::Pose2(x + 0.03, -1.5, kPi);
    frames.push_back(std::move(f));
  }
  const auto face = textureFace(planOf(walls), 4, FaceSide::Right, frames, mosaicOnly());
  ASSERT_TRUE(face);
  ASSERT_EQ(face->method, "mosaic");
  for (size_t k = 0; k < face->frames.size(); ++k)
    EXPECT_NEAR(face->offset_u[k], -0.03, face->metres_per_pixel_u) << "image " << face->frames[k];
  ASSERT_FALSE(face->corner_lines.empty());
  for (const auto& c : face->corner_lines) EXPECT_NEAR(c.u - face->endU(c.end), 0.0, 0.004) << "image " << c.frame;
  const PlacementCandidate* direct = candidate(*face, "direct");
  ASSERT_TRUE(direct);
  EXPECT_NEAR(direct->corner_residual, 0.03, 0.004) << "the direct method's corner is where the poses put it";
}

// Plain plaster: no pair can be registered, they are counted as textureless and no image moves.
TEST(MosaicAlignment, TexturelessWallKeepsThePoses) {
  const auto plaster = [](double s, double z) { return 150.0 + 10.0 * z + 4.0 * s; };
  const PoseErrorDrive d = poseErrorDrive(plaster, kWallHeight);
  const auto faces = texturePlan(planOf(d.walls), d.frames, mosaicOnly());
  ASSERT_EQ(faces.size(), 1u);
  const FaceTexture& f = faces.front();
  EXPECT_EQ(f.method, "direct");
  EXPECT_EQ(f.mosaic.pairs, 5);
  EXPECT_EQ(f.mosaic.textureless, 5);
  for (size_t k = 0; k < f.frames.size(); ++k) EXPECT_EQ(f.offset_u[k], 0.0);
  EXPECT_TRUE(f.candidates.empty()) << "nothing to choose from";
}

// Paper §4.2's rule for textureless walls. The odometry's travel is 3 % long (the poses say
// 0.412 m per step, the robot made 0.40), and the wall is plain beyond 3 m: the plain images'
// pairs cannot be registered, so each takes the median measured/predicted translation of the
// registered ones times its own prediction. The chain then shortens every step by 12 mm, on
// the plain stretch as on the textured one; without the rule the plain images would keep their
// poses.
TEST(MosaicAlignment, TexturelessPairsFollowTheMedianRule) {
  const auto half_plain = [](double s, double z) { return s < 3.0 ? valueNoise(s, z) : 150.0 + 2.0 * z; };
  const std::vector<PatternedWall> walls = {{wall(4, {0.0, 0.0}, {9.0, 0.0}, kWallHeight), half_plain}};
  std::vector<PosedFrame> frames;
  for (int k = 0; k < 10; ++k) {
    PosedFrame f = render(walls, {1.5 + 0.40 * k, -1.5, kPi});
    f.T_map_base = geometry::Pose2(1.5 + 0.412 * k, -1.5, kPi);
    frames.push_back(std::move(f));
  }
  TexturingOptions o = mosaicOnly();
  o.find_corner_lines = false;  // the wall's own ends are out of sight; nothing else to anchor
  const auto face = textureFace(planOf(walls), 4, FaceSide::Right, frames, o);
  ASSERT_TRUE(face);
  ASSERT_EQ(face->method, "mosaic");
  EXPECT_GE(face->mosaic.textureless, 2);
  EXPECT_EQ(face->mosaic.median_rule, face->mosaic.textureless) << "every plain neighbour pair";
  // A pose 0.012 k too far along +x: the correction is -0.012 k, up to a common shift.
  const auto offset_of = [&](int frame) {
    for (size_t i = 0; i < face->frames.size(); ++i)
      if (face->frames[i] == frame) return face->offset_u[i];
    return std::nan("");
  };
  const double common = offset_of(0);
  for (int k = 1; k < 10; ++k) EXPECT_NEAR(offset_of(k) - common, -0.012 * k, 0.003) << "image " << k;
}

// All three ways tried (the default): each is listed with its measurement, the face keeps the
// smallest, and its blend is as good as the true poses' blend.
TEST(PlacementChoice, KeepsTheCandidateWithTheSmallestMisregistration) {
  const PoseErrorDrive d = poseErrorDrive(valueNoise, kWallHeight);
  const auto faces = texturePlan(planOf(d.walls), d.frames);
  ASSERT_EQ(faces.size(), 1u);
  const FaceTexture& f = faces.front();
  std::set<std::string> methods;
  for (const auto& c : f.candidates) methods.insert(c.method);
  EXPECT_EQ(methods, (std::set<std::string>{"direct", "direct+aligned", "mosaic"}));
  const auto best = std::min_element(f.candidates.begin(), f.candidates.end(), [](const auto& a, const auto& b) {
    return a.misregistration < b.misregistration;
  });
  EXPECT_EQ(f.method, best->method);
  EXPECT_NE(f.method, "direct");

  std::vector<PosedFrame> exact = d.frames;
  for (size_t k = 0; k < exact.size(); ++k) exact[k].T_map_base = d.truth[k];
  TexturingOptions direct;
  direct.align_images = direct.mosaic_images = false;
  const auto ideal = texturePlan(planOf(d.walls), exact, direct);
  ASSERT_EQ(ideal.size(), 1u);
  EXPECT_LT(meanAbsError(f, valueNoise, kWallHeight), meanAbsError(ideal.front(), valueNoise, kWallHeight) + 1.0);
}
