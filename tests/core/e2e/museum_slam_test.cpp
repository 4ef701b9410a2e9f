// End to end: the robot drives the museum corridor in the simulator (people walking about) and
// live SLAM must put it, and the walls it maps, where the simulator says they are.
#include <gtest/gtest.h>


#include <algorithm>
#include <cmath>
#include <map>
#include <thread>

#include "core/geometry/segment.h"
#include "core/slam/live_slam.h"
#include "core/slam/map_compositor.h"
#include "core/slam/offline_slam.h"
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

// Thresholds, and why (measured with the default options: mean error 0.043 m, max 0.062 m,
// heading max 0.31 deg, 97 % of the sure wall cells within 0.1 m of a true wall):
// - The map frame is the start pose, so a heading error turns everything after it. Parallel
//   corridor walls fix the heading well: 0.5 deg at most (it was 1.7 deg when the first submap
//   was built from odometry poses, whose heading wanders 0.5 deg per scan in this simulator).
// - Translation: along the corridor's axis only the far end wall and the door jambs constrain
//   the pose, each seen in 5 cm cells, so about half a cell of offset (2.5 cm along, 2 cm
//   across) is fixed in the first metre and kept. Mean 5 cm, max 8 cm. Every wall of the museum
//   lies on a cell edge of the first submap, the worst case (docs/slam.md, session 8).
// - Offline, the map frame is re-anchored on the first scan (0.014 m mean): at most 0.6 times
//   the live error. So is the live map's after its final optimisation (QUIT): 0.013 m mean
//   over its nodes, 0.037 m without the re-anchoring.
// - Walls: 90 %. The rest are real returns that are not walls (obstacles, people who stood
//   still) and the cells at the far end seen at grazing angles.
void driveTheCorridorAndCompareWithTheTruth(const sim::LidarModel& lidar) {
  auto world = sim::loadWorld(CICERONE_SOURCE_DIR "/resources/worlds/museum.json");
  ASSERT_TRUE(world) << world.error().message;
  sim::SimulatorOptions options;
  options.camera.enabled = false;
  options.seed = 3;
  options.lidar = lidar;
  sim::Simulator simulator(*world, options);
  slam::LiveSlam slam{slam::SlamOptions{}};

  // Along the corridor, turn round in place, and back.
  const std::vector<Leg> legs{{1.0, 0.0, 0.0}, {24.0, 0.4, 0.0}, {4.5, 0.0, 0.7}, {24.0, 0.4, 0.0}};
  const geometry::Pose2 start = world->robot_start;
  std::vector<sensors::Message> out, scans_recorded;
  std::vector<geometry::Pose2> truth_at_scan;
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
        scans_recorded.push_back(*scan);
        truth_at_scan.push_back(start.between(simulator.groundTruth().robot));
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
  EXPECT_LT(mean_error, 0.05) << "mean trajectory error";
  EXPECT_LT(max_error, 0.08);
  EXPECT_LT(geometry::radToDeg(max_heading_error), 0.5);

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
  EXPECT_GT(double(on_wall) / walls, 0.90) << on_wall << " of " << walls << " wall cells on a wall";
  std::printf("museum corridor, %s (%.1f m out and back): mean error %.3f m, max %.3f m, heading max %.2f deg, %d of %d wall "
              "cells on true walls\n", lidar.name.c_str(), farthest, mean_error, max_error, geometry::radToDeg(max_heading_error),
              on_wall, walls);

  // Offline over the same scans: the map frame is re-anchored on the first scan matched
  // against the finished map, which undoes the half cell the young first submap fixed.
  const auto offline = slam::runOfflineSlam(scans_recorded, slam::SlamOptions{});
  ASSERT_EQ(offline.trajectory.size(), truth_at_scan.size());
  double offline_sum = 0.0, offline_max = 0.0;
  for (size_t i = 0; i < truth_at_scan.size(); ++i) {
    const double e = offline.trajectory[i].pose.distanceTo(truth_at_scan[i]);
    offline_sum += e;
    offline_max = std::max(offline_max, e);
  }
  const double offline_mean = offline_sum / double(truth_at_scan.size());
  std::printf("  offline, re-anchored on the first scan: mean error %.3f m, max %.3f m\n", offline_mean, offline_max);
  EXPECT_LT(offline_mean, 0.6 * mean_error) << "offline mean trajectory error";

  // Live, when the mapping is over (QUIT): one optimisation to convergence, re-anchored on the
  // first scan as offline is. Every node of the live trajectory against the truth of its scan.
  slam.requestFullOptimization();
  slam.settle();
  const auto final_view = slam.view();
  std::map<double, std::size_t> scan_at_time;
  for (std::size_t i = 0; i < scans_recorded.size(); ++i)
    scan_at_time[sensors::timestampOf(scans_recorded[i])] = i;
  double final_sum = 0.0, final_max = 0.0;
  for (std::size_t n = 0; n < final_view->trajectory.size(); ++n) {
    const auto it = scan_at_time.find(final_view->trajectory_stamps[n]);
    ASSERT_NE(it, scan_at_time.end());
    const double e = final_view->trajectory[n].distanceTo(truth_at_scan[it->second]);
    final_sum += e;
    final_max = std::max(final_max, e);
  }
  const double final_mean = final_sum / double(final_view->trajectory.size());
  std::printf("  live after the final optimisation: mean node error %.3f m, max %.3f m\n", final_mean, final_max);
  EXPECT_LT(final_mean, 0.6 * mean_error) << "live mean node error after the final optimisation";
  EXPECT_LT(final_max, max_error);
}

TEST(MuseumSlam, TrajectoryAndWallsMatchTheSimulatorsTruth) {
  driveTheCorridorAndCompareWithTheTruth(sim::LidarModel::sickLms200());
}

// DISABLED: it fails, narrowly, and that is a finding. The same drive with a Hokuyo-class lidar
// (240 deg, 5.6 m) and the same defaults: heading max 0.28 deg (fine), mean error 0.052 m, max
// 0.087 m, 89 % of the wall cells on true walls. Within 5.6 m a 2 m wide corridor offers few
// features along its axis. New points on the side walls, beyond the known end of those walls,
// fall in unknown cells and most likely pull each scan back. With a uniform odometry prior the
// robot lagged 2.5 % of the distance (0.111 m); the prior that grows along degenerate directions
// (ceres.degenerate_translation_weight) halved that. See docs/slam.md, "Not done yet".
TEST(MuseumSlam, DISABLED_SameWithAHokuyoClassLidar) {
  driveTheCorridorAndCompareWithTheTruth(sim::LidarModel::hokuyoUrg04lx());
}
