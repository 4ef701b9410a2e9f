#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <thread>

#include "core/slam/live_slam.h"
#include "synthetic_world.h"

using namespace cicerone;
using namespace cicerone::slam;
using geometry::Pose2;

namespace {

double distanceToWalls(const std::vector<synthetic::Wall>& walls, const Eigen::Vector2d& p) {
  double best = std::numeric_limits<double>::infinity();
  for (const auto& w : walls) {
    const Eigen::Vector2d e = w.b - w.a;
    const double t = std::clamp((p - w.a).dot(e) / e.squaredNorm(), 0.0, 1.0);
    best = std::min(best, (p - (w.a + t * e)).norm());
  }
  return best;
}

}  // namespace

// Drives a loop in the synthetic room with drifting odometry; the live view must place the
// robot and the occupied pixels of every submap where the truth is.
TEST(LiveSlam, ViewPlacesRobotAndWallsWhereTheyAre) {
  LiveSlam slam(SlamOptions{});
  const auto room = synthetic::roomWalls();
  // One and a half laps of a 1.8 m circle around (4.2, 2.9), odometry drifting 2 % / 3 %.
  const int kScans = 900;
  const double step = 2.0 * 3.14159265358979 / 600.0;
  const Pose2 start(4.2, 2.9 - 1.8, 0.0);
  Pose2 truth = start, odometry;
  for (int i = 0; i < kScans; ++i) {
    if (i > 0) {
      const Pose2 delta(1.8 * step, 0.0, step);
      truth = truth * delta;
      odometry = odometry * Pose2(1.02 * delta.x(), 0.0, 1.03 * delta.theta());
    }
    if (i == kScans - 1) std::this_thread::sleep_for(std::chrono::milliseconds(250));
    sensors::LaserScan scan = synthetic::simulateScan(room, truth);
    scan.timestamp = 0.1 * i;
    scan.has_odometry_pose = true;
    scan.odometry_pose = odometry;
    slam.addScan(scan);
  }
  const Pose2 rel = start.between(truth);

  const auto view = slam.view();  // the last scan came after the publishing interval
  ASSERT_TRUE(view && view->has_pose);
  EXPECT_LT(view->current_pose.distanceTo(rel), 0.05);
  EXPECT_LT(std::abs(geometry::angleDiff(view->current_pose.theta(), rel.theta())), 0.02);
  ASSERT_GE(view->submaps.size(), 2u);
  EXPECT_TRUE(view->submaps.front().finished);
  EXPECT_GT(view->trajectory.size(), 20u);
  EXPECT_GT(view->mean_match_ms, 0.0);
  int occupied = 0, off_wall = 0;
  for (const auto& image : view->submaps) {
    if (!image.pixels) continue;  // in the composite, checked below
    ASSERT_EQ(image.pixels->size(), std::size_t(image.width) * std::size_t(image.height));
    for (int y = 0; y < image.height; ++y)
      for (int x = 0; x < image.width; ++x) {
        if ((*image.pixels)[std::size_t(y) * std::size_t(image.width) + std::size_t(x)] != 0)
          continue;
        ++occupied;
        const Eigen::Vector2d in_map = image.T_map_grid * Eigen::Vector2d((x + 0.5) * image.resolution,
                                                                          (y + 0.5) * image.resolution);
        if (distanceToWalls(room, start * in_map) > 0.1) ++off_wall;
      }
  }
  EXPECT_GT(occupied, 200);
  EXPECT_LT(off_wall, occupied / 50) << off_wall << " of " << occupied
                                     << " occupied pixels off the walls";

  // The finished submaps are pasted into one composite image in the background.
  std::shared_ptr<const SlamMapView> later;
  for (int i = 0; i < 60 && !(later && later->composite); ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
    slam.publishPending();
    sensors::LaserScan again = synthetic::simulateScan(room, truth);
    again.timestamp = 100.0 + i;
    again.has_odometry_pose = true;
    again.odometry_pose = odometry;
    slam.addScan(again);
    later = slam.view();
  }
  ASSERT_TRUE(later && later->composite);
  const auto& composite = *later->composite;
  EXPECT_GE(composite.submaps, 1u);
  int composite_walls = 0, composite_off = 0;
  for (int y = 0; y < composite.height; ++y)
    for (int x = 0; x < composite.width; ++x) {
      if ((*composite.pixels)[std::size_t(y) * std::size_t(composite.width) + std::size_t(x)] != 0)
        continue;
      ++composite_walls;
      const Eigen::Vector2d in_map =
          composite.origin + composite.resolution * Eigen::Vector2d(x + 0.5, y + 0.5);
      if (distanceToWalls(room, start * in_map) > 0.1) ++composite_off;
    }
  EXPECT_GT(composite_walls, 200);
  EXPECT_LT(composite_off, composite_walls / 50);
}

