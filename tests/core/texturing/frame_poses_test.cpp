#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "core/texturing/frame_poses.h"
#include "core/texturing/gain_compensation.h"

using namespace cicerone;
using namespace cicerone::texturing;

TEST(FramePoses, InterpolatesBetweenTrajectoryPoses) {
  const double pi = std::numbers::pi;
  const std::vector<double> stamps{1.0, 2.0, 10.0};
  const std::vector<geometry::Pose2> poses{{0.0, 0.0, pi - 0.1}, {1.0, 2.0, -pi + 0.1}, {5.0, 5.0, 0.0}};
  const auto p = poseAtTime(stamps, poses, 1.25);
  ASSERT_TRUE(p);
  EXPECT_NEAR(p->x(), 0.25, 1e-12);
  EXPECT_NEAR(p->y(), 0.5, 1e-12);
  // Across +-pi the shorter way: from pi - 0.1 a quarter of 0.2 further, pi - 0.05.
  EXPECT_NEAR(p->theta(), pi - 0.05, 1e-12);
  EXPECT_NEAR(poseAtTime(stamps, poses, 2.0)->x(), 1.0, 1e-12);
  EXPECT_FALSE(poseAtTime(stamps, poses, 0.5)) << "before the trajectory";
  EXPECT_FALSE(poseAtTime(stamps, poses, 10.5)) << "after it";
  EXPECT_FALSE(poseAtTime(stamps, poses, 5.0)) << "in an 8 s gap";
  EXPECT_TRUE(poseAtTime(stamps, poses, 5.0, 9.0));
  EXPECT_FALSE(poseAtTime({}, {}, 1.0));
}

// Three images with known relative exposure (means 100, 80, 120 of the same texels): the gains
// bring them to one level, and the prior keeps their scale near 1.
TEST(GainCompensation, RecoversRelativeExposure) {
  const std::vector<Overlap> overlaps{{0, 1, 1e4, 100.0, 80.0}, {1, 2, 1e4, 80.0, 120.0}};
  const auto g = solveGains(3, overlaps, 10.0, 0.5);
  ASSERT_EQ(g.size(), 3u);
  EXPECT_NEAR(g[0] * 100.0 / (g[1] * 80.0), 1.0, 0.01);
  EXPECT_NEAR(g[2] * 120.0 / (g[1] * 80.0), 1.0, 0.01);
  // The paper's prior (sigma_gain 0.1) leaves a visible step: it keeps the gains nearer 1.
  const auto strict = solveGains(3, overlaps, 10.0, 0.1);
  EXPECT_GT(std::abs(strict[2] * 120.0 / (strict[1] * 80.0) - 1.0), 0.03);
  EXPECT_GT(g[1], 1.0);
  EXPECT_LT(g[2], 1.0);
  // An image that overlaps nothing keeps gain 1.
  EXPECT_DOUBLE_EQ(solveGains(2, {}, 10.0, 0.5)[1], 1.0);
}
