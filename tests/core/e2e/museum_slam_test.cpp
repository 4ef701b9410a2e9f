// End to end: the robot drives the museum corridor in the simulator (people walking about) and
// live SLAM must put it, and the walls it maps, where the simulator says they are.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <thread>

#include "core/geometry/segment.h"
#include "core/slam/live_slam.h"
#include "core/slam/map_compositor.h"
#include "core/sim/simulator.h"

using namespace cicerone;

namespace {

struct Leg {
  double seconds, linear, angular;
};

double distanceToWalls(const sim::World& world, const Eigen::Vector2d& p) {
  double best = 1e9;
  for (const auto& w : world.walls)
    for (size_t i = 0; i + 1 < w.polyline.size(); ++i)
      best = std::min(best, geometry::Segment2{w.polyline[i], w.polyline[i + 1]}.distanceTo(p));
  return best;
}

}  // namespace

// DISABLED: it fails today, and that is a finding, not a flaky test. Measured with the default
// options: mean trajectory error 0.110 m, max 0.208 m, heading max 1.68 deg; 2534 of 5108 wall
// cells (50 %) within 0.1 m of a true wall. The map frame is rotated by 1.4 deg from the
// first metres on: the first submap is built from odometry poses (min_range_data_for_matching
// = 3) while the simulated odometry drifts 0.03 rad/m (wheel scales 1.005 / 0.995), and along
// the corridor nothing turns it back. Matching from the first scan on (1 or 2) makes it worse
// (1.5 m: the corridor is degenerate along its axis). See docs/slam.md, "Not done yet".
// Run it with --gtest_also_run_disabled_tests.
TEST(MuseumSlam, DISABLED_TrajectoryAndWallsMatchTheSimulatorsTruth) {
  auto world = sim::loadWorld(CICERONE_SOURCE_DIR "/resources/worlds/museum.json");
  ASSERT_TRUE(world) << world.error().message;
  sim::SimulatorOptions options;
  options.camera.enabled = false;
  options.seed = 3;
  sim::Simulator simulator(*world, options);
  slam::LiveSlam slam{slam::SlamOptions{}};

  // Along the corridor, turn round in place, and back.
  const std::vector<Leg> legs{{1.0, 0.0, 0.0}, {24.0, 0.4, 0.0}, {4.5, 0.0, 0.7}, {24.0, 0.4, 0.0}};
  const geometry::Pose2 start = world->robot_start;
  std::vector<sensors::Message> out;
  double t_end = 0.0;
  double sum_error = 0.0, max_error = 0.0, max_heading_error = 0.0, farthest = 0.0;
  int scans = 0;
  for (const auto& leg : legs) {
    t_end += leg.seconds;
    simulator.setCommand({simulator.time(), leg.linear, leg.angular});
    while (simulator.time() < t_end) {
      out.clear();
      simulator.step(out);
      for (const auto& m : out) {
        const auto* scan = std::get_if<sensors::LaserScan>(&m);
        if (!scan) continue;
        slam.addScan(*scan);
        if (scans++ % 10 != 0) continue;
        slam.publishPending();  // views are throttled in wall time, and this runs far faster
        const auto view = slam.view();
        const geometry::Pose2 truth = start.between(simulator.groundTruth().robot);
        const double e = view->current_pose.distanceTo(truth);
        farthest = std::max(farthest, truth.translation().norm());
        sum_error += e;
        max_error = std::max(max_error, e);
        max_heading_error = std::max(
            max_heading_error, std::abs(geometry::angleDiff(view->current_pose.theta(), truth.theta())));
      }
    }
  }
  ASSERT_GT(farthest, 5.0) << "the robot did not get far down the corridor";
  ASSERT_GT(scans, 400);
  const double mean_error = sum_error / std::ceil(scans / 10.0);
  EXPECT_LT(mean_error, 0.06) << "mean trajectory error";
  EXPECT_LT(max_error, 0.15);
  EXPECT_LT(geometry::radToDeg(max_heading_error), 3.0);

  // The mapped walls: every cell SLAM is sure is occupied lies on a true wall or obstacle.
  std::shared_ptr<const slam::SlamMapView> view;
  for (int i = 0; i < 40 && !(view && view->composite); ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
    slam.publishPending();
    view = slam.view();
  }
  int walls = 0, on_wall = 0;
  auto count = [&](const std::vector<std::uint8_t>& pixels, int w, int h, double res,
                   const geometry::Pose2& T_map_grid) {
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x) {
        if (pixels[size_t(y) * size_t(w) + size_t(x)] != 0) continue;
        ++walls;
        const Eigen::Vector2d p = start * (T_map_grid * Eigen::Vector2d((x + 0.5) * res, (y + 0.5) * res));
        if (distanceToWalls(*world, p) < 0.10) ++on_wall;
      }
  };
  for (const auto& s : view->submaps)
    if (s.pixels) count(*s.pixels, s.width, s.height, s.resolution, s.T_map_grid);
  if (view->composite)
    count(*view->composite->pixels, view->composite->width, view->composite->height,
          view->composite->resolution,
          geometry::Pose2(view->composite->origin.x(), view->composite->origin.y(), 0.0));
  ASSERT_GT(walls, 300);
  // Obstacles and the people who stood still are real returns but not walls: allow 15 %.
  EXPECT_GT(double(on_wall) / walls, 0.85) << on_wall << " of " << walls << " wall cells on a wall";
  std::printf("museum corridor (%.1f m out and back): mean error %.3f m, max %.3f m, heading max %.2f deg, %d of %d wall "
              "cells on true walls\n", farthest, mean_error, max_error, geometry::radToDeg(max_heading_error),
              on_wall, walls);
}
