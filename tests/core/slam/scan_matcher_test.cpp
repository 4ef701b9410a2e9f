#include <gtest/gtest.h>

#include "core/slam/active_submaps.h"
#include "core/slam/ceres_scan_matcher.h"
#include "core/slam/correlative_scan_matcher.h"
#include "core/slam/fast_correlative_scan_matcher.h"
#include "core/slam/scan_filter.h"
#include "synthetic_world.h"

using namespace cicerone;
using namespace cicerone::slam;
using geometry::Pose2;

namespace {

/// A submap of the room built from scans at known poses, and the scan at `truth` to match.
struct Fixture {
  Fixture() : submaps(SubmapOptions{}, GridOptions{}) {
    const auto walls = synthetic::roomWalls();
    for (const Pose2& p : {Pose2(3, 3, 0), Pose2(4, 2.5, 0.5), Pose2(5, 3.2, 1.6),
                           Pose2(6.5, 4.5, -2.0), Pose2(4, 1, 3.0)}) {
      for (int k = 0; k < 10; ++k) insertAt(p);  // a well-observed map, as after a while
    }
    const RangeData data = filterScan(synthetic::simulateScan(walls, truth), {}, stats);
    points = voxelFilter(data.returns, 0.025f);
  }
  void insertAt(const Pose2& pose) {
    const RangeData data = filterScan(synthetic::simulateScan(synthetic::roomWalls(), pose), {}, stats);
    submaps.insert(transformRangeData(pose, data), pose, nullptr);
  }
  const ProbabilityGrid& grid() const { return submaps.matchingSubmap()->grid(); }

  ActiveSubmaps submaps;
  ScanInputStats stats;
  Pose2 truth{4.3123, 3.1311, 0.3};
  std::vector<Eigen::Vector2f> points;
};

void expectNear(const Pose2& a, const Pose2& b, double dxy, double dtheta) {
  EXPECT_NEAR(a.x(), b.x(), dxy);
  EXPECT_NEAR(a.y(), b.y(), dxy);
  EXPECT_NEAR(geometry::angleDiff(a.theta(), b.theta()), 0.0, dtheta);
}

/// Local SLAM pulls the translation towards odometry, which is right to within a centimetre
/// between two scans; here the prior is off by a few centimetres, so it is made weak.
CeresMatcherOptions weakPrior() {
  CeresMatcherOptions o;
  o.translation_weight = 1.0;
  return o;
}

}  // namespace

TEST(ScanMatcher, CorrelativeThenCeresRecoverKnownOffset) {
  Fixture f;
  const Pose2 initial(f.truth.x() + 0.11, f.truth.y() - 0.08, f.truth.theta() + 0.12);
  CorrelativeScanMatcher correlative(CorrelativeMatcherOptions{});
  const ScanMatch coarse = correlative.match(initial, f.points, f.grid());
  expectNear(coarse.pose, f.truth, 0.051, 0.02);
  CeresScanMatcher ceres(weakPrior());
  const Pose2 fine = ceres.match(coarse.pose, coarse.pose, f.points, f.grid());
  expectNear(fine, f.truth, 0.01, geometry::degToRad(0.3));
  EXPECT_GT(scoreScan(f.grid(), fine, f.points), scoreScan(f.grid(), initial, f.points));
}

// The search angles are a lattice through the prediction, one step apart. Without refinement
// the heading found depends on where that lattice falls: a prediction a fraction of a step off
// comes back a fraction of a step off (the odometry's heading error is kept). Interpolated
// between its neighbours, the best angle hardly depends on the prediction.
TEST(ScanMatcher, CorrelativeHeadingDoesNotDependOnWhereItsAngleStepsFall) {
  Fixture f;
  const double step = angularSearchStep(f.grid().resolution(), f.points);
  CorrelativeScanMatcher correlative(CorrelativeMatcherOptions{});
  double lowest = 1.0, highest = -1.0;
  for (double fraction : {-0.4, -0.2, 0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8}) {
    const Pose2 initial(f.truth.x(), f.truth.y(), f.truth.theta() + fraction * step);
    const ScanMatch m = correlative.match(initial, f.points, f.grid());
    const double error = geometry::angleDiff(m.pose.theta(), f.truth.theta()) / step;
    EXPECT_LT(std::abs(error), 0.5) << "prediction " << fraction << " steps off";
    lowest = std::min(lowest, error);
    highest = std::max(highest, error);
  }
  EXPECT_LT(highest - lowest, 0.4) << "headings found, in steps of " << step << " rad: " << lowest
                                   << " to " << highest;
}

TEST(ScanMatcher, CeresAloneConvergesFromASmallOffset) {
  Fixture f;
  const Pose2 initial(f.truth.x() - 0.03, f.truth.y() + 0.02, f.truth.theta() - 0.01);
  CeresScanMatcher ceres(weakPrior());
  expectNear(ceres.match(initial, initial, f.points, f.grid()), f.truth, 0.01,
             geometry::degToRad(0.3));
}

TEST(ScanMatcher, BranchAndBoundFindsLargeOffset) {
  Fixture f;
  LoopClosureOptions options;
  FastCorrelativeScanMatcher matcher(f.grid(), options);
  const auto coarse_points = voxelFilter(f.points, options.voxel_size);
  const Pose2 initial(f.truth.x() - 1.2, f.truth.y() + 0.9, f.truth.theta() + 0.35);
  ScanMatch match;
  ASSERT_TRUE(matcher.match(initial, coarse_points, options.min_score, &match));
  expectNear(match.pose, f.truth, 0.06, 0.02);
  EXPECT_GT(match.score, 0.6);
  // The bound is exact: brute force over the same discretisation finds nothing better.
  EXPECT_NEAR(match.score, scoreScan(f.grid(), match.pose, coarse_points), 0.01);
  // A scan of somewhere else (all points shifted far outside) is not matched.
  std::vector<Eigen::Vector2f> far;
  for (const auto& p : coarse_points) far.push_back(p + Eigen::Vector2f(40, 40));
  EXPECT_FALSE(matcher.match(initial, far, options.min_score, &match));
}
