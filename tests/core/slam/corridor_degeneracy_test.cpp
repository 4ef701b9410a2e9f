// Along a corridor a scan says nothing about the corridor's axis. Two things then decided the
// pose there instead of the odometry: the legs of the curator walking ahead (a strong feature
// that moves with the robot, so matching pulled the robot back towards where the submap had
// seen her), and the grid's gradients at the isolated hit cells of walls sampled at grazing
// angles (which made the axis look constrained).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include <Eigen/Eigenvalues>

#include "core/slam/local_slam.h"
#include "core/slam/scan_filter.h"
#include "core/slam/scan_geometry.h"
#include "synthetic_world.h"

using namespace cicerone;
using namespace cicerone::slam;
using geometry::Pose2;

namespace {

/// 20 m x 2 m, closed at both ends, off the 5 cm cell lattice.
std::vector<synthetic::Wall> corridorWalls() {
  const Eigen::Vector2d s(0.0123, 0.0311);
  return {{Eigen::Vector2d(0, 0) + s, Eigen::Vector2d(20, 0) + s},
          {Eigen::Vector2d(20, 0) + s, Eigen::Vector2d(20, 2) + s},
          {Eigen::Vector2d(20, 2) + s, Eigen::Vector2d(0, 2) + s},
          {Eigen::Vector2d(0, 2) + s, Eigen::Vector2d(0, 0) + s}};
}

/// A person's two legs (squares of 0.12 m) centred at `at`, 0.25 m apart across the corridor.
void addLegs(std::vector<synthetic::Wall>& walls, const Eigen::Vector2d& at) {
  for (double side : {-0.125, 0.125}) {
    const Eigen::Vector2d c = at + Eigen::Vector2d(0.0, side);
    const double h = 0.06;
    const Eigen::Vector2d p[4] = {c + Eigen::Vector2d(-h, -h), c + Eigen::Vector2d(h, -h),
                                  c + Eigen::Vector2d(h, h), c + Eigen::Vector2d(-h, h)};
    for (int k = 0; k < 4; ++k) walls.push_back({p[k], p[(k + 1) % 4]});
  }
}

/// Smallest over largest eigenvalue, and the direction of the smallest.
std::pair<double, Eigen::Vector2d> weakestDirection(const Eigen::Matrix2d& info) {
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eig(info);
  return {eig.eigenvalues()(0) / eig.eigenvalues()(1), eig.eigenvectors().col(0)};
}

RangeData scanAt(const std::vector<synthetic::Wall>& walls, const Pose2& pose) {
  ScanInputStats stats;
  return filterScan(synthetic::simulateScan(walls, pose, 30.0f, 360), {}, stats);
}

/// The local pose's error along the corridor after driving 4 m at 5 cm a scan with perfect
/// odometry, while a person walks 1.5 m ahead at the same speed.
double lagBehindWalkingPerson(const SlamOptions& options) {
  LocalSlam slam(options);
  const Pose2 start(1.0, 1.0311, 0.0);
  double error = 0.0;
  for (int i = 0; i <= 80; ++i) {
    const Pose2 truth = start * Pose2(0.05 * i, 0.0, 0.0);
    auto walls = corridorWalls();
    addLegs(walls, truth.translation() + Eigen::Vector2d(1.5, 0.0));
    sensors::LaserScan scan = synthetic::simulateScan(walls, truth, 30.0f, 360);
    scan.timestamp = 10.0 + 0.1 * i;
    scan.has_odometry_pose = true;
    scan.odometry_pose = start.between(truth);
    error = slam.addScan(scan).local_pose.x() - start.between(truth).x();
  }
  return error;
}

}  // namespace

