#include "core/topology/completion_planner.h"

#include <algorithm>
#include <limits>
#include <optional>

#include "core/geometry/segment.h"

namespace cicerone::topology {
namespace {

void simplifyRange(const std::vector<Eigen::Vector2d>& p, std::size_t a, std::size_t b,
                   double tolerance, std::vector<bool>& keep) {
  if (b <= a + 1) return;
  const geometry::Segment2 chord{p[a], p[b]};
  double worst = -1.0;
  std::size_t at = a;
  for (std::size_t k = a + 1; k < b; ++k)
    if (const double d = chord.distanceTo(p[k]); d > worst) {
      worst = d;
      at = k;
    }
  if (worst <= tolerance) return;
  keep[at] = true;
  simplifyRange(p, a, at, tolerance, keep);
  simplifyRange(p, at, b, tolerance, keep);
}

double polylineLength(const std::vector<Eigen::Vector2d>& p) {
  double length = 0.0;
  for (std::size_t k = 1; k < p.size(); ++k) length += (p[k] - p[k - 1]).norm();
  return length;
}

/// The trajectory index a node hangs on: its anchor key, or (not anchored) the nearest pose.
std::size_t pathIndexOf(const Node& node, const std::vector<geometry::Pose2>& trajectory) {
  if (node.anchor.key >= 0 && std::size_t(node.anchor.key) < trajectory.size())
    return std::size_t(node.anchor.key);
  std::size_t best = 0;
  double best_distance = std::numeric_limits<double>::infinity();
  for (std::size_t k = 0; k < trajectory.size(); ++k)
    if (const double d = (trajectory[k].translation() - node.pose.translation()).norm();
        d < best_distance) {
      best_distance = d;
      best = k;
    }
  return best;
}

}  // namespace

std::vector<Eigen::Vector2d> simplifyPolyline(const std::vector<Eigen::Vector2d>& points,
                                              double tolerance) {
  if (points.size() <= 2) return points;
  std::vector<bool> keep(points.size(), false);
  keep.front() = keep.back() = true;
  simplifyRange(points, 0, points.size() - 1, tolerance, keep);
  std::vector<Eigen::Vector2d> out;
  for (std::size_t k = 0; k < points.size(); ++k)
    if (keep[k]) out.push_back(points[k]);
  return out;
}

CompletionPlan planCompletion(const HybridMap& map, const std::vector<geometry::Pose2>& trajectory,
                              const slam::ProbabilityGrid* grid, const CompletionOptions& options) {
  CompletionPlan plan;
  if (trajectory.empty()) return plan;
  std::optional<GridRoutePlanner> planner;
  if (grid) planner.emplace(*grid, options.grid);
  struct Target {
    std::size_t index;
    const Node* node;
  };
  std::vector<Target> targets;
  for (const Node& n : map.nodes()) {
    if (n.type != NodeType::Robot) continue;
    if (n.views && n.views->complete) continue;
    targets.push_back({pathIndexOf(n, trajectory), &n});
  }
  // From the robot's place at the path's end: back along the path, nearest first.
  std::sort(targets.begin(), targets.end(), [](const Target& a, const Target& b) {
    return a.index != b.index ? a.index > b.index : a.node->id < b.node->id;
  });
  std::size_t from = trajectory.size() - 1;
  Eigen::Vector2d from_point = trajectory.back().translation();
  for (const Target& t : targets) {
    CompletionStop stop;
    stop.node_id = t.node->id;
    std::vector<Eigen::Vector2d> way;
    if (planner)
      if (auto r = planner->route(from_point, t.node->pose.translation())) {
        way = std::move(*r);
        stop.on_grid = true;
      }
    if (way.empty()) {
      way.push_back(from_point);
      for (std::size_t k = from; k > t.index; --k) way.push_back(trajectory[k - 1].translation());
      way.push_back(t.node->pose.translation());
    }
    stop.route = simplifyPolyline(way, options.simplify_tolerance);
    stop.route.erase(stop.route.begin());  // where the robot already is
    if (stop.route.empty()) stop.route.push_back(t.node->pose.translation());
    stop.length = polylineLength(way);
    plan.length += stop.length;
    plan.stops.push_back(std::move(stop));
    from = t.index;
    from_point = t.node->pose.translation();
  }
  return plan;
}

}  // namespace cicerone::topology