/// One and a half laps of a 1.8 m circle in the synthetic room, odometry drifting 2 % / 3 %,
/// with local matching held close to the odometry's prediction (so that the drift survives it)
/// and no optimisation point at a node count during the drive.
struct DriftingLaps {
  static SlamOptions options() {
    SlamOptions o;
    o.correlative.enabled = false;
    o.ceres.translation_weight = 100.0;
    o.ceres.degenerate_translation_weight = 100.0;
    o.ceres.rotation_weight = 100.0;
    o.optimization.optimize_every_n_nodes = 1000000;
    return o;
  }
  std::vector<Pose2> truths;  ///< per scan (0.1 s apart), in the map frame (the start pose)

  void drive(LiveSlam& slam) {
    const auto room = synthetic::roomWalls();
    const double step = 2.0 * 3.14159265358979 / 600.0;
    const Pose2 start(4.2, 2.9 - 1.8, 0.0);
    Pose2 truth = start, odometry;
    for (int i = 0; i < 900; ++i) {
      if (i > 0) {
        const Pose2 delta(1.8 * step, 0.0, step);
        truth = truth * delta;
        odometry = odometry * Pose2(1.02 * delta.x(), 0.0, 1.03 * delta.theta());
      }
      truths.push_back(start.between(truth));
      sensors::LaserScan scan = synthetic::simulateScan(room, truth);
      scan.timestamp = 0.1 * i;
      scan.has_odometry_pose = true;
      scan.odometry_pose = odometry;
      slam.addScan(scan);
    }
  }
  double worstNodeError(const SlamMapView& view) const {
    double worst = 0.0;
    for (std::size_t n = 0; n < view.trajectory.size(); ++n) {
      const auto scan = std::size_t(std::lround(view.trajectory_stamps[n] / 0.1));
      worst = std::max(worst, view.trajectory[n].distanceTo(truths.at(scan)));
    }
    return worst;
  }
};

// Live, optimisations come at node counts; the loop closures found after the last of them
// wait for nodes that may never come (the curator said QUIT, a replay ended). A full
// optimisation, asked for then, applies them: only it can bring the robot of DriftingLaps
// back to where it truly is.
TEST(LiveSlam, AFullOptimisationAppliesTheClosuresFoundSinceTheLastOptimisationPoint) {
  SlamOptions options = DriftingLaps::options();
  options.repeatable_live = true;  // results taken at fixed points: the same run every time
  LiveSlam slam(options);
  DriftingLaps laps;
  laps.drive(slam);
  const Pose2 rel = laps.truths.back();
  slam.settle();  // nothing asked for yet: the drive's own state
  const auto before = slam.view();
  ASSERT_TRUE(before && before->has_pose);
  EXPECT_GT(before->current_pose.distanceTo(rel), 0.10) << "the odometry's drift, not yet corrected";
  EXPECT_EQ(before->graph.optimizations, 0u);

  slam.requestFullOptimization();
  slam.settle();
  const auto after = slam.view();
  EXPECT_EQ(after->graph.optimizations, 1u);
  EXPECT_GT(after->graph.loop_closures, 20u);
  EXPECT_LT(after->current_pose.distanceTo(rel), 0.05);
  EXPECT_LT(std::abs(geometry::angleDiff(after->current_pose.theta(), rel.theta())), 0.02);
  // Every node, not only the last.
  EXPECT_GT(laps.worstNodeError(*before), 0.10);
  EXPECT_LT(laps.worstNodeError(*after), 0.07);

  // Asked again without a new node: nothing to do, no optimisation.
  slam.requestFullOptimization();
  slam.settle();
  EXPECT_EQ(slam.view()->graph.optimizations, 1u);
}

// Live (the GUI's sessions), closures found since the last optimisation start one of their own
// within OptimizationOptions::live_interval of wall time, instead of waiting for the next node
// count, which late in a long session comes minutes later. DriftingLaps reach no node count:
// with the interval the drift is corrected while the robot stands, with none nothing happens.
TEST(LiveSlam, LiveTheClosuresFoundAreAppliedWithinTheIntervalWithoutANodeCount) {
  auto run = [](double interval) {
    SlamOptions options = DriftingLaps::options();  // live: results applied when ready
    options.optimization.live_interval = interval;
    LiveSlam slam(options);
    DriftingLaps laps;
    laps.drive(slam);
    // The robot stands; the engine polls (every scan, or every 0.1 s when none comes).
    for (int k = 0; k < 40; ++k) {
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
      slam.poll();
    }
    const auto view = slam.view();
    return std::make_pair(view->graph.optimizations, laps.worstNodeError(*view));
  };
  const auto [with_optimisations, with_worst] = run(0.2);
  EXPECT_GE(with_optimisations, 1u);
  EXPECT_LT(with_worst, 0.07);
  const auto [without_optimisations, without_worst] = run(0.0);
  EXPECT_EQ(without_optimisations, 0u);
  EXPECT_GT(without_worst, 0.10);
}
