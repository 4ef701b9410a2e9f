#include <gtest/gtest.h>

#include <numbers>
#include <random>

#include "core/geometry/angle.h"
#include "core/geometry/polygon.h"
#include "core/geometry/pose2.h"
#include "core/geometry/pose3.h"
#include "core/geometry/segment.h"

using namespace cicerone::geometry;
constexpr double kPi = std::numbers::pi;

TEST(Angle, WrapsIntoHalfOpenInterval) {
  EXPECT_DOUBLE_EQ(wrapAngle(0.0), 0.0);
  EXPECT_DOUBLE_EQ(wrapAngle(kPi), -kPi);  // +pi maps to -pi: the interval is [-pi, pi)
  EXPECT_DOUBLE_EQ(wrapAngle(-kPi), -kPi);
  EXPECT_NEAR(wrapAngle(3 * kPi), -kPi, 1e-12);
  EXPECT_NEAR(wrapAngle(2 * kPi + 0.1), 0.1, 1e-12);
  EXPECT_NEAR(wrapAngle(-2 * kPi - 0.1), -0.1, 1e-12);
  EXPECT_NEAR(wrapAngle(kPi + 1e-9), -kPi + 1e-9, 1e-12);
  EXPECT_NEAR(wrapAngle(kPi - 1e-9), kPi - 1e-9, 1e-12);
  EXPECT_NEAR(wrapAngle(1e6), std::remainder(1e6, 2 * kPi), 1e-9);
}

TEST(Angle, DiffIsShortestWay) {
  EXPECT_NEAR(angleDiff(kPi - 0.1, -kPi + 0.1), -0.2, 1e-12);
  EXPECT_NEAR(angleDiff(-kPi + 0.1, kPi - 0.1), 0.2, 1e-12);
  EXPECT_NEAR(radToDeg(degToRad(37.0)), 37.0, 1e-12);
}

TEST(Pose2, ComposeMatchesHandComputation) {
  const Pose2 a(1.0, 2.0, kPi / 2);
  const Pose2 b(3.0, 0.0, kPi / 2);
  const Pose2 c = a * b;  // b's x axis is a's y axis
  EXPECT_NEAR(c.x(), 1.0, 1e-12);
  EXPECT_NEAR(c.y(), 5.0, 1e-12);
  EXPECT_NEAR(c.theta(), -kPi, 1e-12);
  const Eigen::Vector2d p = a * Eigen::Vector2d(1.0, 0.0);
  EXPECT_NEAR(p.x(), 1.0, 1e-12);
  EXPECT_NEAR(p.y(), 3.0, 1e-12);
}

TEST(Pose2, InverseAndBetweenRoundTrip) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-10.0, 10.0);
  for (int i = 0; i < 1000; ++i) {
    const Pose2 a(u(rng), u(rng), u(rng));
    const Pose2 b(u(rng), u(rng), u(rng));
    const Pose2 id = a * a.inverse();
    EXPECT_NEAR(id.x(), 0.0, 1e-9);
    EXPECT_NEAR(id.y(), 0.0, 1e-9);
    EXPECT_NEAR(id.theta(), 0.0, 1e-9);
    const Pose2 back = a * a.between(b);
    EXPECT_NEAR(back.x(), b.x(), 1e-9);
    EXPECT_NEAR(back.y(), b.y(), 1e-9);
    EXPECT_NEAR(angleDiff(back.theta(), b.theta()), 0.0, 1e-9);
    const Eigen::Vector2d p(u(rng), u(rng));
    const Eigen::Vector2d q = a.inverse() * (a * p);
    EXPECT_NEAR((q - p).norm(), 0.0, 1e-9);
  }
}

TEST(Pose2, AngleStaysWrappedAcrossPi) {
  const Pose2 a(0, 0, kPi - 0.05);
  const Pose2 c = a * Pose2(0, 0, 0.1);
  EXPECT_NEAR(c.theta(), -kPi + 0.05, 1e-12);
}

