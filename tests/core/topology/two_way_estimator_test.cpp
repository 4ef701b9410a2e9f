// The pieces of map revision without SLAM against analytic expectations: pose composition with
// uncertainty, the particle filter, the likelihood field, and Algorithm 3 on exact data.
#include <gtest/gtest.h>

#include <cmath>

#include "core/topology/likelihood_field.h"
#include "core/topology/particle_filter.h"
#include "core/topology/pose_with_covariance.h"
#include "core/topology/two_way_estimator.h"

using namespace cicerone;
using namespace cicerone::topology;
using geometry::Pose2;

namespace {

/// The walls of a 6 x 4 m room with a 1 m box in it, every 2 cm, in the room's frame.
std::vector<Eigen::Vector2d> roomPoints() {
  std::vector<Eigen::Vector2d> points;
  const auto wall = [&](Eigen::Vector2d a, Eigen::Vector2d b) {
    const int n = int((b - a).norm() / 0.02);
    for (int k = 0; k <= n; ++k) points.push_back(a + (b - a) * (double(k) / n));
  };
  wall({-1, -2}, {5, -2});
  wall({5, -2}, {5, 2});
  wall({5, 2}, {-1, 2});
  wall({-1, 2}, {-1, -2});
  wall({2, 0.5}, {3, 0.5});
  wall({3, 0.5}, {3, 1.5});
  return points;
}

/// What a robot at `pose` (room frame) sees of the room: the room's points in its base frame,
/// within the front half-plane (no occlusion: the room is convex apart from the box).
std::vector<Eigen::Vector2d> scanFrom(const Pose2& pose, const std::vector<Eigen::Vector2d>& room) {
  std::vector<Eigen::Vector2d> scan;
  const Pose2 T_base_room = pose.inverse();
  for (size_t k = 0; k < room.size(); k += 5) {
    const Eigen::Vector2d p = T_base_room * room[k];
    if (p.x() > 0.0) scan.push_back(p);
  }
  return scan;
}

void expectPoseNear(const Pose2& a, const Pose2& b, double tol) {
  EXPECT_NEAR(a.x(), b.x(), tol);
  EXPECT_NEAR(a.y(), b.y(), tol);
  EXPECT_NEAR(geometry::angleDiff(a.theta(), b.theta()), 0.0, tol);
}

}  // namespace

TEST(TwoWayComposition, MiddlePointGivesTheTrueRelativePose) {
  const Pose2 T_i(1.0, 2.0, 0.3), T_k(3.5, 2.8, 1.1), T_j(4.0, 5.0, 1.9);  // world frame
  const PoseWithCovariance i_T_k{T_i.between(T_k), Eigen::Matrix3d::Zero()};
  const PoseWithCovariance j_T_k{T_j.between(T_k), Eigen::Matrix3d::Zero()};
  const PoseWithCovariance i_T_j = compose(i_T_k, inverse(j_T_k));
  expectPoseNear(i_T_j.pose, T_i.between(T_j), 1e-12);
  EXPECT_NEAR(i_T_j.covariance.norm(), 0.0, 1e-15);
}

TEST(TwoWayComposition, CovarianceFollowsTheFirstOrderJacobians) {
  // a rotated by 90°, b = 1 m ahead: a's heading error moves the result sideways (-x in a's
  // parent frame) by 1 m per rad; b's x error appears along a's heading (+y).
  PoseWithCovariance a{Pose2(0, 0, M_PI / 2), Eigen::Matrix3d::Zero()};
  a.covariance(2, 2) = 0.01;
  PoseWithCovariance b{Pose2(1, 0, 0), Eigen::Matrix3d::Zero()};
  b.covariance(0, 0) = 0.04;
  const auto c = compose(a, b);
  EXPECT_NEAR(c.covariance(0, 0), 0.01, 1e-12);  // 1 m lever on 0.1 rad
  EXPECT_NEAR(c.covariance(1, 1), 0.04, 1e-12);
  EXPECT_NEAR(c.covariance(2, 2), 0.01, 1e-12);
  // The inverse of a pose with heading error only: the translation back swings with it.
  PoseWithCovariance d{Pose2(2, 0, 0), Eigen::Matrix3d::Zero()};
  d.covariance(2, 2) = 0.01;
  const auto e = inverse(d);
  EXPECT_NEAR(e.covariance(1, 1), 0.04, 1e-12);  // (2 m)² × 0.01
  EXPECT_NEAR(e.covariance(2, 2), 0.01, 1e-12);
}

TEST(ParticleFilterTest, PerfectOdometryWithoutNoiseStaysAtTruth) {
  ParticleFilterOptions o;
  o.particles = 50;
  o.initial_sigma_xy = o.initial_sigma_theta = 0.0;
  o.motion = {0.0, 0.0, 0.0, 0.0};
  ParticleFilter filter(o, 7);
  const LikelihoodField map(roomPoints());
  Pose2 truth;
  for (int t = 0; t < 12; ++t) {
    const Pose2 increment(0.3, 0.02, t % 3 == 0 ? 0.17 : -0.05);
    truth = truth * increment;
    filter.predict(increment, 0.3, 0.17);
    filter.update(map, scanFrom(truth, roomPoints()));
  }
  const auto e = filter.estimate();
  expectPoseNear(e.pose, truth, 1e-9);
  EXPECT_NEAR(e.covariance.norm(), 0.0, 1e-12);
}

