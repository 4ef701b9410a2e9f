#include "core/slam/offline_slam.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "core/geometry/angle.h"
#include "core/slam/reanchor.h"

namespace cicerone::slam {

std::string OfflineSlamReport::toString() const {
  std::ostringstream s;
  s.setf(std::ios::fixed);
  s.precision(3);
  s << "scans: " << scans << " (other lasers skipped: " << skipped_other_lasers << ")\n"
    << "nodes: " << graph.nodes << ", submaps: " << graph.submaps << '\n'
    << "loop closures: " << graph.loop_closures << " (inter-submap constraints "
    << graph.inter_constraints << ", rejected as outliers " << graph.rejected_constraints
    << ", searches " << graph.searches << " in " << graph.search_seconds << " s, optimisations "
    << graph.optimizations << " in " << graph.optimization_seconds << " s)\n"
    << "input: beams " << local.input.beams << ", returns " << local.input.returns
    << ", no return " << local.input.no_return << ", beyond max_range " << local.input.beyond_filter
    << ", too close " << local.input.too_close << ", NaN " << local.input.not_a_number << '\n'
    << "bad scans: empty " << local.empty_scans << ", timestamp backwards " << local.time_backwards
    << ", odometry jumps " << local.odometry_jumps << '\n'
    << "map frame re-anchored on the first scan by " << 1e3 * reanchor.x() << ", "
    << 1e3 * reanchor.y() << " mm, " << geometry::radToDeg(reanchor.theta()) << " deg\n"
    << "log: " << log_seconds << " s, wall: " << wall_seconds << " s, real-time factor "
    << realTimeFactor() << ", local SLAM " << (scans ? 1e3 * local_seconds / double(scans) : 0.0)
    << " ms/scan\n";
  return s.str();
}

OfflineSlamResult runOfflineSlam(const std::vector<sensors::Message>& messages,
                                 const SlamOptions& options,
                                 const std::function<bool(std::size_t, std::size_t)>& progress) {
  using Clock = std::chrono::steady_clock;
  const auto start = Clock::now();
  OfflineSlamResult result;
  LocalSlam local(options);
  PoseGraph graph(options);
  std::string laser;
  std::vector<geometry::Pose2> local_poses;
  std::vector<int> anchor;  ///< per scan: the latest node at or before it (-1: none yet)
  double first_time = 0.0, last_time = 0.0;
  double local_seconds = 0.0;
  for (std::size_t i = 0; i < messages.size(); ++i) {
    const auto* scan = std::get_if<sensors::LaserScan>(&messages[i]);
    if (!scan) continue;
    if (laser.empty()) laser = scan->sensor;
    if (scan->sensor != laser) {
      ++result.report.skipped_other_lasers;
      continue;
    }
    if (result.trajectory.empty()) first_time = scan->timestamp;
    last_time = std::max(last_time, scan->timestamp);
    const auto t0 = Clock::now();
    LocalSlamResult r = local.addScan(*scan);
    local_seconds += std::chrono::duration<double>(Clock::now() - t0).count();
    const int node = r.inserted ? graph.addNode(r) : (anchor.empty() ? -1 : anchor.back());
    anchor.push_back(node);
    local_poses.push_back(r.local_pose);
    result.trajectory.push_back({scan->timestamp, {}});
    if (progress && result.trajectory.size() % 500 == 0 && !progress(i, messages.size())) {
      OfflineSlamResult stopped;
      stopped.report.cancelled = true;
      return stopped;
    }
  }
  graph.finish();
  // The map frame is the robot's first pose, where its scan fits the finished map (fitFirstScan).
  result.report.reanchor = reanchorOnFirstNode(graph, renderMap(graph, options.grid), options);
  const geometry::Pose2 T_fixed_map = result.report.reanchor.inverse();
  for (std::size_t k = 0; k < result.trajectory.size(); ++k) {
    const int n = anchor[k];
    result.trajectory[k].pose =
        T_fixed_map * (n < 0 ? local_poses[k]
              : graph.nodeGlobalPose(n) * graph.nodeLocalPose(n).between(local_poses[k]));
  }
  result.map = renderMap(graph, options.grid, T_fixed_map);
  result.report.scans = result.trajectory.size();
  result.report.local = local.stats();
  result.report.graph = graph.stats();
  result.report.log_seconds = last_time - first_time;
  result.report.local_seconds = local_seconds;
  result.report.wall_seconds = std::chrono::duration<double>(Clock::now() - start).count();
  return result;
}

ProbabilityGrid renderMap(const PoseGraph& graph, const GridOptions& options,
                          const geometry::Pose2& T_out_map) {
  return renderScans(graph.nodeGlobalPoses(), graph.nodeRangeDataAll(), options, T_out_map);
}

geometry::Pose2 reanchorOnFirstNode(const PoseGraph& graph, const ProbabilityGrid& map,
                                    const SlamOptions& options) {
  if (graph.numNodes() == 0) return {};
  return fitFirstScan(graph.nodeGlobalPose(0), graph.nodeRangeData(0), map, options)
      .value_or(graph.nodeGlobalPose(0));
}

Status writeTrajectory(const std::vector<TrajectoryPose>& trajectory, const std::string& path) {
  std::FILE* f = std::fopen(path.c_str(), "w");
  if (!f) return Error{"cannot write " + path};
  for (const auto& p : trajectory) {
    std::fprintf(f, "%.6f %.6f %.6f %.6f\n", p.time, p.pose.x(), p.pose.y(), p.pose.theta());
  }
  if (std::fclose(f) != 0) return Error{"cannot write " + path};
  return Ok{};
}

}  // namespace cicerone::slam
