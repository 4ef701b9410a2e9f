#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <numbers>

#include "core/texturing/face_views.h"
#include "core/texturing/view_correction.h"
#include "synthetic_walls.h"

using namespace cicerone;
using namespace cicerone::texturing;
using namespace cicerone::texturing::testing;

namespace {

constexpr double kHeight = 3.0;
constexpr double kPi = std::numbers::pi;

/// Grey stripes: the geometry here does not depend on what the wall shows.
double stripes(double s, double) { return std::fmod(s, 0.2) < 0.1 ? 60.0 : 190.0; }

struct Scene {
  modeling::FloorPlan plan;
  WallFace face;
  PosedFrame frame;
  FaceView view;
};

/// The side camera 1.5 m in front of a 5 m wall along x, its foot point 2 m along it, 1.2 m up.
Scene scene() {
  Scene s;
  const std::vector<PatternedWall> walls{{wall(1, {0.0, 0.0}, {5.0, 0.0}, kHeight), stripes}};
  s.plan = planOf(walls);
  s.face = WallFace::make(s.plan.walls[0], 0, FaceSide::Right, 0.002);
  s.frame = render(walls, {2.0, -1.5, kPi});
  s.view = *viewOfFace(s.face, s.plan, s.frame, 0, TexturingOptions{});
  return s;
}

/// Independently: the wall point at (u, down from the top) seen along the same ray from the
/// camera moved by `c`, found by intersecting the turned ray with the wall's plane (y = 0).
Eigen::Vector2d expectedMotion(const Scene& s, const ViewCorrection& c, const Eigen::Vector2d& q) {
  const Eigen::Vector3d C = s.view.camera.centre;
  const Eigen::Vector3d Q(q.x(), 0.0, kHeight - q.y());
  const Eigen::Vector3d moved = C + Eigen::Vector3d(c.along, -c.normal, 0.0);  // the face's normal is -y
  const Eigen::Vector3d ray = Eigen::AngleAxisd(c.yaw, Eigen::Vector3d::UnitZ()) * (Q - C);
  const Eigen::Vector3d hit = moved + ray * (-moved.y() / ray.y());
  return {hit.x() - Q.x(), -(hit.z() - Q.z())};
}

}  // namespace

// Each part of a correction moves the content as the geometry says: along the wall, a shift;
// away from it, a scale about the camera's foot point; a turn, a shift that grows to the sides.
TEST(ViewCorrection, ContentMovesAsTheRayGeometrySays) {
  const Scene s = scene();
  ASSERT_NEAR(s.view.camera.centre.y(), -1.5, 1e-9);
  const Eigen::Vector2d foot(2.0, kHeight - 1.2);
  // Along: 1 cm everywhere.
  for (const Eigen::Vector2d& q : {foot, Eigen::Vector2d(3.0, 2.3), Eigen::Vector2d(1.2, 0.6)}) {
    const auto m = contentMotion(s.view, s.face, {0.01, 0.0, 0.0}, q);
    EXPECT_NEAR(m.x(), 0.01, 1e-6);
    EXPECT_NEAR(m.y(), 0.0, 1e-6);
  }
  // Away by 1 cm: 1 m beside the foot and 0.5 m below the camera, (1, 0.5) * 0.01 / 1.5.
  const auto scaled = contentMotion(s.view, s.face, {0.0, 0.01, 0.0}, foot + Eigen::Vector2d(1.0, 0.5));
  EXPECT_NEAR(scaled.x(), 0.01 / 1.5, 1e-6);
  EXPECT_NEAR(scaled.y(), 0.005 / 1.5, 1e-6);
  EXPECT_NEAR(contentMotion(s.view, s.face, {0.0, 0.01, 0.0}, foot).norm(), 0.0, 1e-6);
  // Every combination against the ray intersection.
  for (const ViewCorrection c : {ViewCorrection{0.0, 0.0, 0.002}, ViewCorrection{0.02, -0.03, -0.004}, ViewCorrection{-0.01, 0.05, 0.003}})
    for (const Eigen::Vector2d& q : {foot, Eigen::Vector2d(3.0, 2.3), Eigen::Vector2d(0.8, 0.4)}) {
      const auto m = contentMotion(s.view, s.face, c, q), e = expectedMotion(s, c, q);
      EXPECT_NEAR((m - e).norm(), 0.0, 1e-6) << "q " << q.transpose() << ", correction " << c.vector().transpose();
    }
}

// The Jacobian predicts small corrections' motion to well under a texel.
TEST(ViewCorrection, JacobianPredictsSmallCorrections) {
  const Scene s = scene();
  const Eigen::Vector2d q(3.1, 1.0);
  const auto J = contentMotionJacobian(s.view, s.face, q);
  const ViewCorrection c{0.01, 0.01, 0.002};
  EXPECT_LT((J * c.vector() - contentMotion(s.view, s.face, c, q)).norm(), 2e-4);
  // A turn moves the content x beside the foot point by D (1 + x^2 / D^2) times the angle,
  // towards -x here (turned counter-clockwise, the camera looks further back along the wall).
  EXPECT_NEAR(J(0, 2), -1.5 * (1.0 + 1.1 * 1.1 / (1.5 * 1.5)), 1e-4);
}
