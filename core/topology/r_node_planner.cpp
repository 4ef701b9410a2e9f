#include "core/topology/r_node_planner.h"

#include <algorithm>
#include <cmath>

#include "core/geometry/angle.h"

namespace cicerone::topology {

namespace {

/// Heading change across dump i: from the heading turn_window metres of path before it to the
/// heading turn_window metres after it (clamped to the ends of the path). The robot's heading
/// is used, not the direction of travel, so that a turn in place counts too.
double turnAcross(const std::vector<DumpPoint>& path, int i, double window) {
  int before = i, after = i;
  while (before > 0 && path[i].path_length - path[before - 1].path_length <= window) --before;
  while (after + 1 < int(path.size()) && path[after + 1].path_length - path[i].path_length <= window)
    ++after;
  // Sum the small steps, so that a turn of more than 180° in the window is not folded back.
  double turned = 0.0;
  auto heading = [&](int k) { return path[k].map_pose ? path[k].map_pose->theta() : path[k].odometry_pose.theta(); };
  for (int k = before; k < after; ++k) turned += geometry::wrapAngle(heading(k + 1) - heading(k));
  return std::abs(turned);
}

int nearestByLength(const std::vector<DumpPoint>& path, int lo, int hi, double length) {
  int best = lo;
  for (int k = lo; k <= hi; ++k)
    if (std::abs(path[k].path_length - length) < std::abs(path[best].path_length - length)) best = k;
  return best;
}

}  // namespace

void resolveMapPoses(std::vector<DumpPoint>& path, const std::function<std::optional<geometry::Pose2>(int key)>& pose_at) {
  std::vector<std::optional<geometry::Pose2>> resolved(path.size());
  for (size_t k = 0; k < path.size(); ++k)
    if (path[k].anchor.key >= 0)
      if (const auto key_pose = pose_at(path[k].anchor.key)) resolved[k] = *key_pose * path[k].anchor.relative;
  int last = -1;
  for (size_t k = 0; k < path.size(); ++k)
    if (resolved[k]) last = int(k);
  if (last < 0) return;  // no SLAM yet: odometry it is
  // Each unresolved dump from its nearest resolved neighbour, by odometry's relative motion.
  for (size_t k = 0; k < path.size(); ++k) {
    if (resolved[k]) {
      path[k].map_pose = resolved[k];
      continue;
    }
    int from = -1;
    for (int d = 1; from < 0 && (int(k) - d >= 0 || k + size_t(d) < path.size()); ++d) {
      if (int(k) - d >= 0 && resolved[k - size_t(d)]) from = int(k) - d;
      else if (k + size_t(d) < path.size() && resolved[k + size_t(d)]) from = int(k) + d;
    }
    path[k].map_pose = *resolved[size_t(from)] * (path[size_t(from)].odometry_pose.inverse() * path[k].odometry_pose);
  }
}

int partsFor(double length, const RNodeOptions& o) {
  if (length < o.min_spacing) return 1;
  // The part count whose part length is nearest to the allowed band (inside it when possible).
  int best = 1;
  double best_miss = 1e9;
  for (int n = std::max(1, int(std::floor(length / o.max_spacing))); n <= int(std::ceil(length / o.min_spacing)); ++n) {
    const double part = length / n;
    const double miss = part < o.min_spacing ? o.min_spacing - part
                        : part > o.max_spacing ? part - o.max_spacing
                                               : 0.0;
    if (miss < best_miss - 1e-12) {
      best_miss = miss;
      best = n;
    }
  }
  return best;
}

std::vector<int> findTurns(const std::vector<DumpPoint>& path, const RNodeOptions& o) {
  std::vector<int> turns;
  const int n = int(path.size());
  std::vector<double> turn(n, 0.0);
  for (int i = 1; i + 1 < n; ++i) turn[i] = turnAcross(path, i, o.turn_window);
  // One node per turn: the dump where the turn is sharpest, then nothing within the window.
  int i = 1;
  while (i + 1 < n) {
    if (turn[i] <= o.turn_angle) {
      ++i;
      continue;
    }
    int end = i;
    while (end + 1 < n - 1 && turn[end + 1] > o.turn_angle) ++end;
    int peak = i;
    for (int k = i; k <= end; ++k)
      if (turn[k] > turn[peak] + 1e-9) peak = k;
    // Among equally sharp dumps (a turn in place), the middle one.
    int first_peak = peak, last_peak = peak;
    while (last_peak + 1 <= end && std::abs(turn[last_peak + 1] - turn[peak]) < 1e-9) ++last_peak;
    peak = (first_peak + last_peak) / 2;
    turns.push_back(peak);
    i = end + 1;
  }
  return turns;
}

std::vector<int> placeRobotNodes(const std::vector<DumpPoint>& path, const RNodeOptions& o) {
  std::vector<int> nodes;
  if (path.size() < 3) return nodes;
  std::vector<int> anchors{0};
  for (int t : findTurns(path, o))
    if (t > anchors.back() && t < int(path.size()) - 1) anchors.push_back(t);
  anchors.push_back(int(path.size()) - 1);
  for (size_t a = 0; a + 1 < anchors.size(); ++a) {
    const int from = anchors[a], to = anchors[a + 1];
    const double length = path[to].path_length - path[from].path_length;
    const int parts = partsFor(length, o);
    for (int k = 1; k < parts && from + 1 <= to - 1; ++k) {
      const double target = path[from].path_length + length * k / parts;
      const int at = nearestByLength(path, from + 1, to - 1, target);
      if (nodes.empty() || at > nodes.back()) nodes.push_back(at);
    }
    if (a + 2 < anchors.size() && (nodes.empty() || to > nodes.back())) nodes.push_back(to);  // the turn
  }
  return nodes;
}

}  // namespace cicerone::topology