TEST(Pose3, LiftAndProjectRoundTrip) {
  const Pose2 p(1.5, -2.0, 2.5);
  const Pose3 t = liftToPose3(p, 0.7);
  EXPECT_NEAR(t.translation().z(), 0.7, 1e-12);
  const Pose2 q = projectToPose2(t);
  EXPECT_NEAR(q.x(), p.x(), 1e-12);
  EXPECT_NEAR(q.y(), p.y(), 1e-12);
  EXPECT_NEAR(q.theta(), p.theta(), 1e-12);
  // Composition agrees with the planar one.
  const Pose2 r(0.3, 0.4, -1.0);
  const Pose2 pr = projectToPose2(liftToPose3(p) * liftToPose3(r));
  const Pose2 expected = p * r;
  EXPECT_NEAR(pr.x(), expected.x(), 1e-12);
  EXPECT_NEAR(pr.y(), expected.y(), 1e-12);
  EXPECT_NEAR(angleDiff(pr.theta(), expected.theta()), 0.0, 1e-12);
}

TEST(Segment, DistanceAndClosestPoint) {
  const Segment2 s{{0, 0}, {4, 0}};
  EXPECT_DOUBLE_EQ(s.length(), 4.0);
  EXPECT_DOUBLE_EQ(s.distanceTo({2, 3}), 3.0);
  EXPECT_DOUBLE_EQ(s.distanceTo({-3, 4}), 5.0);  // beyond the end: distance to a
  const Segment2 degenerate{{1, 1}, {1, 1}};
  EXPECT_DOUBLE_EQ(degenerate.distanceTo({4, 5}), 5.0);
}

TEST(Segment, RayIntersection) {
  const Segment2 wall{{2, -1}, {2, 1}};
  auto t = intersectRaySegment({0, 0}, {1, 0}, wall);
  ASSERT_TRUE(t);
  EXPECT_DOUBLE_EQ(*t, 2.0);
  EXPECT_FALSE(intersectRaySegment({0, 0}, {-1, 0}, wall));     // behind
  EXPECT_FALSE(intersectRaySegment({0, 0}, {1, 0.6}, wall));    // passes above the end
  EXPECT_FALSE(intersectRaySegment({0, 0}, {0, 1}, wall));      // parallel
  auto t45 = intersectRaySegment({0, 0}, {1, 0.5}, wall);
  ASSERT_TRUE(t45);
  EXPECT_DOUBLE_EQ(*t45, 2.0);
}

TEST(Segment, RayCircle) {
  auto t = intersectRayCircle({0, 0}, {1, 0}, {5, 0}, 1.0);
  ASSERT_TRUE(t);
  EXPECT_DOUBLE_EQ(*t, 4.0);
  EXPECT_FALSE(intersectRayCircle({0, 0}, {1, 0}, {5, 2}, 1.0));
  EXPECT_FALSE(intersectRayCircle({0, 0}, {-1, 0}, {5, 0}, 1.0));
  auto inside = intersectRayCircle({5, 0}, {1, 0}, {5, 0}, 1.0);
  ASSERT_TRUE(inside);
  EXPECT_DOUBLE_EQ(*inside, 1.0);
}

TEST(Polygon, AreaContainsCentroid) {
  const Polygon2 sq{{{0, 0}, {2, 0}, {2, 2}, {0, 2}}};
  EXPECT_DOUBLE_EQ(sq.signedArea(), 4.0);
  EXPECT_TRUE(sq.contains({1, 1}));
  EXPECT_FALSE(sq.contains({3, 1}));
  EXPECT_NEAR((sq.centroid() - Eigen::Vector2d(1, 1)).norm(), 0.0, 1e-12);
  EXPECT_EQ(sq.edges().size(), 4u);
  const Polygon2 cw{{{0, 0}, {0, 2}, {2, 2}, {2, 0}}};
  EXPECT_DOUBLE_EQ(cw.signedArea(), -4.0);
}