TEST(ParticleFilterTest, ScansPullANoisyCloudBackToTruth) {
  // Odometry 5 % short: the scans against the room must correct it.
  ParticleFilterOptions o;
  o.particles = 300;
  ParticleFilter filter(o, 3);
  const LikelihoodField map(roomPoints());
  Pose2 truth;
  for (int t = 0; t < 10; ++t) {
    const Pose2 step(0.3, 0.0, 0.02);
    truth = truth * step;
    filter.predict(Pose2(0.285, 0.0, 0.02), 0.285, 0.02);
    filter.update(map, scanFrom(truth, roomPoints()));
  }
  const auto e = filter.estimate();
  EXPECT_LT(e.pose.distanceTo(truth), 0.05);  // odometry alone is 0.15 m short
  EXPECT_LT(std::abs(geometry::angleDiff(e.pose.theta(), truth.theta())), 0.02);
}

TEST(LikelihoodFieldTest, PeaksAtTheTruePose) {
  const auto room = roomPoints();
  const LikelihoodField field(room);
  const Pose2 truth(1.2, -0.4, 0.35);
  const auto scan = scanFrom(truth, room);
  const double best = field.logLikelihood(truth, scan);
  for (const Pose2 off : {Pose2(0.05, 0, 0), Pose2(-0.05, 0, 0), Pose2(0, 0.05, 0),
                          Pose2(0, -0.05, 0), Pose2(0, 0, 0.03), Pose2(0, 0, -0.03)}) {
    EXPECT_LT(field.logLikelihood(truth * off, scan), best - 1.0);
  }
  EXPECT_NEAR(field.distance({5.0, 0.0}), 0.0, 0.04);  // on the east wall (cell quantisation)
  EXPECT_NEAR(field.distance({4.7, 0.0}), 0.3, 0.04);
}

TEST(LikelihoodFieldTest, OnlyWhatTheMapSawCounts) {
  // A map seen from the origin looking east: the wall at x = 3 from y = -1 to 1.
  std::vector<Eigen::Vector2d> wall, origins;
  for (int k = 0; k <= 100; ++k) {
    wall.emplace_back(3.0, -1.0 + 0.02 * k);
    origins.emplace_back(0.0, 0.0);
  }
  const LikelihoodField field(wall, origins);
  EXPECT_TRUE(field.seen({1.5, 0.0}));    // in front of the wall, on the beams
  EXPECT_TRUE(field.seen({3.1, 0.0}));    // just behind a return
  EXPECT_FALSE(field.seen({3.0, 1.3}));   // the wall's unseen continuation
  EXPECT_FALSE(field.seen({-1.0, 0.0}));  // behind the sensor
  // A scan that sees more of the wall than the map did scores as well as one on the seen part
  // alone: the unseen returns take the mean of the seen ones.
  std::vector<Eigen::Vector2d> seen_part, longer;
  for (int k = 0; k <= 50; ++k) seen_part.emplace_back(3.0, -0.5 + 0.02 * k);
  for (int k = 0; k <= 50; ++k) longer.emplace_back(3.0, -0.5 + 0.04 * k);  // up to y = 1.5
  const double per_return_seen = field.logLikelihood({}, seen_part) / double(seen_part.size());
  EXPECT_NEAR(per_return_seen, field.logLikelihood({}, longer) / double(longer.size()), 0.01);
  // Without the map's view, the unseen returns would count as misses.
  const LikelihoodField blind(wall);
  EXPECT_LT(blind.logLikelihood({}, longer) / double(longer.size()), per_return_seen - 0.5);
}

TEST(TwoWayEstimatorTest, ExactDataGivesTheTrueRelativePose) {
  // A path through the room with perfect odometry and scans; both nodes' maps are the room.
  RevisionData data;
  const auto room = roomPoints();
  Pose2 pose;
  for (int t = 0; t <= 10; ++t) {
    RevisionStep s;
    s.odometry_pose = pose;
    s.distance_travelled = t == 0 ? 0.0 : 0.3;
    s.scan = scanFrom(pose, room);
    data.steps.push_back(s);
    pose = pose * Pose2(0.3, 0.0, t < 5 ? 0.1 : -0.05);
  }
  data.nodes = {RevisionNode{1, NodeType::User, 0, room, {}},
                RevisionNode{2, NodeType::Robot, 10, room, {}}};
  const LikelihoodField field(room);
  PoseEstimationOptions o;
  o.filter.initial_sigma_xy = o.filter.initial_sigma_theta = 0.0;
  o.filter.motion = {0.0, 0.0, 0.0, 0.0};
  const Pose2 truth = data.steps[0].odometry_pose.between(data.steps[10].odometry_pose);
  expectPoseNear(estimateTwoWay(data, 0, 1, field, field, o, 1).pose, truth, 1e-9);
  expectPoseNear(estimateForwardOnly(data, 0, 1, field, o, 1).pose, truth, 1e-9);
  EXPECT_EQ(middleStep(0, 10), 5);
  // The backward filter alone ends at the middle dump, seen from node j.
  const Pose2 j_T_k = data.steps[10].odometry_pose.between(data.steps[5].odometry_pose);
  expectPoseNear(estimateAlongPath(data, 10, 5, field, o, 1).pose, j_T_k, 1e-9);
}
