#include <gtest/gtest.h>

#include "../slam/synthetic_world.h"
#include "core/pipeline/engine.h"
#include "core/slam/slam_map_view.h"

using namespace cicerone;

// With SLAM on, the mapping worker runs it on every scan and the snapshot carries its map.
TEST(EngineSlam, SnapshotCarriesTheLiveMap) {
  pipeline::EngineOptions options;
  options.slam_enabled = true;
  pipeline::Engine engine(options);
  engine.start();
  const auto room = slam::synthetic::roomWalls();
  const geometry::Pose2 start(1.5, 1.5, 0.1);
  for (int i = 0; i < 200; ++i) {
    const geometry::Pose2 truth = start * geometry::Pose2(0.03 * i, 0.0, 0.002 * i);
    sensors::LaserScan scan = slam::synthetic::simulateScan(room, truth);
    scan.timestamp = 10.0 + 0.1 * i;
    scan.has_odometry_pose = true;
    scan.odometry_pose = start.between(truth);
    engine.push(std::move(scan));
  }
  engine.flush();
  const auto snap = engine.latestSnapshot();
  ASSERT_TRUE(snap->slam);
  EXPECT_TRUE(snap->slam->has_pose);
  EXPECT_FALSE(snap->slam->submaps.empty());
  EXPECT_GT(snap->slam->trajectory.size(), 10u);
  const geometry::Pose2 last = start.between(start * geometry::Pose2(0.03 * 199, 0.0, 0.002 * 199));
  EXPECT_LT(snap->slam->current_pose.distanceTo(last), 0.05);
  engine.stop();
}

TEST(EngineSlam, OffByDefault) {
  pipeline::Engine engine;
  engine.start();
  engine.push(slam::synthetic::simulateScan(slam::synthetic::roomWalls(), {1, 1, 0}));
  engine.flush();
  EXPECT_FALSE(engine.latestSnapshot()->slam);
  engine.stop();
}