TEST(CorridorDegeneracy, ACorridorScanConstrainsOnlyAcrossTheCorridor) {
  const RangeData corridor = scanAt(corridorWalls(), Pose2(1.0, 1.0311, 0.0));
  const auto [ratio, weakest] = weakestDirection(
      translationInformation(corridor.returns, samplingWeights(corridor.returns, 0.1f)));
  EXPECT_LT(ratio, 0.03);
  EXPECT_GT(std::abs(weakest.x()), 0.99);  // the corridor's axis
  // A robot turned by 0.4 rad: in its scan frame the weak direction is turned by -0.4 rad;
  // turned back into the corridor's frame it is the axis again.
  const RangeData turned = scanAt(corridorWalls(), Pose2(3.0, 1.0311, 0.4));
  const Eigen::Matrix2d info = translationInformation(turned.returns, {});
  EXPECT_LT(std::abs(weakestDirection(info).second.x()), 0.95);
  const auto [ratio_turned, axis] = weakestDirection(rotateMatrix(info, 0.4));
  EXPECT_LT(ratio_turned, 0.05);
  EXPECT_GT(std::abs(axis.x()), 0.99);
  // A room constrains both directions.
  const RangeData room = scanAt(synthetic::roomWalls(), Pose2(3.0, 3.0, 0.3));
  EXPECT_GT(weakestDirection(translationInformation(room.returns, {})).first, 0.2);
}

TEST(CorridorDegeneracy, LoneReturnsAndZeroWeightsCountNothing) {
  // Three returns 1 m apart (each its own surface at 2 m range) and a dense run along x.
  const std::vector<Eigen::Vector2f> lone{{2, 0}, {2, 1}, {2, 2}};
  EXPECT_TRUE(translationInformation(lone, {}).isZero());
  std::vector<Eigen::Vector2f> run;
  for (int i = 0; i < 11; ++i) run.emplace_back(1.0f + 0.02f * i, 1.0f);
  const Eigen::Matrix2d info = translationInformation(run, {});
  EXPECT_NEAR(info(1, 1), 11.0, 1e-4);  // every normal is (0, +-1)
  EXPECT_NEAR(info(0, 0), 0.0, 1e-6);
  EXPECT_TRUE(translationInformation(run, std::vector<float>(run.size(), 0.0f)).isZero());
}

TEST(CorridorDegeneracy, WeightGrowsOnlyAlongTheWeakDirection) {
  const Eigen::Matrix2d none = degeneracyAwareWeight(Eigen::Matrix2d::Identity(), 3.0, 10.0, 0.1);
  EXPECT_TRUE(none.isApprox(3.0 * Eigen::Matrix2d::Identity()));
  // y constrained, x not at all: x gets the full degenerate weight.
  const Eigen::Matrix2d axis = degeneracyAwareWeight(Eigen::Vector2d(0.0, 5.0).asDiagonal(), 3.0, 10.0, 0.1);
  EXPECT_NEAR(axis(0, 0), 10.0, 1e-9);
  EXPECT_NEAR(axis(1, 1), 3.0, 1e-9);
  EXPECT_NEAR(axis(0, 1), 0.0, 1e-9);
  // Half the threshold ratio: half way.
  const Eigen::Matrix2d half = degeneracyAwareWeight(Eigen::Vector2d(0.25, 5.0).asDiagonal(), 3.0, 10.0, 0.1);
  EXPECT_NEAR(half(0, 0), 6.5, 1e-9);
  // Off: base everywhere.
  EXPECT_TRUE(degeneracyAwareWeight(Eigen::Vector2d(0.0, 5.0).asDiagonal(), 3.0, 0.0, 0.1)
                  .isApprox(3.0 * Eigen::Matrix2d::Identity()));
  // No information at all: degenerate everywhere.
  EXPECT_TRUE(degeneracyAwareWeight(Eigen::Matrix2d::Zero(), 3.0, 10.0, 0.1)
                  .isApprox(10.0 * Eigen::Matrix2d::Identity()));
  // Turned 90 degrees, the weak direction is y.
  const Eigen::Matrix2d turned = rotateMatrix(axis, std::numbers::pi / 2);
  EXPECT_NEAR(turned(1, 1), 10.0, 1e-9);
  EXPECT_NEAR(turned(0, 0), 3.0, 1e-9);
}

TEST(CorridorDegeneracy, APersonWalkingAheadDoesNotPullTheRobotBack) {
  const double lag = lagBehindWalkingPerson(SlamOptions{});
  EXPECT_LT(std::abs(lag), 0.03) << lag;
  // What the legs and the gradient-based degeneracy test did before.
  SlamOptions before;
  before.filter.ignore_legs_in_matching = false;
  before.ceres.geometric_degeneracy = false;
  before.correlative.degenerate_translation_delta_cost_weight = 0.0;
  const double old_lag = lagBehindWalkingPerson(before);
  EXPECT_LT(old_lag, -0.03) << old_lag << " against " << lag;  // measured: -0.041 against +0.009
}
